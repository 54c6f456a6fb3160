// The fast zlib stream (fast_deflate.h). One pass over the input writes the bits: the table is
// chosen first from a sample of the input (every 8th row), every symbol keeps a code so
// bytes the sample missed still encode, and literal codes are at most 12 bits so that four of
// them fit one 64-bit flush. Runs are found 8 bytes at a time.
//
// Sections:
//   [SECTION] DEFLATE's length symbols
//   [SECTION] Length-limited Huffman codes
//   [SECTION] The bit writer
//   [SECTION] Counting and writing the tokens
//   [SECTION] The stream
#include "image/fast_deflate.h"

#include <libdeflate.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <numeric>
#include <vector>

namespace tamarin::detail {
namespace {

constexpr unsigned k_litlen_symbols = 286;  // 0..255 literals, 256 end of block, 257..285 lengths
constexpr unsigned k_end_of_block = 256;
constexpr unsigned k_max_literal_bits = 12;  // four literals and the bits left over fit 64
constexpr unsigned k_max_codelen_bits = 7;
constexpr std::size_t k_max_match = 258;

// [SECTION] DEFLATE's length symbols (RFC 1951 3.2.5): lengths 3..258 as symbol + extra bits.

constexpr std::array<std::uint16_t, 29> k_length_base = {3,  4,  5,  6,  7,  8,  9,  10,  11,  13,  15,  17,  19,  23, 27,
                                                         31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
constexpr std::array<std::uint8_t, 29> k_length_extra = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                                         2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};

// Each length's index into k_length_base.
constexpr std::array<std::uint8_t, k_max_match + 1> k_length_code = [] {
    std::array<std::uint8_t, k_max_match + 1> codes{};
    for (std::size_t length = 3; length <= k_max_match; ++length) {
        unsigned code = 0;
        while (code + 1 < 28 && k_length_base[code + 1] <= length) ++code;
        codes[length] = static_cast<std::uint8_t>(length == 258 ? 28 : code);
    }
    return codes;
}();

constexpr unsigned length_code(std::size_t length) { return k_length_code[length]; }

// [SECTION] Length-limited Huffman codes

// Code lengths for `count` symbols from their frequencies, none longer than `max_bits`; symbols
// with frequency 0 get none. At least two symbols get a code, so the code is complete (zlib's
// inflate refuses an incomplete literal/length code).
void huffman_lengths(const std::uint32_t* freq, unsigned count, unsigned max_bits, std::uint8_t* lengths) {
    std::fill(lengths, lengths + count, 0);
    // Used symbols, least frequent first (ties by symbol): sorted as (frequency, symbol) keys,
    // which needs no allocation, unlike a stable sort.
    std::array<std::uint64_t, k_litlen_symbols> keys{};
    unsigned used = 0;
    for (unsigned s = 0; s < count; ++s)
        if (freq[s]) keys[used++] = std::uint64_t{freq[s]} << 16 | s;
    if (used < 2) {  // one symbol (or none) still needs a two-code alphabet
        const unsigned first = used ? static_cast<unsigned>(keys[0] & 0xFFFF) : 0;
        lengths[first] = 1;
        lengths[first == 0 ? 1 : 0] = 1;
        return;
    }
    std::sort(keys.begin(), keys.begin() + used);
    std::array<std::uint16_t, k_litlen_symbols> order{};
    for (unsigned i = 0; i < used; ++i) order[i] = static_cast<std::uint16_t>(keys[i] & 0xFFFF);

    // Huffman's tree by the two-queue method: leaves in order, inner nodes in creation order.
    std::array<std::uint64_t, 2 * k_litlen_symbols> weight{};
    std::array<std::uint16_t, 2 * k_litlen_symbols> parent{};
    for (unsigned i = 0; i < used; ++i) weight[i] = freq[order[i]];
    unsigned leaf = 0, inner = used, next = used;
    const auto take = [&]() {
        if (leaf < used && (inner >= next || weight[leaf] <= weight[inner])) return leaf++;
        return inner++;
    };
    while (next < 2 * used - 1) {
        const unsigned a = take(), b = take();
        weight[next] = weight[a] + weight[b];
        parent[a] = parent[b] = static_cast<std::uint16_t>(next);
        ++next;
    }
    std::array<std::uint8_t, 2 * k_litlen_symbols> depth{};
    const unsigned root = next - 1;
    depth[root] = 0;
    for (unsigned n = root; n-- > 0;) depth[n] = static_cast<std::uint8_t>(std::min(depth[parent[n]] + 1, 255));

    // Lengths over the limit are clamped, then the Kraft sum is restored by lengthening the
    // deepest codes still under it (miniz's way); the most frequent symbols keep the shortest.
    std::array<unsigned, 16> per_length{};
    for (unsigned i = 0; i < used; ++i) ++per_length[std::min<unsigned>(depth[i], max_bits)];
    std::uint32_t kraft = 0;
    for (unsigned b = 1; b <= max_bits; ++b) kraft += per_length[b] << (max_bits - b);
    while (kraft > (1u << max_bits)) {
        --per_length[max_bits];
        for (unsigned b = max_bits - 1; b > 0; --b)
            if (per_length[b]) {
                --per_length[b];
                per_length[b + 1] += 2;
                break;
            }
        --kraft;
    }
    unsigned i = 0;
    for (unsigned b = max_bits; b > 0; --b)
        for (unsigned k = 0; k < per_length[b]; ++k) lengths[order[i++]] = static_cast<std::uint8_t>(b);
}

constexpr std::array<std::uint8_t, 256> k_reversed_byte = [] {
    std::array<std::uint8_t, 256> table{};
    for (unsigned b = 0; b < 256; ++b)
        for (unsigned k = 0; k < 8; ++k) table[b] = static_cast<std::uint8_t>(table[b] | ((b >> k) & 1u) << (7 - k));
    return table;
}();

// Canonical codes (RFC 1951 3.2.2), bit-reversed: DEFLATE sends a code's first bit first, and
// the writer fills bits from the low end.
void canonical_codes(const std::uint8_t* lengths, unsigned count, std::uint16_t* codes) {
    std::array<std::uint16_t, 16> per_length{}, next{};
    for (unsigned s = 0; s < count; ++s) ++per_length[lengths[s]];
    per_length[0] = 0;
    for (unsigned b = 1, code = 0; b < 16; ++b) {
        code = (code + per_length[b - 1]) << 1;
        next[b] = static_cast<std::uint16_t>(code);
    }
    for (unsigned s = 0; s < count; ++s) {
        const unsigned n = lengths[s];
        if (!n) continue;
        const unsigned code = next[n]++;  // n ≤ 15 bits, reversed within them
        const unsigned reversed = (k_reversed_byte[code & 0xFF] << 8 | k_reversed_byte[code >> 8]) >> (16 - n);
        codes[s] = static_cast<std::uint16_t>(reversed);
    }
}

// [SECTION] The bit writer: bits fill a 64-bit word from the low end, and flush() stores the
// whole word (the buffer keeps 8 bytes of slack) and moves on by the complete bytes.

struct BitWriter {
    std::uint8_t* out;
    std::uint64_t bits = 0;
    unsigned count = 0;

    void put(std::uint64_t value, unsigned n) {  // count + n stays under 64 between flushes
        bits |= value << count;
        count += n;
    }
    void flush() {
        std::uint64_t word = bits;
        if constexpr (std::endian::native == std::endian::big) word = __builtin_bswap64(word);
        std::memcpy(out, &word, 8);
        const unsigned bytes = count >> 3;
        out += bytes;
        bits = bytes == 8 ? 0 : bits >> (8 * bytes);
        count &= 7;
    }
    void align() {  // to the next byte, as a block's end
        count = (count + 7) & ~7u;
        flush();
    }
};

// [SECTION] Counting and writing the tokens

std::uint64_t load64(const std::uint8_t* p) {
    std::uint64_t word;
    std::memcpy(&word, p, 8);
    if constexpr (std::endian::native == std::endian::big) word = __builtin_bswap64(word);
    return word;
}

// Walks `data[0, size)` as the encoder does, calling literal(byte) and match(length) for each
// token, and eight(p) for eight literals at p, the common case in detail. `previous` is the
// byte before data (a run may repeat it), or -1 at the start of the stream. Runs are found 8
// bytes at a time: a run starts where 8 whole bytes repeat the byte before them and ends at the
// first byte that differs. Shorter runs stay literals, which costs little: the repeated byte of
// a filtered frame is mostly 0, the shortest code. One branch per 8 bytes, which goes the same
// way through a flat area or a textured one.
template <class Literal, class Eight, class Match>
void for_each_token(const std::uint8_t* data, std::size_t size, int previous, Literal&& literal, Eight&& eight,
                    Match&& match) {
    std::size_t i = 0;
    if (previous < 0 && size > 0) previous = data[i], literal(data[i++]);
    std::size_t run = 0;
    const auto end_run = [&](std::uint8_t value) {
        for (; run >= 3; run -= std::min(run, k_max_match)) match(std::min(run, k_max_match));
        for (; run > 0; --run) literal(value);
    };
    auto value = static_cast<std::uint8_t>(previous);  // data[i - 1]
    while (i + 8 <= size) {
        const std::uint64_t pattern = 0x0101010101010101ull * value;
        const std::uint64_t diff = load64(data + i) ^ pattern;
        if (diff == 0) {  // a flat area: on 32 bytes at a time while it lasts
            const std::size_t from = i;
            for (i += 8; i + 32 <= size; i += 32)
                if (((load64(data + i) ^ pattern) | (load64(data + i + 8) ^ pattern) |
                     (load64(data + i + 16) ^ pattern) | (load64(data + i + 24) ^ pattern)) != 0)
                    break;
            run += i - from;
            continue;
        }
        if (run == 0) {
            eight(data + i);
        } else {
            const std::size_t same = static_cast<std::size_t>(std::countr_zero(diff)) >> 3;  // the run's last bytes
            run += same;
            end_run(value);
            for (std::size_t k = same; k < 8; ++k) literal(data[i + k]);
        }
        i += 8;
        value = data[i - 1];
    }
    if (run > 0) {
        for (; i < size && data[i] == value; ++i) ++run;
        end_run(value);
    }
    for (; i < size; ++i) literal(data[i]);
}

// [SECTION] The stream

std::size_t row_count(const RowSource& source) {
    return source.row_size ? (source.size + source.row_size - 1) / source.row_size : 0;
}

std::size_t row_length(const RowSource& source, std::size_t y) {
    return std::min(source.row_size, source.size - y * source.row_size);
}

// The rows as stored blocks of at most 64 KiB; returns the end of what was written.
std::uint8_t* put_stored(const RowSource& source, std::uint8_t* scratch, std::uint8_t* out) {
    std::size_t left = source.size, in_block = 0;
    const auto block_header = [&] {
        const std::size_t n = std::min<std::size_t>(left, 65535);
        const std::uint8_t head[5] = {static_cast<std::uint8_t>(n == left ? 1 : 0), static_cast<std::uint8_t>(n),
                                      static_cast<std::uint8_t>(n >> 8), static_cast<std::uint8_t>(~n),
                                      static_cast<std::uint8_t>(~n >> 8)};
        out = std::copy(head, head + 5, out);
        in_block = n;
    };
    if (left == 0) block_header();
    for (std::size_t y = 0, rows = row_count(source); y < rows; ++y) {
        const std::uint8_t* row = source.row(source.context, y, scratch);
        for (std::size_t at = 0, length = row_length(source, y); at < length;) {
            if (in_block == 0) block_header();
            const std::size_t n = std::min(in_block, length - at);
            out = std::copy(row + at, row + at + n, out);
            at += n, in_block -= n, left -= n;
        }
    }
    return out;
}

// The block's header: HLIT, HDIST, HCLEN, the code-length code and the run-length-coded lengths
// of the literal/length and distance codes (RFC 1951 3.2.7).
void put_dynamic_header(BitWriter& w, const std::uint8_t* litlen_lengths, unsigned hlit,
                        const std::uint8_t* dist_lengths, unsigned hdist) {
    std::array<std::uint8_t, k_litlen_symbols + 32> all{};
    std::copy(litlen_lengths, litlen_lengths + hlit, all.begin());
    std::copy(dist_lengths, dist_lengths + hdist, all.begin() + hlit);
    const unsigned total = hlit + hdist;
    struct Item {
        std::uint8_t symbol, extra_bits, extra;
    };
    std::array<Item, k_litlen_symbols + 32> items{};
    unsigned count = 0;
    std::array<std::uint32_t, 19> freq{};
    const auto emit = [&](unsigned symbol, unsigned extra_bits, unsigned extra) {
        items[count++] = {static_cast<std::uint8_t>(symbol), static_cast<std::uint8_t>(extra_bits),
                          static_cast<std::uint8_t>(extra)};
        ++freq[symbol];
    };
    for (unsigned i = 0; i < total;) {
        const std::uint8_t v = all[i];
        unsigned run = 1;
        while (i + run < total && all[i + run] == v) ++run;
        i += run;
        if (v == 0) {
            for (; run >= 11; run -= std::min(run, 138u)) emit(18, 7, std::min(run, 138u) - 11);
            if (run >= 3) emit(17, 3, run - 3), run = 0;
            for (; run > 0; --run) emit(0, 0, 0);
        } else {
            emit(v, 0, 0), --run;
            for (; run >= 3; run -= std::min(run, 6u)) emit(16, 2, std::min(run, 6u) - 3);
            for (; run > 0; --run) emit(v, 0, 0);
        }
    }
    std::array<std::uint8_t, 19> cl_lengths{};
    std::array<std::uint16_t, 19> cl_codes{};
    huffman_lengths(freq.data(), 19, k_max_codelen_bits, cl_lengths.data());
    canonical_codes(cl_lengths.data(), 19, cl_codes.data());
    static constexpr std::uint8_t k_order[19] = {16, 17, 18, 0, 8, 7, 9, 6, 10, 5, 11, 4, 12, 3, 13, 2, 14, 1, 15};
    unsigned hclen = 19;
    while (hclen > 4 && cl_lengths[k_order[hclen - 1]] == 0) --hclen;
    w.put(0b101, 3);  // BFINAL, BTYPE = 2 (dynamic)
    w.put(hlit - 257, 5);
    w.put(hdist - 1, 5);
    w.put(hclen - 4, 4);
    w.flush();
    for (unsigned k = 0; k < hclen; ++k) {
        w.put(cl_lengths[k_order[k]], 3);
        w.flush();
    }
    for (unsigned k = 0; k < count; ++k) {
        w.put(cl_codes[items[k].symbol], cl_lengths[items[k].symbol]);
        w.put(items[k].extra, items[k].extra_bits);
        w.flush();
    }
}

}  // namespace

std::size_t fast_zlib_bound(std::size_t size) { return 2 + size + size / 2 + 1024 + 4; }

std::size_t fast_zlib_compress(const RowSource& source, std::uint8_t* out) {
    out[0] = 0x78;  // deflate, 32 KiB window
    out[1] = 0x01;  // fastest; (0x78 << 8 | 0x01) is a multiple of 31
    std::uint8_t* const block = out + 2;
    const std::size_t rows = row_count(source);
    thread_local std::vector<std::uint8_t> scratch;
    if (scratch.size() < source.row_size) scratch.resize(source.row_size);

    // The table from a sample: every 8th row (all of them when there are few). A count of one
    // more than seen keeps a code for every symbol.
    std::array<std::uint32_t, k_litlen_symbols> freq{};
    const auto count_literal = [&](std::uint8_t b) { ++freq[b]; };
    const auto count_eight = [&](const std::uint8_t* p) {
        for (unsigned k = 0; k < 8; ++k) ++freq[p[k]];
    };
    const auto count_match = [&](std::size_t length) { ++freq[257 + length_code(length)]; };
    for (std::size_t y = 0; y < rows; y += rows < 64 ? 1 : 8) {
        const std::uint8_t* row = source.row(source.context, y, scratch.data());
        for_each_token(row, row_length(source, y), -1, count_literal, count_eight, count_match);
    }
    for (auto& f : freq) f = f * 2 + 1;
    freq[k_end_of_block] = 1;
    std::array<std::uint8_t, k_litlen_symbols> litlen_lengths{};
    std::array<std::uint16_t, k_litlen_symbols> litlen_codes{};
    huffman_lengths(freq.data(), k_litlen_symbols, k_max_literal_bits, litlen_lengths.data());
    canonical_codes(litlen_lengths.data(), k_litlen_symbols, litlen_codes.data());
    // Every match is at distance 1: code 0 of a two-code distance alphabet (one bit, value 0).
    const std::uint8_t dist_lengths[2] = {1, 1};

    // Each match length's whole token, the length's code, its extra bits and the distance's bit,
    // as one value to put (at most 12 + 5 + 1 bits).
    std::array<std::uint32_t, k_max_match + 1> match_bits{};
    std::array<std::uint8_t, k_max_match + 1> match_count{};
    for (std::size_t length = 3; length <= k_max_match; ++length) {
        const unsigned code = length_code(length), symbol = 257 + code, n = litlen_lengths[symbol];
        match_bits[length] = litlen_codes[symbol] | static_cast<std::uint32_t>(length - k_length_base[code]) << n;
        match_count[length] = static_cast<std::uint8_t>(n + k_length_extra[code] + 1);  // the distance bit is 0
    }

    // A literal's code and its length in one word (code in the low 16 bits), so that four are
    // joined in registers and put at once.
    BitWriter w{block};
    std::array<std::uint32_t, 256> literal{};
    for (unsigned b = 0; b < 256; ++b) literal[b] = litlen_codes[b] | std::uint32_t{litlen_lengths[b]} << 16;
    // Joined as a tree (pairs, then the pair of pairs) so the shifts do not wait on each other.
    const auto four = [&](const std::uint8_t* p) {
        const std::uint32_t e0 = literal[p[0]], e1 = literal[p[1]], e2 = literal[p[2]], e3 = literal[p[3]];
        const std::uint32_t n0 = e0 >> 16, n2 = e2 >> 16, n01 = n0 + (e1 >> 16), n23 = n2 + (e3 >> 16);
        const std::uint64_t low = (e0 & 0xFFFF) | std::uint64_t{e1 & 0xFFFF} << n0;
        const std::uint64_t high = (e2 & 0xFFFF) | std::uint64_t{e3 & 0xFFFF} << n2;
        w.put(low | high << n01, n01 + n23);
        w.flush();
    };

    put_dynamic_header(w, litlen_lengths.data(), k_litlen_symbols, dist_lengths, 2);
    const auto put_literal = [&](std::uint8_t b) {
        w.put(litlen_codes[b], litlen_lengths[b]);
        w.flush();
    };
    const auto put_eight = [&](const std::uint8_t* p) {
        four(p);
        four(p + 4);
    };
    const auto put_match = [&](std::size_t length) {
        w.put(match_bits[length], match_count[length]);
        w.flush();
    };
    std::uint32_t adler = 1;
    int previous = -1;  // the last byte of the row before
    for (std::size_t y = 0; y < rows; ++y) {
        const std::uint8_t* row = source.row(source.context, y, scratch.data());
        const std::size_t length = row_length(source, y);
        for_each_token(row, length, previous, put_literal, put_eight, put_match);
        adler = libdeflate_adler32(adler, row, length);
        if (length) previous = row[length - 1];
    }
    w.put(litlen_codes[k_end_of_block], litlen_lengths[k_end_of_block]);
    w.align();

    // Noise compresses to more than it is: store it instead (5 bytes per 64 KiB block).
    std::uint8_t* end = w.out;
    const std::size_t stored_size = source.size + 5 * (source.size / 65535 + 1);
    if (static_cast<std::size_t>(end - block) > stored_size) end = put_stored(source, scratch.data(), block);
    for (int shift = 24; shift >= 0; shift -= 8) *end++ = static_cast<std::uint8_t>(adler >> shift);
    return static_cast<std::size_t>(end - out);
}

std::size_t fast_zlib_compress(const std::uint8_t* data, std::size_t size, std::uint8_t* out) {
    // Rows of 4 KiB found in place, for the sample's sake.
    RowSource source;
    source.context = data;
    source.row = [](const void* context, std::size_t y, std::uint8_t*) {
        return static_cast<const std::uint8_t*>(context) + y * 4096;
    };
    source.row_size = 4096;
    source.size = size;
    return fast_zlib_compress(source, out);
}

}  // namespace tamarin::detail

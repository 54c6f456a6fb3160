// DDS files read by Tamarin itself, for what OpenImageIO does not hand over: a 2D texture's
// stored mip chain and a volume's slices and levels. Only uncompressed 8-bit formats; the rest
// goes to OpenImageIO as before (stored_texture.h). Every size is computed in 64 bits from the
// header and checked against the limits and the file's length before anything is allocated.
//   [SECTION] The header
//   [SECTION] Levels
//   [SECTION] From a file
#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <string>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/file_access.h"
#include "image/png_codec.h"
#include "image/stored_texture.h"

namespace tamarin {
namespace detail {
namespace {

// [SECTION] The header

// Microsoft's DDS_HEADER (124 bytes after the 4-byte magic) and DDS_HEADER_DXT10.
constexpr std::size_t k_header_end = 4 + 124;
constexpr std::size_t k_dx10_size = 20;
constexpr std::uint32_t k_flag_depth = 0x800000, k_flag_mipmap_count = 0x20000;
constexpr std::uint32_t k_pf_alpha_pixels = 0x1, k_pf_fourcc = 0x4, k_pf_rgb = 0x40, k_pf_luminance = 0x20000;
constexpr std::uint32_t k_caps2_cubemap = 0x200, k_caps2_volume = 0x200000;
constexpr std::uint32_t k_dx10_cube = 0x4, k_dx10_texture_2d = 3, k_dx10_texture_3d = 4;

std::uint32_t u32_at(std::string_view bytes, std::size_t offset) {
    std::uint32_t v = 0;
    for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(bytes[offset + static_cast<std::size_t>(i)]);
    return v;
}

std::uint32_t fourcc(const char (&code)[5]) {
    return static_cast<std::uint32_t>(static_cast<unsigned char>(code[0])) |
           static_cast<std::uint32_t>(static_cast<unsigned char>(code[1])) << 8 |
           static_cast<std::uint32_t>(static_cast<unsigned char>(code[2])) << 16 |
           static_cast<std::uint32_t>(static_cast<unsigned char>(code[3])) << 24;
}

// Where each channel's byte lies in a texel of `bytes_per_texel`: the byte whose mask is
// 0xff there; -1 for a channel the format lacks. Masks of other than whole bytes are not ours.
struct Layout {
    int bytes_per_texel = 0;
    int channels = 0;
    std::array<int, 4> byte{-1, -1, -1, -1};
    std::optional<ColorEncoding> encoding;  // DX10 says; the legacy header does not
};

std::optional<int> byte_of_mask(std::uint32_t mask, int bytes_per_texel) {
    for (int b = 0; b < bytes_per_texel; ++b)
        if (mask == 0xffu << (8 * b)) return b;
    return std::nullopt;
}

std::optional<Layout> legacy_layout(std::string_view bytes) {
    const std::uint32_t flags = u32_at(bytes, 80), bits = u32_at(bytes, 88);
    if (flags & k_pf_fourcc) return std::nullopt;
    if (bits != 8 && bits != 16 && bits != 24 && bits != 32) return std::nullopt;
    Layout layout;
    layout.bytes_per_texel = static_cast<int>(bits / 8);
    const bool alpha = (flags & k_pf_alpha_pixels) && u32_at(bytes, 104) != 0;
    std::vector<std::uint32_t> masks;
    if (flags & k_pf_rgb) masks = {u32_at(bytes, 92), u32_at(bytes, 96), u32_at(bytes, 100)};
    else if (flags & k_pf_luminance) masks = {u32_at(bytes, 92)};
    else return std::nullopt;
    if (alpha) masks.push_back(u32_at(bytes, 104));
    for (std::size_t c = 0; c < masks.size(); ++c) {
        const auto b = byte_of_mask(masks[c], layout.bytes_per_texel);
        if (!b) return std::nullopt;
        layout.byte[c] = *b;
    }
    layout.channels = static_cast<int>(masks.size());
    return layout;
}

std::optional<Layout> dx10_layout(std::uint32_t dxgi_format) {
    Layout layout{4, 4, {0, 1, 2, 3}, ColorEncoding::linear};
    switch (dxgi_format) {
        case 28: return layout;  // R8G8B8A8_UNORM
        case 29: layout.encoding = ColorEncoding::srgb; return layout;
        case 87: layout.byte = {2, 1, 0, 3}; return layout;  // B8G8R8A8_UNORM
        case 91: layout.byte = {2, 1, 0, 3}; layout.encoding = ColorEncoding::srgb; return layout;
        default: return std::nullopt;
    }
}

Diagnostic corrupt(const std::string& why) { return Diagnostic::error("corrupt DDS file: " + why); }

std::string size_text(std::uint64_t w, std::uint64_t h, std::uint64_t d, bool volume) {
    return std::to_string(w) + "x" + std::to_string(h) + (volume ? "x" + std::to_string(d) : "");
}

}  // namespace

// [SECTION] Levels

Expected<std::optional<StoredTexture>> decode_dds(std::string_view bytes, const ImageLimits& limits,
                                                  std::optional<ColorEncoding> encoding) {
    if (bytes.size() < 4 || bytes.substr(0, 4) != "DDS ") return corrupt("no 'DDS ' signature");
    if (bytes.size() < k_header_end)
        return corrupt("truncated header (" + std::to_string(bytes.size()) + " bytes; the header is 128)");
    if (u32_at(bytes, 4) != 124) return corrupt("header size " + std::to_string(u32_at(bytes, 4)) + ", expected 124");
    if (u32_at(bytes, 76) != 32)
        return corrupt("pixel format size " + std::to_string(u32_at(bytes, 76)) + ", expected 32");
    const std::uint32_t flags = u32_at(bytes, 8), caps2 = u32_at(bytes, 112);
    if (caps2 & k_caps2_cubemap) return std::optional<StoredTexture>{};  // OpenImageIO's cube_strip
    bool volume = (caps2 & k_caps2_volume) != 0;
    std::size_t data = k_header_end;
    std::optional<Layout> layout;
    if ((u32_at(bytes, 80) & k_pf_fourcc) && u32_at(bytes, 84) == fourcc("DX10")) {
        if (bytes.size() < k_header_end + k_dx10_size) return corrupt("truncated DX10 header");
        const std::uint32_t dimension = u32_at(bytes, 132), misc = u32_at(bytes, 136), array_size = u32_at(bytes, 140);
        if ((misc & k_dx10_cube) || (dimension != k_dx10_texture_2d && dimension != k_dx10_texture_3d))
            return std::optional<StoredTexture>{};
        if (array_size > 1) return corrupt("an array of " + std::to_string(array_size) + " textures; Tamarin reads one");
        volume = dimension == k_dx10_texture_3d;
        layout = dx10_layout(u32_at(bytes, 128));
        data += k_dx10_size;
    } else {
        layout = legacy_layout(bytes);
    }
    if (!layout) return std::optional<StoredTexture>{};  // compressed or another format: OpenImageIO's

    const std::uint64_t width = u32_at(bytes, 16), height = u32_at(bytes, 12);
    const std::uint64_t depth = volume ? std::max<std::uint32_t>(1, u32_at(bytes, 24)) : 1;
    if (volume && !(flags & k_flag_depth) && u32_at(bytes, 24) > 1)
        return corrupt("a volume of depth " + std::to_string(depth) + " without the header's depth flag");
    if (const std::string why = check_limits(static_cast<std::int64_t>(width), static_cast<std::int64_t>(height), limits);
        !why.empty())
        return Diagnostic::error(why);
    if (depth > static_cast<std::uint64_t>(limits.max_dimension))
        return Diagnostic::error("volume is " + std::to_string(depth) + " slices deep, more than the limit of " +
                                 std::to_string(limits.max_dimension));
    if (width * height * depth > limits.max_pixels)
        return Diagnostic::error("volume is " + size_text(width, height, depth, true) + " (" +
                                 std::to_string(width * height * depth) + " texels), more than the limit of " +
                                 std::to_string(limits.max_pixels));
    const auto full_chain = static_cast<int>(std::bit_width(std::max({width, height, depth})));
    const std::uint32_t stated = (flags & k_flag_mipmap_count) ? u32_at(bytes, 28) : 0;
    const int levels = stated == 0 ? 1 : static_cast<int>(std::min<std::uint32_t>(stated, 64));
    if (stated > static_cast<std::uint32_t>(full_chain))
        return corrupt("the header says " + std::to_string(stated) + " mip levels, but a " +
                       size_text(width, height, depth, volume) + " texture has at most " + std::to_string(full_chain));

    StoredTexture stored;
    stored.volume = volume;
    stored.depth = static_cast<int>(depth);
    const ColorEncoding decoded = encoding.value_or(layout->encoding.value_or(ColorEncoding::srgb));
    const auto texel_bytes = static_cast<std::uint64_t>(layout->bytes_per_texel);
    std::uint64_t offset = data;
    for (int level = 0; level < levels; ++level) {
        const std::uint64_t w = std::max<std::uint64_t>(1, width >> level), h = std::max<std::uint64_t>(1, height >> level),
                            d = std::max<std::uint64_t>(1, depth >> level);
        const std::uint64_t size = w * h * d * texel_bytes;
        if (offset + size > bytes.size())
            return corrupt("truncated: level " + std::to_string(level) + " (" + size_text(w, h, d, volume) + ") needs " +
                           std::to_string(size) + " bytes at offset " + std::to_string(offset) + ", but the file has " +
                           std::to_string(bytes.size()) + " bytes");
        Image image = make_image(static_cast<int>(w), static_cast<int>(h * d), layout->channels, PixelType::u8, decoded);
        const auto* src = reinterpret_cast<const std::uint8_t*>(bytes.data() + offset);
        const std::size_t texels = static_cast<std::size_t>(w * h * d);
        const auto channels = static_cast<std::size_t>(layout->channels);
        for (std::size_t t = 0; t < texels; ++t)
            for (std::size_t c = 0; c < channels; ++c)
                image.pixels[t * channels + c] = src[t * texel_bytes + static_cast<std::size_t>(layout->byte[c])];
        stored.levels.push_back(std::move(image));
        offset += size;
    }
    return std::optional<StoredTexture>{std::move(stored)};
}

}  // namespace detail

// [SECTION] From a file

Expected<StoredTexture> load_stored_texture(const std::filesystem::path& file, const ImageLimits& limits,
                                            std::optional<ColorEncoding> encoding) {
    const auto single = [&]() -> Expected<StoredTexture> {
        auto image = load_image(file, limits, encoding);
        if (!image) return image.error();
        StoredTexture stored;
        stored.levels.push_back(std::move(*image));
        return stored;
    };
    // Confined and checked (a regular file within the limits) before a byte is read; load_image
    // words the refusal.
    if (!check_readable_file(file, FileLimits{limits.max_file_bytes, limits.roots})) return single();
    // Non-blocking, so a file swapped for a FIFO since the check does not hang the peek.
    char magic[4] = {};
    const int fd = ::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) return single();
    struct stat status {};
    const bool regular = ::fstat(fd, &status) == 0 && S_ISREG(status.st_mode);
    const ssize_t got = regular ? ::read(fd, magic, sizeof magic) : -1;
    ::close(fd);
    if (got != static_cast<ssize_t>(sizeof magic) || std::memcmp(magic, "DDS ", 4) != 0) return single();
    auto bytes = read_file_contents(file, FileLimits{limits.max_file_bytes, limits.roots});
    if (!bytes) {
        Diagnostic d = bytes.error();
        d.file = file.string();
        return d;
    }
    auto decoded = detail::decode_dds(*bytes, limits, encoding);
    if (!decoded) {
        Diagnostic d = decoded.error();
        d.file = file.string();
        return d;
    }
    if (!*decoded) return single();
    return std::move(**decoded);
}

}  // namespace tamarin

// [SECTION] A buffer's values, by its block's layout
// [SECTION] Comparing with a golden
// [SECTION] Writing a frame's buffers
#include "app/buffer_dump.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>

#include "core/atomic_file.h"
#include "core/file_access.h"
#include "live/session.h"
#include "render/compute_resources.h"
#include "render/technique_renderer.h"

namespace tamarin {

namespace fs = std::filesystem;

namespace {

// [SECTION] A buffer's values, by its block's layout

// One value of the buffer: a named member element, its GL type and where its scalars are.
struct Value {
    std::string name;
    GLenum type = 0;
    std::vector<std::size_t> words;  // the 4-byte words of its scalars, in order (matrices by column)
};

std::string with_index(std::string name, bool last, std::uint64_t index) {
    const std::size_t at = last ? name.rfind("[0]") : name.find("[0]");
    if (at != std::string::npos) name.replace(at, 3, "[" + std::to_string(index) + "]");
    return name;
}

// Every value the bytes hold: by the block when a program declares one, else as the manifest's
// element type, element after element.
void for_each_value(const ComputeResources::BufferView& view, std::size_t size, const std::function<void(const Value&)>& out) {
    if (!view.block) {
        const AttributeType type = view.plan->type;
        const GLenum gl = type.scalar == AttributeScalar::f32 ? GL_FLOAT : type.scalar == AttributeScalar::i32 ? GL_INT : GL_UNSIGNED_INT;
        const std::size_t stride = element_bytes(type);
        for (std::size_t e = 0; e * stride + stride <= size; ++e) {
            Value v{"[" + std::to_string(e) + "]", gl, {}};
            for (int c = 0; c < type.components; ++c) v.words.push_back(e * stride / 4 + static_cast<std::size_t>(c));
            out(v);
        }
        return;
    }
    const gl::StorageBlock& block = *view.block;
    for (const auto& m : block.members) {
        const bool top_runtime = m.top_level_array_size == 0;
        const bool self_runtime = m.array_size == 0;
        const std::size_t offset = static_cast<std::size_t>(m.offset);
        const auto runtime_count = [&](std::size_t stride) -> std::uint64_t {
            return stride == 0 || size < offset ? 0 : (size - offset) / stride + ((size - offset) % stride >= 4 ? 1 : 0);
        };
        const std::uint64_t tops = top_runtime ? runtime_count(static_cast<std::size_t>(m.top_level_array_stride))
                                               : static_cast<std::uint64_t>(std::max(m.top_level_array_size, 1));
        const std::uint64_t elements = self_runtime ? runtime_count(static_cast<std::size_t>(m.array_stride))
                                                    : static_cast<std::uint64_t>(std::max(m.array_size, 1));
        const int columns = m.type == GL_FLOAT_MAT2 ? 2 : m.type == GL_FLOAT_MAT3 ? 3 : m.type == GL_FLOAT_MAT4 ? 4 : 1;
        const int per_column = gl::scalar_count(m.type) / columns;
        for (std::uint64_t t = 0; t < tops; ++t)
            for (std::uint64_t i = 0; i < elements; ++i) {
                std::string name = m.name;
                if (tops > 1 || top_runtime) name = with_index(name, false, t);
                if (elements > 1 || self_runtime) name = with_index(name, true, i);
                Value v{name, m.type, {}};
                const std::size_t base = offset + t * static_cast<std::size_t>(m.top_level_array_stride) +
                                         i * static_cast<std::size_t>(m.array_stride);
                for (int c = 0; c < columns; ++c)
                    for (int r = 0; r < per_column; ++r)
                        v.words.push_back((base + static_cast<std::size_t>(c * m.matrix_stride) + static_cast<std::size_t>(r) * 4) / 4);
                if (v.words.empty() || v.words.back() * 4 + 4 > size) return;  // past the end: the rest is too
                out(v);
            }
    }
}

std::uint32_t word(const std::vector<std::uint8_t>& bytes, std::size_t w) {
    std::uint32_t bits = 0;
    std::memcpy(&bits, bytes.data() + w * 4, 4);
    return bits;
}

std::string scalar_text(GLenum scalar, std::uint32_t bits) {
    char text[32];
    if (scalar == GL_FLOAT) {
        float f = 0;
        std::memcpy(&f, &bits, 4);
        std::snprintf(text, sizeof text, "%.9g", static_cast<double>(f));  // round-trips a float
    } else if (scalar == GL_INT) {
        std::snprintf(text, sizeof text, "%d", static_cast<int>(static_cast<std::int32_t>(bits)));
    } else if (scalar == GL_BOOL) {
        return bits ? "true" : "false";
    } else {
        std::snprintf(text, sizeof text, "%u", bits);
    }
    return text;
}

std::string buffer_text(const ComputeResources::BufferView& view, const std::vector<std::uint8_t>& bytes) {
    std::string text = "# buffer " + view.name + ": " + std::to_string(bytes.size()) + " bytes" +
                       (view.block ? ", laid out as block " + view.block->name + " (std430, from the program's reflection)"
                                   : ", as " + std::string(attribute_type_name(view.plan->type)) + " elements") +
                       "\n";
    for_each_value(view, bytes.size(), [&](const Value& v) {
        const GLenum scalar = gl::scalar_type(v.type);
        text += v.name + " = ";
        if (v.words.size() > 1) text += "(";
        for (std::size_t k = 0; k < v.words.size(); ++k)
            text += (k ? ", " : "") + scalar_text(scalar, word(bytes, v.words[k]));
        text += v.words.size() > 1 ? ")\n" : "\n";
    });
    return text;
}

// [SECTION] Comparing with a golden

void compare_with_golden(const ComputeResources::BufferView& view, const std::vector<std::uint8_t>& actual,
                         const fs::path& golden_file, double tolerance, FrameComparison& result) {
    std::error_code ec;
    if (!fs::exists(golden_file, ec)) {
        result.outcome = FrameOutcome::missing_golden;
        result.message = "no golden buffer for '" + result.technique + "' frame " + std::to_string(result.frame) +
                         ": run with --dump-buffers --update-goldens DIR to write it";
        return;
    }
    FileLimits limits;
    limits.max_bytes = std::uint64_t{1} << 30;
    auto golden = read_file_contents(golden_file, limits);
    if (!golden) {
        result.outcome = FrameOutcome::error;
        result.message = format_diagnostic(golden.error());
        return;
    }
    if (golden->size() != actual.size()) {
        result.outcome = FrameOutcome::mismatch;
        result.message = "the buffer is " + std::to_string(actual.size()) + " bytes, its golden " +
                         std::to_string(golden->size());
        return;
    }
    const std::vector<std::uint8_t> expected(golden->begin(), golden->end());
    std::uint64_t compared = 0, failing = 0;
    double largest = 0.0;
    std::string first;
    for_each_value(view, actual.size(), [&](const Value& v) {
        const GLenum scalar = gl::scalar_type(v.type);
        for (const std::size_t w : v.words) {
            const std::uint32_t a = word(actual, w), g = word(expected, w);
            bool same = a == g;
            if (scalar == GL_FLOAT && !same) {
                float fa = 0, fg = 0;
                std::memcpy(&fa, &a, 4);
                std::memcpy(&fg, &g, 4);
                const double d = std::fabs(static_cast<double>(fa) - static_cast<double>(fg));
                same = d <= tolerance * std::max(1.0, std::fabs(static_cast<double>(fg)));
                if (std::isfinite(d)) largest = std::max(largest, d);
            } else if (!same) {
                largest = std::max(largest, 1.0);
            }
            ++compared;
            if (!same && failing++ == 0)
                first = v.name + " is " + scalar_text(scalar, a) + ", golden " + scalar_text(scalar, g);
        }
    });
    result.max_error = largest;
    result.failing_pixels = failing;
    result.pixel_count = compared;
    result.outcome = failing ? FrameOutcome::mismatch : FrameOutcome::ok;
    if (failing)
        result.message = std::to_string(failing) + " of " + std::to_string(compared) + " values differ (integers "
                         "exactly, floats within " + std::to_string(tolerance) + "); first: " + first;
}

}  // namespace

// [SECTION] Writing a frame's buffers

bool dump_buffers(TechniqueRenderer& technique, int frame, const BufferDumpOptions& options,
                  const FrameComparison& frame_entry, std::vector<FrameComparison>& results) {
    bool written = true;
    char file_name[32];
    std::snprintf(file_name, sizeof file_name, "frame_%04d", frame);
    for (const auto& view : technique.resources().buffer_views()) {
        const auto bytes = technique.resources().read_buffer(view.name);
        if (!bytes) continue;
        FrameComparison result = frame_entry;
        result.technique = technique.name() + ".buffer." + view.name;
        result.frame = frame;
        result.item = -1;  // not a work item of its own: a rerun replays frames, which rewrite buffers
        result.outcome = FrameOutcome::ok;
        result.message.clear();
        const fs::path relative = fs::path(technique.name()) / "buffers" / view.name;
        const fs::path bin = options.out / relative / (std::string(file_name) + ".bin");
        const fs::path txt = options.out / relative / (std::string(file_name) + ".txt");
        const std::string_view raw(reinterpret_cast<const char*>(bytes->data()), bytes->size());
        Status saved = refuse_links_below(options.out, options.out / relative);
        if (saved) saved = write_file_atomically(bin, raw);
        if (saved) saved = write_file_atomically(txt, buffer_text(view, *bytes));
        if (saved && options.goldens) {
            saved = refuse_links_below(*options.goldens, *options.goldens / relative);
            if (saved) saved = write_file_atomically(*options.goldens / relative / (std::string(file_name) + ".bin"), raw);
        }
        if (!saved) {
            print_diagnostic(saved.error());
            result.outcome = FrameOutcome::error;
            result.message = format_diagnostic(saved.error());
            written = false;
        } else {
            result.image = bin;
            std::printf("%s\n", bin.string().c_str());
            if (options.compare) {
                result.golden = *options.compare / relative / (std::string(file_name) + ".bin");
                compare_with_golden(view, *bytes, result.golden, options.tolerance, result);
                std::printf("%s: %s%s%s\n", bin.string().c_str(),
                            result.outcome == FrameOutcome::mismatch ? "MISMATCH" : outcome_name(result.outcome),
                            result.message.empty() ? "" : ": ", result.message.c_str());
            }
        }
        if (options.compare || !saved) results.push_back(std::move(result));
    }
    return written;
}

}  // namespace tamarin

// Contact sheets: cells are pasted into the sheet and labels drawn with OpenImageIO's
// FreeType-based ImageBufAlgo::render_text. Built into tamarin_image_oiio.so; the executable's
// make_contact_sheet (oiio_module.cpp) loads it and calls oiio_make_contact_sheet.
#include "image/contact_sheet.h"
#include "image/oiio_backend.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/strutil.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>

namespace tamarin {
namespace {

// Dark neutral grey: images of any brightness stand out against it, and light text reads well.
constexpr std::uint8_t background[3] = {0x20, 0x20, 0x24};
constexpr float text_value = 0.9f;  // sRGB-encoded, all three channels

// The explicit Debian path comes first so every Debian machine draws with the same file; OIIO's
// name lookup (its font search path, $OPENIMAGEIO_FONTS, /usr/share/fonts …) is the fallback.
constexpr const char* font_file = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
constexpr const char* font_name = "DejaVuSans";
constexpr const char* font_package = "fonts-dejavu-core";

// ASCII, since OIIO 2.4 cannot draw U+2026 (see text_for_oiio).
constexpr const char* ellipsis = "...";
// Measures the tallest ascender and the deepest descender, so all labels drawn at one size share
// one baseline whatever letters they contain.
constexpr const char* reference_text = "Hg";

std::string size_text(const Image& image) {
    return std::to_string(image.width) + "x" + std::to_string(image.height);
}

std::string describe(const std::vector<LabeledImage>& images, std::size_t i) {
    if (images[i].label.empty()) return "#" + std::to_string(i + 1);
    return "'" + images[i].label + "'";
}

Diagnostic sheet_error(const std::string& message) {
    return Diagnostic::error("contact sheet: " + message);
}

std::optional<Diagnostic> check_options(const ContactSheetOptions& options) {
    if (options.columns < 0)
        return sheet_error("columns must be 0 (automatic) or more, not " +
                           std::to_string(options.columns));
    if (options.padding < 0)
        return sheet_error("padding must be 0 or more, not " + std::to_string(options.padding));
    if (options.label_height < 0)
        return sheet_error("label_height must be 0 (automatic) or more, not " +
                           std::to_string(options.label_height));
    // Also refuses NaN.
    if (!(options.font_size >= 1.0f && options.font_size <= 1000.0f))
        return sheet_error("font_size must be between 1 and 1000 pixels, not " +
                           std::to_string(options.font_size));
    return std::nullopt;
}

std::optional<Diagnostic> check_images(const std::vector<LabeledImage>& images) {
    if (images.empty()) return sheet_error("no images to put on the sheet");
    for (std::size_t i = 0; i < images.size(); ++i) {
        const Image& image = images[i].image;
        if (image.empty())
            return sheet_error("image " + describe(images, i) + " is empty (" +
                               size_text(image) + ")");
        if (image.channels < 1 || image.channels > 4 ||
            image.pixels.size() != image.byte_size())
            return sheet_error("image " + describe(images, i) + " is invalid (" +
                               size_text(image) + ", " + std::to_string(image.channels) +
                               " channels, " + std::to_string(image.pixels.size()) + " bytes)");
        const Image& first = images.front().image;
        if (image.width != first.width || image.height != first.height)
            return sheet_error("image " + describe(images, i) + " is " + size_text(image) +
                               " but " + describe(images, 0) + " is " + size_text(first) +
                               "; all images must have the same size");
    }
    return std::nullopt;
}

// [0, 1], with NaN as 0.
float unit(float v) { return v > 0.0f ? std::min(v, 1.0f) : 0.0f; }

std::uint8_t to_byte(float encoded) {
    return static_cast<std::uint8_t>(std::lround(unit(encoded) * 255.0f));
}

// The image as tightly packed 8-bit sRGB RGB, the sheet's own format.
std::vector<std::uint8_t> to_srgb_rgb(const Image& image) {
    const std::size_t count = static_cast<std::size_t>(image.width) * image.height;
    const int n = image.channels;
    const bool has_alpha = n == 2 || n == 4;
    const bool u8 = image.type == PixelType::u8;
    const bool linear = !u8 || image.encoding == ColorEncoding::linear;
    float background_linear[3];
    for (int k = 0; k < 3; ++k) background_linear[k] = srgb_to_linear(background[k] / 255.0f);

    auto value = [&](std::size_t index) {
        if (u8) return image.pixels[index] / 255.0f;
        float v;
        std::memcpy(&v, image.pixels.data() + index * sizeof(float), sizeof v);
        return v;
    };

    std::vector<std::uint8_t> out(count * 3);
    for (std::size_t p = 0; p < count; ++p) {
        const std::size_t base = p * static_cast<std::size_t>(n);
        const bool opaque_u8 = u8 && (!has_alpha || image.pixels[base + n - 1] == 255);
        const float alpha = has_alpha ? unit(value(base + n - 1)) : 1.0f;
        for (int k = 0; k < 3; ++k) {
            const std::size_t index = base + (n >= 3 ? k : 0);  // grey is replicated
            if (opaque_u8 && !linear) {  // sRGB bytes as they are: no round trip through float
                out[p * 3 + k] = image.pixels[index];
                continue;
            }
            const float v = linear ? unit(value(index)) : srgb_to_linear(value(index));
            out[p * 3 + k] = to_byte(linear_to_srgb(v * alpha + background_linear[k] * (1 - alpha)));
        }
    }
    return out;
}

Expected<std::string> find_font() {
    for (const char* candidate : {font_file, font_name})
        if (OIIO::ImageBufAlgo::text_size(reference_text, 16, candidate).defined())
            return std::string(candidate);
    return sheet_error(std::string("cannot find the label font DejaVu Sans (looked for ") +
                       font_file + " and for \"" + font_name +
                       "\" on OpenImageIO's font search path); the Debian package " +
                       font_package + " provides it");
}

// Code points of a UTF-8 string, each as its byte sequence (invalid bytes stand alone).
std::vector<std::string> code_points(const std::string& text) {
    std::vector<std::string> out;
    for (char c : text) {
        const bool continuation = (static_cast<unsigned char>(c) & 0xC0) == 0x80;
        if (continuation && !out.empty())
            out.back() += c;
        else
            out.emplace_back(1, c);
    }
    return out;
}

// OIIO 2.4's UTF-8 decoder keeps only the last byte's bits of a multi-byte character (later
// releases fix it), so render_text would draw "é" as a control code. Probed rather than assumed,
// so a fixed OIIO draws the real characters.
bool oiio_decodes_utf8() {
    static const bool works = [] {
        std::vector<std::uint32_t> decoded;
        OIIO::Strutil::utf8_to_unicode("\xC3\xA9\xE2\x80\xA6", decoded);
        return decoded == std::vector<std::uint32_t>{0xE9, 0x2026};
    }();
    return works;
}

// The label as render_text should get it: one line (control characters such as newlines become
// spaces), and '?' for each non-ASCII character that OIIO would draw wrongly.
std::string text_for_oiio(const std::string& label) {
    const bool keep_unicode = oiio_decodes_utf8();
    std::string out;
    for (const std::string& point : code_points(label)) {
        const auto first = static_cast<unsigned char>(point[0]);
        if (first < 0x20 || first == 0x7F)
            out += ' ';
        else if (first >= 0x80 && !keep_unicode)
            out += '?';
        else
            out += point;
    }
    return out;
}

bool blank(const std::string& text) {
    return std::all_of(text.begin(), text.end(), [](char c) { return c == ' '; });
}

class LabelFont {
public:
    explicit LabelFont(std::string font) : m_font(std::move(font)) {}
    const std::string& name() const { return m_font; }

    // Ink bounds of `text` relative to the left end of its baseline.
    Expected<OIIO::ROI> measure(const std::string& text, int px) const {
        const OIIO::ROI roi = OIIO::ImageBufAlgo::text_size(text, px, m_font);
        if (!roi.defined() || roi.xend < roi.xbegin)
            return sheet_error("cannot measure label '" + text + "' with font " + m_font +
                               " at " + std::to_string(px) + " pixels");
        return roi;
    }

private:
    std::string m_font;
};

struct FittedLabel {
    std::string text;  // "" when not even an ellipsis fits
    int px = 0;
};

// The largest size from max_px down to min_px at which the label fits `width`; failing that,
// the longest prefix that fits with an ellipsis at min_px.
Expected<FittedLabel> fit_label(const LabelFont& font, const std::string& text, int width,
                                int max_px, int min_px) {
    for (int px = max_px; px >= min_px; --px) {
        const auto bounds = font.measure(text, px);
        if (!bounds) return bounds.error();
        if (bounds->width() <= width) return FittedLabel{text, px};
    }

    const std::vector<std::string> points = code_points(text);
    auto truncated = [&](std::size_t keep) {
        std::string s;
        for (std::size_t i = 0; i < keep; ++i) s += points[i];
        while (!s.empty() && s.back() == ' ') s.pop_back();
        return s + ellipsis;
    };
    // Binary search for the longest prefix that fits; `best` stays empty if none does.
    std::string best;
    std::size_t low = 0, high = points.size() - 1;  // the whole text is known not to fit
    while (low <= high) {
        const std::size_t mid = low + (high - low) / 2;
        const std::string candidate = truncated(mid);
        const auto bounds = font.measure(candidate, min_px);
        if (!bounds) return bounds.error();
        if (bounds->width() <= width) {
            best = candidate;
            low = mid + 1;
        } else {
            if (mid == 0) break;
            high = mid - 1;
        }
    }
    return FittedLabel{best, min_px};
}

// The largest size not above `px` at which the reference text fits `height`.
Expected<int> fit_height(const LabelFont& font, int px, int height) {
    for (; px > 1; --px) {
        const auto bounds = font.measure(reference_text, px);
        if (!bounds) return bounds.error();
        if (bounds->height() <= height) break;
    }
    return px;
}

// Draws the label into a buffer of its own, the size of the label area, and pastes that: the
// buffer's edges clip the text, and OIIO 2.4's render_text ignores its `roi` argument.
Status draw_label(OIIO::ImageBuf& sheet, int x, int y, int width, int height,
                  const LabelFont& font, const FittedLabel& label) {
    namespace iba = OIIO::ImageBufAlgo;
    const float fill[3] = {background[0] / 255.0f, background[1] / 255.0f,
                           background[2] / 255.0f};
    OIIO::ImageBuf area(OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::UINT8));
    if (!iba::fill(area, fill))
        return sheet_error("cannot fill a label area: " + area.geterror());

    const auto reference = font.measure(reference_text, label.px);
    if (!reference) return reference.error();
    const auto bounds = font.measure(label.text, label.px);
    if (!bounds) return bounds.error();
    // Centred by ink bounds, which is what the eye sees; integer arithmetic keeps it exact.
    const int baseline = (height - reference->height()) / 2 - reference->ybegin;
    const int left = (width - bounds->width()) / 2 - bounds->xbegin;
    const float colour[3] = {text_value, text_value, text_value};
    if (!iba::render_text(area, left, baseline, label.text, label.px, font.name(), colour))
        return sheet_error("cannot draw label '" + label.text + "' with font " + font.name() +
                           ": " + area.geterror() + " (the Debian package " + font_package +
                           " provides DejaVu Sans)");
    if (!iba::paste(sheet, x, y, 0, 0, area))
        return sheet_error("cannot place label '" + label.text + "': " + sheet.geterror());
    return ok_status();
}

}  // namespace

namespace detail {

Expected<Image> oiio_make_contact_sheet(const std::vector<LabeledImage>& images,
                                        const ContactSheetOptions& options) {
    if (auto error = check_options(options)) return *error;
    if (auto error = check_images(images)) return *error;

    const int cell_width = images.front().image.width;
    const int cell_height = images.front().image.height;
    const auto count = static_cast<std::int64_t>(images.size());
    const std::int64_t columns =
        options.columns > 0
            ? std::min<std::int64_t>(options.columns, count)
            : static_cast<std::int64_t>(std::ceil(std::sqrt(static_cast<double>(count))));
    const std::int64_t rows = (count + columns - 1) / columns;
    const int font_px = static_cast<int>(std::lround(options.font_size));
    const int label_height = options.label_height > 0
                                 ? options.label_height
                                 : static_cast<int>(std::ceil(options.font_size * 1.5f));
    const int padding = options.padding;

    // In 64 bits: a big gallery must be refused, not wrapped around.
    const std::int64_t sheet_width = columns * cell_width + (columns + 1) * padding;
    const std::int64_t sheet_height =
        rows * (std::int64_t{cell_height} + label_height) + (rows + 1) * padding;
    const ImageLimits limits;
    if (sheet_width > limits.max_dimension || sheet_height > limits.max_dimension ||
        static_cast<std::uint64_t>(sheet_width * sheet_height) > limits.max_pixels)
        return sheet_error(std::to_string(count) + " images of " +
                           size_text(images.front().image) + " make a sheet of " +
                           std::to_string(sheet_width) + "x" + std::to_string(sheet_height) +
                           " pixels, more than the limit of " +
                           std::to_string(limits.max_dimension) + " pixels per side or " +
                           std::to_string(limits.max_pixels) + " pixels");

    auto font_file_found = find_font();
    if (!font_file_found) return font_file_found.error();
    const LabelFont font(std::move(*font_file_found));

    Image sheet = make_image(static_cast<int>(sheet_width), static_cast<int>(sheet_height), 3,
                             PixelType::u8, ColorEncoding::srgb);
    // The ImageBuf writes straight into the result's pixels.
    OIIO::ImageBuf buffer(OIIO::ImageSpec(sheet.width, sheet.height, 3, OIIO::TypeDesc::UINT8),
                          sheet.pixels.data());
    const float fill[3] = {background[0] / 255.0f, background[1] / 255.0f,
                           background[2] / 255.0f};
    if (!OIIO::ImageBufAlgo::fill(buffer, fill))
        return sheet_error("cannot fill the background: " + buffer.geterror());

    const auto max_px = fit_height(font, font_px, label_height);
    if (!max_px) return max_px.error();
    const int min_px = std::min(*max_px, std::max(8, *max_px * 3 / 4));
    // One pixel of margin each side keeps neighbouring labels from touching.
    const int label_width = cell_width > 2 ? cell_width - 2 : cell_width;

    for (std::size_t i = 0; i < images.size(); ++i) {
        const auto column = static_cast<int>(static_cast<std::int64_t>(i) % columns);
        const auto row = static_cast<int>(static_cast<std::int64_t>(i) / columns);
        const int x = padding + column * (cell_width + padding);
        const int y = padding + row * (cell_height + label_height + padding);

        std::vector<std::uint8_t> pixels = to_srgb_rgb(images[i].image);
        const OIIO::ImageBuf cell(
            OIIO::ImageSpec(cell_width, cell_height, 3, OIIO::TypeDesc::UINT8), pixels.data());
        if (!OIIO::ImageBufAlgo::paste(buffer, x, y, 0, 0, cell))
            return sheet_error("cannot place image " + describe(images, i) + ": " +
                               buffer.geterror());

        const std::string text = text_for_oiio(images[i].label);
        if (blank(text)) continue;
        const auto label = fit_label(font, text, label_width, *max_px, min_px);
        if (!label) return label.error();
        if (label->text.empty()) continue;  // the cell is narrower than an ellipsis
        if (auto drawn = draw_label(buffer, x, y + cell_height, cell_width, label_height, font,
                                    *label);
            !drawn)
            return drawn.error();
    }
    return sheet;
}

}  // namespace detail
}  // namespace tamarin

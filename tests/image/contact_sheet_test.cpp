#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "image/contact_sheet.h"
#include "temp_folder.h"

namespace tamarin {
namespace {

namespace fs = std::filesystem;

using Rgb = std::array<std::uint8_t, 3>;

Image solid(int width, int height, std::array<std::uint8_t, 4> rgba, int channels = 4) {
    Image image = make_image(width, height, channels, PixelType::u8, ColorEncoding::srgb);
    for (std::size_t i = 0; i < image.pixels.size(); ++i)
        image.pixels[i] = rgba[i % static_cast<std::size_t>(channels)];
    return image;
}

Image solid_f32(int width, int height, std::array<float, 3> rgb) {
    Image image = make_image(width, height, 3, PixelType::f32, ColorEncoding::linear);
    for (std::size_t i = 0; i < image.pixels.size() / sizeof(float); ++i)
        std::memcpy(image.pixels.data() + i * sizeof(float), &rgb[i % 3], sizeof(float));
    return image;
}

Rgb texel(const Image& sheet, int x, int y) {
    const std::uint8_t* p =
        sheet.pixels.data() + (static_cast<std::size_t>(y) * sheet.width + x) * 3;
    return {p[0], p[1], p[2]};
}

// Where cell i's image starts, for a sheet laid out with these options.
struct Origin {
    int x, y;
};
Origin cell_origin(int i, int columns, int width, int height, int padding, int label_height) {
    return {padding + (i % columns) * (width + padding),
            padding + (i / columns) * (height + label_height + padding)};
}

Image make(const std::vector<LabeledImage>& images, const ContactSheetOptions& options = {}) {
    auto sheet = make_contact_sheet(images, options);
    EXPECT_TRUE(sheet.ok()) << format_diagnostic(sheet.error());
    if (!sheet.ok()) return {};
    EXPECT_EQ(sheet->channels, 3);
    EXPECT_EQ(sheet->type, PixelType::u8);
    EXPECT_EQ(sheet->encoding, ColorEncoding::srgb);
    EXPECT_EQ(sheet->pixels.size(), sheet->byte_size());
    return std::move(sheet).value();
}

std::vector<LabeledImage> solids(int n, int width, int height) {
    std::vector<LabeledImage> images;
    for (int i = 0; i < n; ++i) {
        const auto v = static_cast<std::uint8_t>(40 * i + 30);
        images.push_back({"t" + std::to_string(i), solid(width, height, {v, 200, 90, 255})});
    }
    return images;
}

// Text ink: pixels much brighter than the dark background.
bool is_ink(Rgb c, Rgb background) {
    return *std::max_element(c.begin(), c.end()) >
           *std::max_element(background.begin(), background.end()) + 80;
}

int ink_in(const Image& sheet, int x0, int y0, int x1, int y1, Rgb background) {
    int count = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) count += is_ink(texel(sheet, x, y), background);
    return count;
}

TEST(ImageContactSheet, LayoutDimensionsForOneToFiveImages) {
    const ContactSheetOptions options{.padding = 8, .label_height = 12};
    struct Case {
        int n, columns, rows;
    };
    // ceil(sqrt(n)) columns, as many rows as needed.
    for (const Case c : {Case{1, 1, 1}, Case{2, 2, 1}, Case{3, 2, 2}, Case{4, 2, 2},
                         Case{5, 3, 2}}) {
        const Image sheet = make(solids(c.n, 20, 10), options);
        EXPECT_EQ(sheet.width, c.columns * 20 + (c.columns + 1) * 8) << c.n;
        EXPECT_EQ(sheet.height, c.rows * (10 + 12) + (c.rows + 1) * 8) << c.n;
    }
}

TEST(ImageContactSheet, LabelHeightDefaultsFromFontSize) {
    const Image sheet = make(solids(1, 20, 10));  // 16 px font: 24 px labels
    EXPECT_EQ(sheet.width, 20 + 2 * 8);
    EXPECT_EQ(sheet.height, 10 + 24 + 2 * 8);
    const Image small = make(solids(1, 20, 10), {.padding = 0, .font_size = 10});
    EXPECT_EQ(small.width, 20);
    EXPECT_EQ(small.height, 10 + 15);
}

TEST(ImageContactSheet, ExplicitColumns) {
    struct Case {
        int columns, width_cells, rows;
    };
    for (const Case c : {Case{1, 1, 5}, Case{2, 2, 3}, Case{4, 4, 2}, Case{5, 5, 1},
                         Case{9, 5, 1}}) {  // never wider than the number of images
        const Image sheet =
            make(solids(5, 16, 8), {.columns = c.columns, .padding = 4, .label_height = 10});
        EXPECT_EQ(sheet.width, c.width_cells * 16 + (c.width_cells + 1) * 4) << c.columns;
        EXPECT_EQ(sheet.height, c.rows * (8 + 10) + (c.rows + 1) * 4) << c.columns;
    }
}

TEST(ImageContactSheet, EachImageAppearsAtItsCell) {
    const std::array<std::array<std::uint8_t, 4>, 5> colours{{{255, 0, 0, 255},
                                                              {0, 255, 0, 255},
                                                              {0, 0, 255, 255},
                                                              {250, 200, 10, 255},
                                                              {90, 30, 160, 255}}};
    std::vector<LabeledImage> images;
    for (std::size_t i = 0; i < colours.size(); ++i)
        // RGB and RGBA inputs alike.
        images.push_back({"cell " + std::to_string(i),
                          solid(24, 16, colours[i], i % 2 == 0 ? 4 : 3)});
    const ContactSheetOptions options{.padding = 6, .label_height = 20};
    const Image sheet = make(images, options);
    ASSERT_EQ(sheet.width, 3 * 24 + 4 * 6);
    const Rgb background = texel(sheet, 0, 0);

    for (int i = 0; i < 5; ++i) {
        const Origin o = cell_origin(i, 3, 24, 16, 6, 20);
        const Rgb expected{colours[i][0], colours[i][1], colours[i][2]};
        for (auto [dx, dy] : {std::pair{0, 0}, {23, 0}, {0, 15}, {23, 15}, {12, 8}})
            EXPECT_EQ(texel(sheet, o.x + dx, o.y + dy), expected) << i << " " << dx << "," << dy;
        // Just outside the image: padding (left, above) and the label area (below).
        EXPECT_EQ(texel(sheet, o.x - 1, o.y), background) << i;
        EXPECT_EQ(texel(sheet, o.x, o.y - 1), background) << i;
        EXPECT_EQ(texel(sheet, o.x + 24, o.y + 15), background) << i;
        EXPECT_EQ(texel(sheet, o.x, o.y + 16), background) << i;
    }
    // The missing sixth cell is background.
    const Origin empty = cell_origin(5, 3, 24, 16, 6, 20);
    EXPECT_EQ(ink_in(sheet, empty.x, empty.y, empty.x + 24, empty.y + 36, background), 0);
    EXPECT_EQ(texel(sheet, empty.x + 12, empty.y + 8), background);
}

TEST(ImageContactSheet, LabelsAreDrawnUnderTheirCells) {
    const std::array<std::uint8_t, 4> grey{60, 60, 60, 255};
    const std::vector<LabeledImage> images{
        {"phong", solid(96, 32, grey)}, {"", solid(96, 32, grey)}, {"toon", solid(96, 32, grey)}};
    const Image sheet = make(images, {.padding = 8, .label_height = 24});
    const Rgb background = texel(sheet, 0, 0);
    EXPECT_LT(*std::max_element(background.begin(), background.end()), 64) << "dark";
    for (int i = 0; i < 3; ++i) {
        const Origin o = cell_origin(i, 2, 96, 32, 8, 24);
        const int ink = ink_in(sheet, o.x, o.y + 32, o.x + 96, o.y + 32 + 24, background);
        if (images[i].label.empty()) {
            EXPECT_EQ(ink, 0) << i;
            for (int y = o.y + 32; y < o.y + 56; ++y)
                for (int x = o.x; x < o.x + 96; ++x)
                    ASSERT_EQ(texel(sheet, x, y), background) << x << "," << y;
        } else {
            EXPECT_GT(ink, 20) << i;
        }
    }
}

TEST(ImageContactSheet, LongLabelsStayInsideTheirCell) {
    // Shrunk, truncated and hopeless labels; the neighbours have none, so any ink there leaked.
    for (const std::string label : {"reflection", "cook_torrance_ggx", "normal mapping",
                                    "an extremely long technique name that cannot fit at all",
                                    "Ünïcødé tëchnîqüé nâmé wïth áccents"}) {
        const std::array<std::uint8_t, 4> grey{60, 60, 60, 255};
        const std::vector<LabeledImage> images{
            {"", solid(64, 24, grey)}, {label, solid(64, 24, grey)}, {"", solid(64, 24, grey)}};
        const Image sheet = make(images, {.columns = 3, .padding = 4});
        ASSERT_EQ(sheet.height, 24 + 24 + 2 * 4);
        const Rgb background = texel(sheet, 0, 0);
        const int top = 4 + 24, bottom = top + 24;
        const int x0 = 4 + 64 + 4, x1 = x0 + 64;
        for (int y = top; y < bottom; ++y)
            for (int x = 0; x < sheet.width; ++x)
                if (x < x0 || x >= x1) {
                    ASSERT_EQ(texel(sheet, x, y), background) << label << " at " << x << "," << y;
                }

        // Still a label, using most of the cell's width.
        int left = sheet.width, right = -1;
        for (int y = top; y < bottom; ++y)
            for (int x = x0; x < x1; ++x)
                if (is_ink(texel(sheet, x, y), background)) {
                    left = std::min(left, x);
                    right = std::max(right, x);
                }
        EXPECT_GT(right - left, label.size() > 12 ? 40 : 20) << label;
    }
}

TEST(ImageContactSheet, NonAsciiLabelsAreNotDrawnAsOtherCharacters) {
    // OIIO 2.4 decodes "é" (U+00E9) as U+0029 ')'; the sheet must not show that.
    const std::array<std::uint8_t, 4> grey{60, 60, 60, 255};
    auto sheet_for = [&](const std::string& label) {
        return make({{label, solid(64, 16, grey)}}, {.padding = 2});
    };
    const Image accented = sheet_for("\xC3\xA9");
    EXPECT_GT(ink_in(accented, 2, 18, 66, 42, texel(accented, 0, 0)), 5);
    EXPECT_FALSE(accented.pixels == sheet_for(")").pixels);
}

TEST(ImageContactSheet, TinyCellsDrawNoOverflowingLabel) {
    const std::array<std::uint8_t, 4> grey{60, 60, 60, 255};
    const std::vector<LabeledImage> images{{"wide label", solid(3, 3, grey)},
                                           {"", solid(3, 3, grey)}};
    const Image sheet = make(images, {.columns = 2, .padding = 1});
    const Rgb background = texel(sheet, 0, 0);
    EXPECT_EQ(ink_in(sheet, 5, 0, sheet.width, sheet.height, background), 0);
}

TEST(ImageContactSheet, FloatImagesAreEncodedToSrgb) {
    const std::vector<LabeledImage> images{{"", solid_f32(8, 8, {0.5f, 0.0f, 1.0f})},
                                           {"", solid_f32(8, 8, {2.0f, -1.0f, 0.0031308f})}};
    const Image sheet = make(images, {.columns = 2, .padding = 0, .label_height = 4});
    const Rgb a = texel(sheet, 3, 3);
    EXPECT_NEAR(a[0], 188, 1);  // linear 0.5 is sRGB 0.7354
    EXPECT_EQ(a[1], 0);
    EXPECT_EQ(a[2], 255);
    const Rgb b = texel(sheet, 8 + 3, 3);
    EXPECT_EQ(b[0], 255);  // clamped
    EXPECT_EQ(b[1], 0);
    EXPECT_NEAR(b[2], 10, 1);  // the end of the linear segment: 0.04045
}

TEST(ImageContactSheet, GreyLinearAndTransparentInputs) {
    Image grey = solid(4, 4, {77, 0, 0, 0}, 1);
    Image linear = solid(4, 4, {128, 128, 128, 255}, 4);
    linear.encoding = ColorEncoding::linear;
    const Image transparent = solid(4, 4, {255, 255, 255, 0}, 4);
    const Image half_grey_alpha = solid(4, 4, {200, 255, 0, 0}, 2);
    const Image sheet = make({{"", grey}, {"", linear}, {"", transparent}, {"", half_grey_alpha}},
                             {.columns = 4, .padding = 2, .label_height = 2});
    const Rgb background = texel(sheet, 0, 0);
    EXPECT_EQ(texel(sheet, 2 + 1, 3), (Rgb{77, 77, 77}));
    EXPECT_NEAR(texel(sheet, 8 + 1, 3)[0], 188, 1);  // linear 128/255 encoded like f32
    EXPECT_EQ(texel(sheet, 14 + 1, 3), background);   // alpha 0 shows the background
    EXPECT_EQ(texel(sheet, 20 + 1, 3), (Rgb{200, 200, 200}));  // grey + opaque alpha
}

TEST(ImageContactSheet, EmptyInputIsAnError) {
    const auto sheet = make_contact_sheet({});
    ASSERT_FALSE(sheet.ok());
    EXPECT_EQ(sheet.error().message, "contact sheet: no images to put on the sheet");
}

TEST(ImageContactSheet, SizeMismatchIsAnError) {
    const auto sheet = make_contact_sheet({{"a", solid(64, 64, {1, 2, 3, 255})},
                                           {"b", solid(64, 32, {1, 2, 3, 255})}});
    ASSERT_FALSE(sheet.ok());
    EXPECT_EQ(sheet.error().message,
              "contact sheet: image 'b' is 64x32 but 'a' is 64x64; all images must have the "
              "same size");
}

TEST(ImageContactSheet, InvalidImagesAndOptionsAreErrors) {
    const Image ok = solid(4, 4, {1, 2, 3, 255});
    Image truncated = ok;
    truncated.pixels.pop_back();
    auto sheet = make_contact_sheet({{"a", ok}, {"", truncated}});
    ASSERT_FALSE(sheet.ok());
    EXPECT_EQ(sheet.error().message, "contact sheet: image #2 is invalid (4x4, 4 channels, 63 bytes)");

    sheet = make_contact_sheet({{"a", Image{}}});
    ASSERT_FALSE(sheet.ok());
    EXPECT_EQ(sheet.error().message, "contact sheet: image 'a' is empty (0x0)");

    sheet = make_contact_sheet({{"a", ok}}, {.padding = -1});
    ASSERT_FALSE(sheet.ok());
    EXPECT_EQ(sheet.error().message, "contact sheet: padding must be 0 or more, not -1");
    EXPECT_FALSE(make_contact_sheet({{"a", ok}}, {.columns = -2}).ok());
    EXPECT_FALSE(make_contact_sheet({{"a", ok}}, {.label_height = -3}).ok());
    EXPECT_FALSE(make_contact_sheet({{"a", ok}}, {.font_size = 0}).ok());

    // A sheet larger than the image limits is refused, not allocated.
    sheet = make_contact_sheet({{"a", make_image(16000, 8, 3, PixelType::u8, ColorEncoding::srgb)},
                                {"b", make_image(16000, 8, 3, PixelType::u8, ColorEncoding::srgb)}});
    ASSERT_FALSE(sheet.ok());
    EXPECT_NE(sheet.error().message.find("more than the limit"), std::string::npos)
        << sheet.error().message;
}

TEST(ImageContactSheet, Deterministic) {
    std::vector<LabeledImage> images = solids(5, 32, 32);
    images[0].image = generate_checker(32, 4);
    images[3].image = generate_gradient(32);
    images[1].label = "an extremely long technique name that must be truncated";
    images[2].label = "normal_mapping";
    const Image a = make(images);
    const Image b = make(images);
    EXPECT_EQ(a.width, b.width);
    EXPECT_EQ(a.height, b.height);
    EXPECT_TRUE(a.pixels == b.pixels);
}

TEST(ImageContactSheet, WritesAPng) {
    std::vector<LabeledImage> images;
    const char* names[] = {"basic_texture", "phong", "cook_torrance_ggx", "toon",
                           "normal_mapping_with_parallax_occlusion", ""};
    for (int i = 0; i < 6; ++i)
        images.push_back({names[i], i % 2 == 0 ? generate_checker(128, 8) : generate_gradient(128)});
    const Image sheet = make(images);
    testing::TempFolder dir;
    const fs::path file = dir.path() / "sheet.png";
    const Status saved = save_image(sheet, file);
    ASSERT_TRUE(saved.ok()) << format_diagnostic(saved.error());
    const auto loaded = load_image(file);
    ASSERT_TRUE(loaded.ok()) << format_diagnostic(loaded.error());
    EXPECT_EQ(loaded->width, sheet.width);
    EXPECT_EQ(loaded->channels, 3);
    EXPECT_TRUE(loaded->pixels == sheet.pixels);
}

}  // namespace
}  // namespace tamarin

// JPEG decoding through libjpeg(-turbo). libjpeg reports errors by calling error_exit, which
// must not return; it jumps back into read_jpeg, whose locals are trivially destructible.
#include <csetjmp>
#include <cstddef>
#include <cstdio>  // jpeglib.h needs size_t and FILE declared first

#include <jpeglib.h>
#include <jerror.h>  // the warning codes (JWRN_…)

#include <memory>
#include <string>

#include "image/png_codec.h"

namespace tamarin::detail {
namespace {

struct JpegError {
    jpeg_error_mgr manager;  // first, so libjpeg's pointer to it is a pointer to this
    std::jmp_buf jump;
    char message[JMSG_LENGTH_MAX] = {};
    bool missing_data = false;  // a warning that the file ends, or a segment is cut, before its data
};

[[noreturn]] void on_jpeg_error(j_common_ptr info) {
    auto* error = reinterpret_cast<JpegError*>(info->err);
    (*info->err->format_message)(info, error->message);
    std::longjmp(error->jump, 1);
}

// libjpeg carries on past missing data, filling the rest of the image with grey, and only warns:
// a truncated file would render as if it were whole. Its first warning is kept, and one that
// means data is missing makes the decode fail like a truncated PNG's; others (such as
// "extraneous bytes before marker", common in cameras' files and harmless) stay quiet.
void keep_jpeg_warning(j_common_ptr info) {
    auto* error = reinterpret_cast<JpegError*>(info->err);
    const int code = info->err->msg_code;
    if (code == JWRN_JPEG_EOF || code == JWRN_HIT_MARKER || code == JWRN_MUST_RESYNC) {
        (*info->err->format_message)(info, error->message);
        error->missing_data = true;
    }
}

struct JpegHeader {
    JDIMENSION width = 0, height = 0;
    int channels = 0;
};

// Step 1 (`pixels` null): reads the header. Step 2: decodes into `pixels`, sized from step 1.
bool read_jpeg(std::FILE* fp, JpegHeader& header, unsigned char* pixels, JpegError& error) {
    jpeg_decompress_struct info;
    info.err = jpeg_std_error(&error.manager);
    error.manager.error_exit = on_jpeg_error;
    error.manager.output_message = keep_jpeg_warning;
    if (setjmp(error.jump)) {
        jpeg_destroy_decompress(&info);
        return false;
    }
    jpeg_create_decompress(&info);
    jpeg_stdio_src(&info, fp);
    jpeg_read_header(&info, TRUE);
    // Grey stays grey; everything else (YCbCr, CMYK through libjpeg-turbo's conversion) is RGB.
    info.out_color_space = info.jpeg_color_space == JCS_GRAYSCALE ? JCS_GRAYSCALE : JCS_RGB;
    jpeg_calc_output_dimensions(&info);
    header.width = info.output_width;
    header.height = info.output_height;
    header.channels = info.output_components;
    if (pixels) {
        jpeg_start_decompress(&info);
        const std::size_t stride = static_cast<std::size_t>(info.output_width) * info.output_components;
        while (info.output_scanline < info.output_height) {
            JSAMPROW row = pixels + stride * info.output_scanline;
            jpeg_read_scanlines(&info, &row, 1);
        }
        jpeg_finish_decompress(&info);
    }
    jpeg_destroy_decompress(&info);
    return !error.missing_data;
}

struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
};

}  // namespace

Expected<Image> decode_jpeg(const std::filesystem::path& file, const ImageLimits& limits) {
    std::unique_ptr<std::FILE, FileCloser> fp(std::fopen(file.c_str(), "rb"));
    if (!fp) return Diagnostic::error("cannot open image: cannot read the file");
    JpegHeader header;
    JpegError error;
    if (!read_jpeg(fp.get(), header, nullptr, error))
        return Diagnostic::error(std::string("corrupt or unsupported image: ") + error.message);
    if (const std::string problem = check_limits(header.width, header.height, limits); !problem.empty())
        return Diagnostic::error(problem);
    if (header.channels != 1 && header.channels != 3)
        return Diagnostic::error("corrupt or unsupported image: " + std::to_string(header.channels) +
                                 " JPEG channels");
    Image image = make_image(static_cast<int>(header.width), static_cast<int>(header.height),
                             header.channels, PixelType::u8, ColorEncoding::srgb);
    std::rewind(fp.get());
    if (!read_jpeg(fp.get(), header, image.pixels.data(), error))
        return Diagnostic::error(std::string("corrupt or unsupported image: ") + error.message);
    return image;
}

}  // namespace tamarin::detail

// The one symbol tamarin_image_oiio.so exports (everything else is hidden).
#include "image/oiio_backend.h"

extern "C" __attribute__((visibility("default"))) const tamarin::detail::OiioApi* tamarin_image_oiio_api() {
    using namespace tamarin::detail;
    static const OiioApi api = {
        .struct_size = sizeof(OiioApi),
        .image_size = sizeof(tamarin::Image),
        .diagnostic_size = sizeof(tamarin::Diagnostic),
        .load_image = oiio_load_image,
        .save_exr = oiio_save_exr,
        .make_contact_sheet = oiio_make_contact_sheet,
    };
    return &api;
}

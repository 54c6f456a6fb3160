// Finding and loading tamarin_image_oiio.so, and the public functions that forward to it.
#include "image/oiio_module.h"

#include "core/host_module.h"

namespace tamarin::detail {

// Never closed (open_host_module): OpenImageIO keeps threads and caches for the life of the process.
Expected<const OiioApi*> oiio_api() {
    return host_module_api<OiioApi>(
        {k_oiio_module_name, TAMARIN_IMAGE_MODULE_INSTALL_DIR, TAMARIN_IMAGE_MODULE_BUILD_DIR,
         "reads EXR, HDR, TIFF and other formats and writes EXR"},
        k_oiio_module_entry,
        [](const OiioApi& api) {
            return api.struct_size == sizeof(OiioApi) &&
                   api.image_size == sizeof(Image) &&
                   api.diagnostic_size == sizeof(Diagnostic);
        });
}

}  // namespace tamarin::detail

namespace tamarin {

Expected<Image> make_contact_sheet(const std::vector<LabeledImage>& images,
                                   const ContactSheetOptions& options) {
    auto api = detail::oiio_api();
    if (!api) return Diagnostic::error("contact sheet: " + api.error().message);
    return (*api)->make_contact_sheet(images, options);
}

}  // namespace tamarin

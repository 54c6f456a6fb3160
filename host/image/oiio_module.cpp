// Finding and loading tamarin_image_oiio.so, and the public functions that forward to it.
#include "image/oiio_module.h"

#include <mutex>
#include <optional>

#include "core/host_module.h"

namespace tamarin::detail {
namespace {

// Never closed (open_host_module): OpenImageIO keeps threads and caches for the life of the process.
Expected<const OiioApi*> load_module() {
    auto opened = open_host_module({k_oiio_module_name, TAMARIN_IMAGE_MODULE_INSTALL_DIR, TAMARIN_IMAGE_MODULE_BUILD_DIR,
                                    "reads EXR, HDR, TIFF and other formats and writes EXR"},
                                   k_oiio_module_entry);
    if (!opened) return opened.error();
    const auto entry = reinterpret_cast<OiioEntry>(opened->entry);
    const OiioApi* api = entry ? entry() : nullptr;
    if (!api || api->struct_size != sizeof(OiioApi) || api->image_size != sizeof(Image) ||
        api->diagnostic_size != sizeof(Diagnostic))
        return Diagnostic::error(opened->path + " was built from other sources than this executable; rebuild both");
    return api;
}

}  // namespace

Expected<const OiioApi*> oiio_api() {
    static std::once_flag once;
    static std::optional<Expected<const OiioApi*>> result;
    std::call_once(once, [] { result = load_module(); });
    return *result;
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

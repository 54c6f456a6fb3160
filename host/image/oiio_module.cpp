// Finding and loading tamarin_image_oiio.so, and the public functions that forward to it.
#include "image/oiio_module.h"

#include <dlfcn.h>

#include <algorithm>
#include <mutex>
#include <optional>
#include <string>
#include <system_error>

namespace tamarin::detail {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> module_candidates() {
    std::vector<fs::path> candidates;
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        candidates.push_back(exe.parent_path() / k_oiio_module_name);
        candidates.push_back(exe.parent_path() / ".." / TAMARIN_IMAGE_MODULE_INSTALL_DIR / k_oiio_module_name);
    }
    // Test executables live in subfolders of the build tree.
    const fs::path build = fs::path(TAMARIN_IMAGE_MODULE_BUILD_DIR) / k_oiio_module_name;
    if (std::find(candidates.begin(), candidates.end(), build) == candidates.end()) candidates.push_back(build);
    return candidates;
}

Expected<const OiioApi*> load_module() {
    std::string tried;
    for (const fs::path& candidate : module_candidates()) {
        std::error_code ec;
        if (!fs::exists(candidate, ec)) {
            tried += (tried.empty() ? "" : ", ") + candidate.lexically_normal().string();
            continue;
        }
        // Never closed: OpenImageIO keeps threads and caches for the life of the process.
        void* handle = ::dlopen(candidate.c_str(), RTLD_NOW | RTLD_LOCAL);
        const std::string name = candidate.lexically_normal().string();
        if (!handle) {
            const char* why = ::dlerror();
            return Diagnostic::error("cannot load " + name + ": " + (why ? why : "unknown error"));
        }
        const auto entry = reinterpret_cast<OiioEntry>(::dlsym(handle, k_oiio_module_entry));
        const OiioApi* api = entry ? entry() : nullptr;
        if (!api || api->struct_size != sizeof(OiioApi) || api->image_size != sizeof(Image) ||
            api->diagnostic_size != sizeof(Diagnostic))
            return Diagnostic::error(name + " was built from other sources than this executable; rebuild both");
        return api;
    }
    return Diagnostic::error(std::string("cannot find ") + k_oiio_module_name +
                             ", which reads EXR, HDR, TIFF and other formats and writes EXR (looked for " +
                             tried + ")");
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

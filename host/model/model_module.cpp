// Finding and loading tamarin_model_assimp.so, and import_model(), which forwards to it.
#include "model/model_module.h"

#include <dlfcn.h>

#include <algorithm>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

namespace tamarin::detail {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> module_candidates() {
    std::vector<fs::path> candidates;
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        candidates.push_back(exe.parent_path() / k_model_module_name);
        candidates.push_back(exe.parent_path() / ".." / TAMARIN_MODEL_MODULE_INSTALL_DIR / k_model_module_name);
    }
    // Test executables live in subfolders of the build tree.
    const fs::path build = fs::path(TAMARIN_MODEL_MODULE_BUILD_DIR) / k_model_module_name;
    if (std::find(candidates.begin(), candidates.end(), build) == candidates.end()) candidates.push_back(build);
    return candidates;
}

Expected<const ModelApi*> load_module() {
    std::string tried;
    for (const fs::path& candidate : module_candidates()) {
        std::error_code ec;
        if (!fs::exists(candidate, ec)) {
            tried += (tried.empty() ? "" : ", ") + candidate.lexically_normal().string();
            continue;
        }
        // Never closed: meshes imported before may still point into nothing of it, but Assimp's
        // statics are not made to be unloaded.
        void* handle = ::dlopen(candidate.c_str(), RTLD_NOW | RTLD_LOCAL);
        const std::string name = candidate.lexically_normal().string();
        if (!handle) {
            const char* why = ::dlerror();
            return Diagnostic::error("cannot load " + name + ": " + (why ? why : "unknown error"));
        }
        const auto entry = reinterpret_cast<ModelEntry>(::dlsym(handle, k_model_module_entry));
        const ModelApi* api = entry ? entry() : nullptr;
        if (!api || api->struct_size != sizeof(ModelApi) || api->mesh_desc_size != sizeof(MeshDesc) ||
            api->imported_model_size != sizeof(ImportedModel) || api->diagnostic_size != sizeof(Diagnostic))
            return Diagnostic::error(name + " was built from other sources than this executable; rebuild both");
        return api;
    }
    return Diagnostic::error(std::string("cannot find ") + k_model_module_name +
                             ", which imports model files (looked for " + tried + ")");
}

}  // namespace

Expected<const ModelApi*> model_api() {
    static std::once_flag once;
    static std::optional<Expected<const ModelApi*>> result;
    std::call_once(once, [] { result = load_module(); });
    return *result;
}

}  // namespace tamarin::detail

namespace tamarin {

Expected<ImportedModel> import_model(const MeshDesc& desc) {
    auto api = detail::model_api();
    if (!api) {
        Diagnostic d = api.error();
        d.file = desc.file ? desc.file->string() : std::string("<no file>");
        d.message = "cannot import the model: " + d.message;
        return d;
    }
    return (*api)->import_model(desc);
}

}  // namespace tamarin

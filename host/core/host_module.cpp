#include "core/host_module.h"

#include <dlfcn.h>

#include <algorithm>
#include <filesystem>
#include <system_error>
#include <vector>

namespace tamarin {

namespace fs = std::filesystem;

Expected<OpenedModule> open_host_module(const HostModule& module, const char* entry_symbol) {
    std::vector<fs::path> candidates;
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        candidates.push_back(exe.parent_path() / module.file_name);
        candidates.push_back(exe.parent_path() / ".." / module.install_dir / module.file_name);
    }
    const fs::path build = fs::path(module.build_dir) / module.file_name;
    if (std::find(candidates.begin(), candidates.end(), build) == candidates.end()) candidates.push_back(build);

    std::string tried;
    for (const fs::path& candidate : candidates) {
        const std::string name = candidate.lexically_normal().string();
        if (!fs::exists(candidate, ec)) {
            tried += (tried.empty() ? "" : ", ") + name;
            continue;
        }
        void* handle = ::dlopen(candidate.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!handle) {
            const char* why = ::dlerror();
            return Diagnostic::error("cannot load " + name + ": " + (why ? why : "unknown error"));
        }
        return OpenedModule{::dlsym(handle, entry_symbol), name};
    }
    return Diagnostic::error(std::string("cannot find ") + module.file_name + ", which " + module.purpose +
                             " (looked for " + tried + ")");
}

}  // namespace tamarin

// Finding and opening one of the host's own MODULE libraries (tamarin_image_oiio.so,
// tamarin_model_assimp.so): parts with heavy dependencies that only some commands need, loaded
// with dlopen on first use instead of before main().
#pragma once

#include <mutex>
#include <optional>
#include <string>

#include "core/expected.h"

namespace tamarin {

struct HostModule {
    const char* file_name;    // "tamarin_image_oiio.so"
    const char* install_dir;  // relative to the installed executable's ../, e.g. "lib/tamarin"
    const char* build_dir;    // where the build tree puts it (test executables live elsewhere)
    const char* purpose;      // "reads EXR, HDR …": said when it cannot be found
};

// Looks beside the executable, then in ../install_dir of it, then in build_dir, opens the first
// found (never closed: such libraries keep threads and statics for the life of the process) and
// returns the address of `entry_symbol` with the module's path. Errors name no file: the message
// says where it looked, or why the library would not load.
struct OpenedModule {
    void* entry = nullptr;  // null when the symbol is missing
    std::string path;
};
Expected<OpenedModule> open_host_module(const HostModule& module, const char* entry_symbol);

// A module's API table, loaded on the first call and kept, error and all, for every later one.
// `entry_symbol` is a `const Api* ()` function; `matches` compares the struct sizes the table
// records with this executable's, so a module built from other sources is refused, never used.
template <class Api>
Expected<const Api*> host_module_api(const HostModule& module, const char* entry_symbol,
                                     bool (*matches)(const Api& api)) {
    static std::once_flag once;
    static std::optional<Expected<const Api*>> result;
    std::call_once(once, [&] {
        auto opened = open_host_module(module, entry_symbol);
        if (!opened) {
            result.emplace(opened.error());
            return;
        }
        const auto entry = reinterpret_cast<const Api* (*)()>(opened->entry);
        const Api* api = entry ? entry() : nullptr;
        if (api && matches(*api)) result.emplace(api);
        else result.emplace(Diagnostic::error(opened->path + " was built from other sources than this executable; rebuild both"));
    });
    return *result;
}

}  // namespace tamarin

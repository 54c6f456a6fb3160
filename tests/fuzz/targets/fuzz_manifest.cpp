// The manifest reader: any bytes as workspace.toml, through load_workspace itself (the nesting
// pre-check, toml++, then every table the reader knows). The folder holds the files the seed
// manifests name, so a valid manifest gets past path resolution to the checks behind it.
#include <cstdint>
#include <cstdlib>

#include "scratch_folder.h"
#include "workspace/workspace.h"
#include "manifest/load_workspace.h"

namespace {

const std::filesystem::path& workspace_folder() {
    static const std::filesystem::path folder = [] {
        const auto root = tamarin::fuzz::scratch_folder() / "manifest";
        for (const char* name : {"a.vert", "a.frag", "shaders/b.vert", "shaders/b.frag", "a.png", "b.jpg",
                                 "model.obj"})
            tamarin::fuzz::write_file(root / name, "");
        return root;
    }();
    return folder;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto& folder = workspace_folder();
    tamarin::fuzz::write_file(folder / "workspace.toml", tamarin::fuzz::as_text(data, size));
    auto workspace = tamarin::load_workspace(folder);
    // A rejected manifest is an error that says where (README, "Diagnostics"): never one
    // without a file, nor a line or column that is negative.
    if (!workspace) {
        const tamarin::Diagnostic& d = workspace.error();
        if (d.file.empty() || d.line < 0 || d.column < 0 || d.message.empty()) std::abort();
    }
    return 0;
}

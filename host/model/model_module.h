// The Assimp part of model/, built as its own MODULE library (tamarin_model_assimp.so) and
// loaded with dlopen on the first import: linked into the executable, Assimp (with Draco,
// minizip, pugixml) cost every command ~3.5 MiB of relocated pages before main(), though only
// a workspace with a model file needs it. import_model() (model_import.h) forwards to it.
//
// The module is built with the host, from the same sources and compiler, so the table passes
// C++ types; the sizes in it check that both sides agree.
#pragma once

#include <cstdint>

#include "model/model_import.h"

namespace tamarin::detail {

struct ModelApi {
    std::uint32_t struct_size;          // sizeof(ModelApi)
    std::uint32_t mesh_desc_size;       // sizeof(MeshDesc)
    std::uint32_t imported_model_size;  // sizeof(ImportedModel)
    std::uint32_t diagnostic_size;      // sizeof(Diagnostic)
    Expected<ImportedModel> (*import_model)(const MeshDesc& desc);
};

// In the module: import_model() itself (model_import.cpp).
Expected<ImportedModel> assimp_import_model(const MeshDesc& desc);

// The module's file name, and the one symbol it exports.
inline constexpr const char* k_model_module_name = "tamarin_model_assimp.so";
inline constexpr const char* k_model_module_entry = "tamarin_model_assimp_api";

// Loads the module once (thread-safe): beside the executable, then in ../lib/tamarin/ of it
// (installed), then in the build tree. A failure is an error (without a file) saying where it
// looked and why.
Expected<const ModelApi*> model_api();

}  // namespace tamarin::detail

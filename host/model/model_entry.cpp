// The one symbol tamarin_model_assimp.so exports (everything else is hidden).
#include "model/model_module.h"

extern "C" __attribute__((visibility("default"))) const tamarin::detail::ModelApi* tamarin_model_assimp_api() {
    using namespace tamarin::detail;
    static const ModelApi api = {
        .struct_size = sizeof(ModelApi),
        .mesh_desc_size = sizeof(tamarin::MeshDesc),
        .imported_model_size = sizeof(tamarin::ImportedModel),
        .diagnostic_size = sizeof(tamarin::Diagnostic),
        .import_model = assimp_import_model,
    };
    return &api;
}

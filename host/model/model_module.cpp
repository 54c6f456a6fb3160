// Finding and loading tamarin_model_assimp.so, and import_model(), which forwards to it.
#include "model/model_module.h"

#include "core/host_module.h"

namespace tamarin::detail {

// Never closed (open_host_module): meshes imported before may still point into it, and Assimp's
// statics are not made to be unloaded.
Expected<const ModelApi*> model_api() {
    return host_module_api<ModelApi>(
        {k_model_module_name, TAMARIN_MODEL_MODULE_INSTALL_DIR, TAMARIN_MODEL_MODULE_BUILD_DIR,
         "imports model files"},
        k_model_module_entry,
        [](const ModelApi& api) {
            return api.struct_size == sizeof(ModelApi) &&
                   api.mesh_desc_size == sizeof(MeshDesc) &&
                   api.imported_model_size == sizeof(ImportedModel) &&
                   api.diagnostic_size == sizeof(Diagnostic);
        });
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

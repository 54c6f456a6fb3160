/* Multitexturing (seed thesis §2.2): two samplers on two texture units, colour = tex1 · tex2. */
#include "tamarin/plugin.h"

static const tam_pass_desc k_passes[] = {
    {.name = "main",
     .vertex_shader = "multitexture/multitexture.vert",
     .fragment_shader = "multitexture/multitexture.frag"},
};

static const tam_uniform_desc k_uniforms[] = {
    {.name = "u_model_view_projection", .type = TAM_TYPE_MAT4,
     .semantic = TAM_SEMANTIC_MODEL_VIEW_PROJECTION},
    {.name = "u_texcoord_transform0", .type = TAM_TYPE_VEC4,
     .default_value = {1.0f, 1.0f, 0.0f, 0.0f}, .min_value = -1024.0f, .max_value = 1024.0f},
    {.name = "u_texcoord_transform1", .type = TAM_TYPE_VEC4,
     .default_value = {1.0f, 1.0f, 0.0f, 0.0f}, .min_value = -1024.0f, .max_value = 1024.0f},
};

static const tam_texture_desc k_textures[] = {
    {.sampler = "tex1", .default_image = "generate:checker"},
    {.sampler = "tex2", .default_image = "generate:gradient"},
};

static tam_result describe(const tam_host* host, tam_technique_desc* out) {
    (void)host;
    out->description = "Multitexturing: two 2D textures multiplied (seed §2.2)";
    out->passes = k_passes;
    out->pass_count = TAM_ARRAY_COUNT(k_passes);
    out->uniforms = k_uniforms;
    out->uniform_count = TAM_ARRAY_COUNT(k_uniforms);
    out->textures = k_textures;
    out->texture_count = TAM_ARRAY_COUNT(k_textures);
    return TAM_OK;
}

TAM_DEFINE_PLUGIN("multitexture", describe)

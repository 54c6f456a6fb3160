/* Sphere mapping with Phong lighting (seed thesis §2.3):
 *     colour = base · (Ia·ka + Id·kd·(L·N)) + Is·ks·(R·V)^n + env · reflection */
#include "tam_reference_math.h"
#include "tamarin/plugin.h"

static const tam_pass_desc k_passes[] = {
    {.name = "main",
     .vertex_shader = "sphere_map/sphere_map_phong.vert",
     .fragment_shader = "sphere_map/sphere_map_phong.frag"},
};

static const tam_uniform_desc k_uniforms[] = {
    {.name = "u_model_view_projection", .type = TAM_TYPE_MAT4,
     .semantic = TAM_SEMANTIC_MODEL_VIEW_PROJECTION},
    {.name = "u_model_view", .type = TAM_TYPE_MAT4, .semantic = TAM_SEMANTIC_MODEL_VIEW},
    {.name = "u_normal_matrix", .type = TAM_TYPE_MAT3, .semantic = TAM_SEMANTIC_NORMAL_MATRIX},
    {.name = "u_view", .type = TAM_TYPE_MAT4, .semantic = TAM_SEMANTIC_VIEW},
    TAM_PHONG_UNIFORMS,
    {.name = "u_reflection", .type = TAM_TYPE_FLOAT, .default_value = {0.4f},
     .min_value = 0.0f, .max_value = 1.0f},
};

static const tam_texture_desc k_textures[] = {
    {.sampler = "colorMap", .default_generator = TAM_GENERATOR_CHECKER},
    {.sampler = "envMap", .default_generator = TAM_GENERATOR_ENVIRONMENT, .wrap = TAM_WRAP_CLAMP},
};

static tam_result describe(const tam_host* host, tam_technique_desc* out) {
    (void)host;
    TAM_SET_FAMILY(out, "environment mapping");  /* bench: one Pareto front per family */
    return TAM_SET_TECHNIQUE(out, "Sphere mapping with Phong lighting (seed §2.3)", k_passes, k_uniforms, k_textures);
}

static tam_result shade_reference(const tam_reference_sample* s, const tam_reference_api* api,
                                  tam_reference_context* ctx, double out[3]) {
    double env[3], base[4], ad[3], spec[3], reflection = 0.0;
    if (tam_base_and_environment(s, api, ctx, "colorMap", base, env) != TAM_OK ||
        api->uniform(ctx, "u_reflection", &reflection, 1) != TAM_OK)
        return TAM_ERROR_FAILED;
    tam_phong_reference(s, ad, spec);
    for (int k = 0; k < 3; ++k) out[k] = base[k] * ad[k] + spec[k] + env[k] * reflection;
    return TAM_OK;
}

TAM_DEFINE_PLUGIN_WITH_REFERENCE("sphere_map_phong", describe, shade_reference)

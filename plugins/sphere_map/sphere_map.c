/* Sphere mapping (seed thesis §2.3): base colour plus the reflected environment from a sphere
 * map. Built twice: `sphere_map`, per vertex as the thesis prints it, and with
 * TAM_SPHERE_MAP_PER_FRAGMENT `sphere_map_fragment`, per fragment with bounded texture
 * gradients. Only the shaders differ. */
#include "tam_reference_math.h"
#include "tamarin/plugin.h"

#ifdef TAM_SPHERE_MAP_PER_FRAGMENT
#define SPHERE_MAP_NAME "sphere_map_fragment"
#define SPHERE_MAP_SHADER(ext) "sphere_map/sphere_map_fragment." ext
#define SPHERE_MAP_DESCRIPTION "Sphere mapping, per fragment with bounded texture gradients"
#else
#define SPHERE_MAP_NAME "sphere_map"
#define SPHERE_MAP_SHADER(ext) "sphere_map/sphere_map." ext
#define SPHERE_MAP_DESCRIPTION "Sphere mapping, per vertex as in the thesis (seed §2.3)"
#endif

static const tam_pass_desc k_passes[] = {
    {.name = "main",
     .vertex_shader = SPHERE_MAP_SHADER("vert"),
     .fragment_shader = SPHERE_MAP_SHADER("frag")},
};

static const tam_uniform_desc k_uniforms[] = {
    {.name = "u_model_view_projection", .type = TAM_TYPE_MAT4,
     .semantic = TAM_SEMANTIC_MODEL_VIEW_PROJECTION},
    {.name = "u_model_view", .type = TAM_TYPE_MAT4, .semantic = TAM_SEMANTIC_MODEL_VIEW},
    {.name = "u_normal_matrix", .type = TAM_TYPE_MAT3, .semantic = TAM_SEMANTIC_NORMAL_MATRIX},
    /* The thesis's `const float reflection = 0.4`. */
    {.name = "u_reflection", .type = TAM_TYPE_FLOAT, .default_value = {0.4f},
     .min_value = 0.0f, .max_value = 1.0f},
};

static const tam_texture_desc k_textures[] = {
    {.sampler = "colorMap", .default_generator = TAM_GENERATOR_CHECKER},
    /* Made for the workspace's camera from the same environment as the cube maps. */
    {.sampler = "envMap", .default_generator = TAM_GENERATOR_ENVIRONMENT, .wrap = TAM_WRAP_CLAMP},
};

static tam_result describe(const tam_host* host, tam_technique_desc* out) {
    (void)host;
    TAM_SET_FAMILY(out, "environment mapping");  /* bench: one Pareto front per family */
    return TAM_SET_TECHNIQUE(out, SPHERE_MAP_DESCRIPTION, k_passes, k_uniforms, k_textures);
}

/* What sphere mapping approximates: the environment in the exact reflected direction. */
static tam_result shade_reference(const tam_reference_sample* s, const tam_reference_api* api,
                                  tam_reference_context* ctx, double out[3]) {
    double env[3], base[4], reflection = 0.0;
    if (tam_base_and_environment(s, api, ctx, "colorMap", base, env) != TAM_OK ||
        api->uniform(ctx, "u_reflection", &reflection, 1) != TAM_OK)
        return TAM_ERROR_FAILED;
    for (int k = 0; k < 3; ++k) out[k] = base[k] + env[k] * reflection;
    return TAM_OK;
}

TAM_DEFINE_PLUGIN_WITH_REFERENCE(SPHERE_MAP_NAME, describe, shade_reference)

/* Cube mapping with Phong lighting (seed thesis §2.4), in world space:
 *     colour = (base · (Ia·ka + Id·kd·(L·N)) + cube) / 2 + Is·ks·(R·V)^n */
#include "tam_reference_math.h"
#include "tamarin/plugin.h"

static const tam_pass_desc k_passes[] = {
    {.name = "main",
     .vertex_shader = "cube_map/cube_map_phong.vert",
     .fragment_shader = "cube_map/cube_map_phong.frag"},
};

static const tam_uniform_desc k_uniforms[] = {
    TAM_WORLD_REFLECTION_UNIFORMS,
    TAM_PHONG_UNIFORMS,
};

static const tam_texture_desc k_textures[] = {
    {.sampler = "baseMap", .default_generator = TAM_GENERATOR_CHECKER},
    {.sampler = "cubeMap", .kind = TAM_TEXTURE_CUBE, .default_generator = TAM_GENERATOR_ENVIRONMENT},
};

static tam_result describe(const tam_host* host, tam_technique_desc* out) {
    (void)host;
    TAM_SET_FAMILY(out, "environment mapping");  /* bench: one Pareto front per family */
    return TAM_SET_TECHNIQUE(out, "Cube mapping with Phong lighting (seed §2.4)", k_passes, k_uniforms, k_textures);
}

static tam_result shade_reference(const tam_reference_sample* s, const tam_reference_api* api,
                                  tam_reference_context* ctx, double out[3]) {
    double env[3], base[4], ad[3], spec[3];
    if (tam_base_and_environment(s, api, ctx, "baseMap", base, env) != TAM_OK) return TAM_ERROR_FAILED;
    tam_phong_reference(s, ad, spec);
    for (int k = 0; k < 3; ++k) out[k] = (base[k] * ad[k] + env[k]) / 2.0 + spec[k];
    return TAM_OK;
}

TAM_DEFINE_PLUGIN_WITH_REFERENCE("cube_map_phong", describe, shade_reference)

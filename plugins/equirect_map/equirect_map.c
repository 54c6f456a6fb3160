/* Equirectangular environment lookup: the third way to store an environment, compared with
 * sphere and cube mapping in `tamarin bench`. Per-fragment world-space reflection into a
 * latitude-longitude image; colour = (base + env) / 2, as cube mapping. */
#include "tam_reference_math.h"
#include "tamarin/plugin.h"

static const tam_pass_desc k_passes[] = {
    {.name = "main",
     .vertex_shader = "equirect_map/equirect_map.vert",
     .fragment_shader = "equirect_map/equirect_map.frag"},
};

static const tam_uniform_desc k_uniforms[] = {
    TAM_WORLD_REFLECTION_UNIFORMS,
};

static const tam_texture_desc k_textures[] = {
    {.sampler = "baseMap", .default_generator = TAM_GENERATOR_CHECKER},
    {.sampler = "envMap", .default_generator = TAM_GENERATOR_ENVIRONMENT},
};

static tam_result describe(const tam_host* host, tam_technique_desc* out) {
    (void)host;
    TAM_SET_FAMILY(out, "environment mapping");  /* bench: one Pareto front per family */
    return TAM_SET_TECHNIQUE(out, "Equirectangular environment lookup, per fragment", k_passes, k_uniforms, k_textures);
}

static tam_result shade_reference(const tam_reference_sample* s, const tam_reference_api* api,
                                  tam_reference_context* ctx, double out[3]) {
    double env[3], base[4];
    if (tam_base_and_environment(s, api, ctx, "baseMap", base, env) != TAM_OK) return TAM_ERROR_FAILED;
    for (int k = 0; k < 3; ++k) out[k] = (base[k] + env[k]) / 2.0;
    return TAM_OK;
}

TAM_DEFINE_PLUGIN_WITH_REFERENCE("equirect_map", describe, shade_reference)

/* Basic texturing (seed thesis §2.1): one sampler2D read at the surface's texture coordinates.
 * The GLSL 4.50 version lives in shaders/basic_texture/; a workspace can swap in the thesis's
 * own GLSL 1.10 shaders, which read the same sampler, `tex`. */
#include "tam_reference_math.h"
#include "tamarin/plugin.h"

static const tam_pass_desc k_passes[] = {
    {.name = "main",
     .vertex_shader = "basic_texture/basic_texture.vert",
     .fragment_shader = "basic_texture/basic_texture.frag"},
};

static const tam_uniform_desc k_uniforms[] = {
    {.name = "u_model_view_projection", .type = TAM_TYPE_MAT4,
     .semantic = TAM_SEMANTIC_MODEL_VIEW_PROJECTION},
    /* What gl_TextureMatrix[0] did for the thesis: a scale and an offset of (u, v). Under repeat
     * wrap the offset has period 1 (2 under mirror), and the host reduces it in double before the
     * shader sees it; under clamp it has none, and the host leaves it as it is. */
    {.name = "u_texcoord_scale", .type = TAM_TYPE_VEC2, .default_value = {1.0f, 1.0f},
     .min_value = -1024.0f, .max_value = 1024.0f},
    {.name = "u_texcoord_offset", .type = TAM_TYPE_VEC2, .period = 1.0f, .period_sampler = "tex"},
};

static const tam_texture_desc k_textures[] = {
    {.sampler = "tex", .default_generator = TAM_GENERATOR_CHECKER},
};

static tam_result describe(const tam_host* host, tam_technique_desc* out) {
    (void)host;
    TAM_SET_FAMILY(out, "texturing");  /* bench: one Pareto front per family */
    return TAM_SET_TECHNIQUE(out, "Basic texturing: one 2D texture (seed §2.1)", k_passes, k_uniforms, k_textures);
}

/* The texel at the exact (u, v), through the same scale and offset. */
static tam_result shade_reference(const tam_reference_sample* s, const tam_reference_api* api,
                                  tam_reference_context* ctx, double out[3]) {
    double scale[2], offset[2];
    if (api->uniform(ctx, "u_texcoord_scale", scale, 2) != TAM_OK ||
        api->uniform(ctx, "u_texcoord_offset", offset, 2) != TAM_OK)
        return TAM_ERROR_FAILED;
    const double st[2] = {s->texcoord[0] * scale[0] + offset[0], s->texcoord[1] * scale[1] + offset[1]};
    double texel[4];
    if (api->sample_2d(ctx, "tex", st, texel) != TAM_OK) return TAM_ERROR_FAILED;
    for (int k = 0; k < 3; ++k) out[k] = texel[k];
    return TAM_OK;
}

TAM_DEFINE_PLUGIN_WITH_REFERENCE("basic_texture", describe, shade_reference)

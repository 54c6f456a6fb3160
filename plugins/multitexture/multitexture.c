/* Multitexturing (seed thesis §2.2): two samplers on two texture units, colour = tex1 · tex2. */
#include "tam_reference_math.h"
#include "tamarin/plugin.h"

static const tam_pass_desc k_passes[] = {
    {.name = "main",
     .vertex_shader = "multitexture/multitexture.vert",
     .fragment_shader = "multitexture/multitexture.frag"},
};

static const tam_uniform_desc k_uniforms[] = {
    {.name = "u_model_view_projection", .type = TAM_TYPE_MAT4,
     .semantic = TAM_SEMANTIC_MODEL_VIEW_PROJECTION},
    /* gl_TextureMatrix[0] and [1]: scale and offset per unit; offsets reduced modulo 1 where
     * their texture repeats (2 where it mirrors, not at all where it clamps). */
    {.name = "u_texcoord_scale0", .type = TAM_TYPE_VEC2, .default_value = {1.0f, 1.0f},
     .min_value = -1024.0f, .max_value = 1024.0f},
    {.name = "u_texcoord_offset0", .type = TAM_TYPE_VEC2, .period = 1.0f, .period_sampler = "tex1"},
    {.name = "u_texcoord_scale1", .type = TAM_TYPE_VEC2, .default_value = {1.0f, 1.0f},
     .min_value = -1024.0f, .max_value = 1024.0f},
    {.name = "u_texcoord_offset1", .type = TAM_TYPE_VEC2, .period = 1.0f, .period_sampler = "tex2"},
};

static const tam_texture_desc k_textures[] = {
    {.sampler = "tex1", .default_generator = TAM_GENERATOR_CHECKER},
    {.sampler = "tex2", .default_generator = TAM_GENERATOR_GRADIENT},
};

static tam_result describe(const tam_host* host, tam_technique_desc* out) {
    (void)host;
    TAM_SET_FAMILY(out, "texturing");  /* bench: one Pareto front per family */
    return TAM_SET_TECHNIQUE(out, "Multitexturing: two 2D textures multiplied (seed §2.2)", k_passes, k_uniforms, k_textures);
}

static tam_result shade_reference(const tam_reference_sample* s, const tam_reference_api* api,
                                  tam_reference_context* ctx, double out[3]) {
    double s0[2], o0[2], s1[2], o1[2], a[4], b[4];
    if (api->uniform(ctx, "u_texcoord_scale0", s0, 2) != TAM_OK || api->uniform(ctx, "u_texcoord_offset0", o0, 2) != TAM_OK ||
        api->uniform(ctx, "u_texcoord_scale1", s1, 2) != TAM_OK || api->uniform(ctx, "u_texcoord_offset1", o1, 2) != TAM_OK)
        return TAM_ERROR_FAILED;
    const double st0[2] = {s->texcoord[0] * s0[0] + o0[0], s->texcoord[1] * s0[1] + o0[1]};
    const double st1[2] = {s->texcoord[0] * s1[0] + o1[0], s->texcoord[1] * s1[1] + o1[1]};
    if (api->sample_2d(ctx, "tex1", st0, a) != TAM_OK || api->sample_2d(ctx, "tex2", st1, b) != TAM_OK)
        return TAM_ERROR_FAILED;
    for (int k = 0; k < 3; ++k) out[k] = a[k] * b[k];
    return TAM_OK;
}

TAM_DEFINE_PLUGIN_WITH_REFERENCE("multitexture", describe, shade_reference)

/* Built as if against a later header in which every element struct gained a field (the widget
 * hints and pass state later issues add): each element is the current struct with a field
 * appended, exactly the layout appending gives, and the element sizes say so. The host, whose
 * header is older than this plugin's, must stride by the plugin's sizes, read what it knows and
 * ignore the rest. The appended fields hold values the host would refuse if it read them. */
#include "tamarin/plugin.h"

typedef struct future_pass_desc { tam_pass_desc v1; uint32_t state_bits; uint32_t reserved; } future_pass_desc;
typedef struct future_uniform_desc { tam_uniform_desc v1; uint32_t widget; const char* label; } future_uniform_desc;
typedef struct future_texture_desc { tam_texture_desc v1; uint32_t anisotropy; uint32_t reserved; } future_texture_desc;
typedef struct future_target_desc { tam_render_target_desc v1; uint32_t samples; uint32_t reserved; } future_target_desc;

static const future_pass_desc k_passes[] = {
    {{.name = "to_target", .vertex_shader = "test/uv.vert", .fragment_shader = "test/tint.frag",
      .target = "side"}, 0xFFFFFFFFu, 7},
    {{.name = "main", .vertex_shader = "test/uv.vert", .fragment_shader = "test/tint.frag",
      .cull = TAM_CULL_NONE}, 0xFFFFFFFFu, 7},
};
static const future_uniform_desc k_uniforms[] = {
    {{.name = "u_mvp", .type = TAM_TYPE_MAT4, .semantic = TAM_SEMANTIC_MODEL_VIEW_PROJECTION}, 99, "MVP"},
    {{.name = "u_tint", .type = TAM_TYPE_VEC4, .default_value = {0.25f, 0.5f, 0.75f, 1.0f}}, 99, "Tint"},
    {{.name = "u_gain", .type = TAM_TYPE_FLOAT, .default_value = {3}, .min_value = 1, .max_value = 5}, 99, "Gain"},
};
static const future_texture_desc k_textures[] = {
    {{.sampler = "tex", .default_generator = TAM_GENERATOR_GRADIENT}, 0xFFFFFFFFu, 7},
    {{.sampler = "side_tex", .render_target = "side", .wrap = TAM_WRAP_CLAMP}, 0xFFFFFFFFu, 7},
};
static const future_target_desc k_targets[] = {
    {{.name = "side", .width = 64, .height = 32, .format = TAM_FORMAT_RGBA8_SRGB}, 0xFFFFFFFFu, 7},
};

static tam_result describe(const tam_host* h, tam_technique_desc* d) {
    (void)h;
    d->description = "test: built against a header with a field appended to every element";
    d->passes = &k_passes[0].v1;
    d->pass_count = 2;
    d->pass_size = sizeof(future_pass_desc);
    d->uniforms = &k_uniforms[0].v1;
    d->uniform_count = 3;
    d->uniform_size = sizeof(future_uniform_desc);
    d->textures = &k_textures[0].v1;
    d->texture_count = 2;
    d->texture_size = sizeof(future_texture_desc);
    d->render_targets = &k_targets[0].v1;
    d->render_target_count = 1;
    d->render_target_size = sizeof(future_target_desc);
    return TAM_OK;
}
static const tam_plugin k_plugin = {.struct_size = sizeof(tam_plugin), .abi_version = TAM_PLUGIN_ABI_VERSION,
                                    .name = "future_header", .describe = describe};
TAM_EXPORT const tam_plugin* tam_get_plugin(uint32_t v) { return v == TAM_PLUGIN_ABI_VERSION ? &k_plugin : 0; }

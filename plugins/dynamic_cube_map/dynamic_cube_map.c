/* A two-pass dynamic cube map, to prove passes and render targets: pass 1 renders the
 * surroundings (a procedural sky whose sun circles over time) into the six faces of a cube
 * render target centred on the object; pass 2 draws the object sampling it as in §2.4; pass 3
 * fills the frame's background with the same surroundings. */
#include "tam_reference_math.h"
#include "tamarin/plugin.h"

static const tam_render_target_desc k_targets[] = {
    {.name = "surroundings", .kind = TAM_TARGET_CUBE, .width = 128},
};

static const tam_pass_desc k_passes[] = {
    {.name = "surroundings", .target = "surroundings", .geometry = TAM_GEOMETRY_FULLSCREEN,
     .vertex_shader = "dynamic_cube_map/surroundings.vert",
     .fragment_shader = "dynamic_cube_map/surroundings.frag",
     .depth = TAM_DEPTH_OFF, .cull = TAM_CULL_NONE},
    {.name = "object",
     .vertex_shader = "cube_map/cube_map.vert",
     .fragment_shader = "cube_map/cube_map.frag"},
    {.name = "backdrop", .geometry = TAM_GEOMETRY_FULLSCREEN, .clear = TAM_CLEAR_NONE,
     .vertex_shader = "dynamic_cube_map/surroundings.vert",
     .fragment_shader = "dynamic_cube_map/surroundings.frag",
     .depth = TAM_DEPTH_TEST_ONLY, .cull = TAM_CULL_NONE},
};

static const tam_uniform_desc k_uniforms[] = {
    {.name = "u_model_view_projection", .type = TAM_TYPE_MAT4,
     .semantic = TAM_SEMANTIC_MODEL_VIEW_PROJECTION},
    {.name = "u_model", .type = TAM_TYPE_MAT4, .semantic = TAM_SEMANTIC_MODEL},
    {.name = "u_model_normal_matrix", .type = TAM_TYPE_MAT3, .semantic = TAM_SEMANTIC_MODEL_NORMAL_MATRIX},
    {.name = "u_camera_position", .type = TAM_TYPE_VEC3, .semantic = TAM_SEMANTIC_CAMERA_POSITION},
    {.name = "u_inverse_view_projection", .type = TAM_TYPE_MAT4,
     .semantic = TAM_SEMANTIC_INVERSE_VIEW_PROJECTION},
    /* The sun turns at 0.5 rad/s: one turn per 4π s, so the host hands over time modulo 4π,
     * reduced in double, and a long run never loses the sun's precision. The float period is
     * for hosts before period_exact: 4π rounded to float is 3.5e-7 long, an error that grows
     * by that much every turn. */
    {.name = "u_far_depth", .type = TAM_TYPE_FLOAT, .semantic = TAM_SEMANTIC_FAR_DEPTH},
    {.name = "u_time", .type = TAM_TYPE_FLOAT, .semantic = TAM_SEMANTIC_TIME,
     .period = 12.566370614359172f, .period_exact = 12.566370614359172},
};

static const tam_texture_desc k_textures[] = {
    {.sampler = "baseMap", .default_generator = TAM_GENERATOR_CHECKER},
    {.sampler = "cubeMap", .kind = TAM_TEXTURE_CUBE, .render_target = "surroundings"},
};

static tam_result describe(const tam_host* host, tam_technique_desc* out) {
    (void)host;
    TAM_SET_FAMILY(out, "environment mapping");  /* bench: one Pareto front per family */
    const tam_result result = TAM_SET_TECHNIQUE(
        out, "Dynamic cube map: surroundings rendered into a cube target, then sampled", k_passes,
        k_uniforms, k_textures);
    return result != TAM_OK ? result : TAM_SET_RENDER_TARGETS(out, k_targets);
}

TAM_DEFINE_PLUGIN("dynamic_cube_map", describe)

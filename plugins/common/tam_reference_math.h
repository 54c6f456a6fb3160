/* Helpers shared by the seed plugins (plain C99, header only): the Phong uniform list, and double-precision vector helpers for reference shading.
 * The reference is what a technique should produce, so it uses the exact formulas: the
 * reflection from the analytic normal, the environment evaluated directly, Phong with
 * 0^0 = 1. */
#ifndef TAM_REFERENCE_MATH_H
#define TAM_REFERENCE_MATH_H

#include <math.h>

#include "tamarin/plugin_helpers.h"

static inline double tam_dot3(const double a[3], const double b[3]) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static inline void tam_normalize3(double v[3]) {
    const double length = sqrt(tam_dot3(v, v));
    if (length > 0.0) {
        v[0] /= length;
        v[1] /= length;
        v[2] /= length;
    }
}

/* GLSL's reflect(I, N) = I − 2·(N·I)·N. */
static inline void tam_reflect3(const double i[3], const double n[3], double out[3]) {
    const double d = 2.0 * tam_dot3(n, i);
    for (int k = 0; k < 3; ++k) out[k] = i[k] - d * n[k];
}

/* The world-space reflection of the view ray at the sample. */
static inline void tam_view_reflection(const tam_reference_sample* s, double out[3]) {
    double eye[3] = {s->position[0] - s->camera_position[0], s->position[1] - s->camera_position[1],
                     s->position[2] - s->camera_position[2]};
    tam_normalize3(eye);
    tam_reflect3(eye, s->normal, out);
}

/* Phong as the thesis writes it, I = Ia·ka + Id·kd·(L·N) + Is·ks·(R·V)^n, split in the part
 * that multiplies the surface colour and the highlight added on top; 0^0 = 1. */
static inline void tam_phong_reference(const tam_reference_sample* s, double ambient_diffuse[3],
                                       double specular[3]) {
    double l[3] = {s->light_position[0] - s->position[0], s->light_position[1] - s->position[1],
                   s->light_position[2] - s->position[2]};
    double v[3] = {s->camera_position[0] - s->position[0], s->camera_position[1] - s->position[1],
                   s->camera_position[2] - s->position[2]};
    tam_normalize3(l);
    tam_normalize3(v);
    const double l_dot_n = tam_dot3(l, s->normal);
    const double minus_l[3] = {-l[0], -l[1], -l[2]};
    double r[3];
    tam_reflect3(minus_l, s->normal, r);
    const double r_dot_v = tam_dot3(r, v) > 0.0 ? tam_dot3(r, v) : 0.0;
    const double n = s->material_shininess;
    const double highlight = l_dot_n > 0.0 ? (n <= 0.0 ? 1.0 : pow(r_dot_v, n)) : 0.0;
    for (int k = 0; k < 3; ++k) {
        ambient_diffuse[k] = s->light_ambient[k] * s->material_ambient[k] +
                             s->light_diffuse[k] * s->material_diffuse[k] * (l_dot_n > 0.0 ? l_dot_n : 0.0);
        specular[k] = s->light_specular[k] * s->material_specular[k] * highlight;
    }
}

/* The base texel (sampler `base_sampler`) at the surface's texcoords and the environment in the
 * view's world-space reflection: what every environment-mapping technique combines. */
static inline tam_result tam_base_and_environment(const tam_reference_sample* s, const tam_reference_api* api,
                                                  tam_reference_context* ctx, const char* base_sampler,
                                                  double base[4], double env[3]) {
    double r[3];
    tam_view_reflection(s, r);
    if (api->sample_2d(ctx, base_sampler, s->texcoord, base) != TAM_OK || api->environment(ctx, r, env) != TAM_OK)
        return TAM_ERROR_FAILED;
    return TAM_OK;
}

/* The light and material uniforms every Phong technique declares, fed by host semantics. */
#define TAM_PHONG_UNIFORMS                                                                              \
    {.name = "u_light_position", .type = TAM_TYPE_VEC3, .semantic = TAM_SEMANTIC_LIGHT_POSITION},      \
    {.name = "u_light_ambient", .type = TAM_TYPE_VEC3, .semantic = TAM_SEMANTIC_LIGHT_AMBIENT},        \
    {.name = "u_light_diffuse", .type = TAM_TYPE_VEC3, .semantic = TAM_SEMANTIC_LIGHT_DIFFUSE},        \
    {.name = "u_light_specular", .type = TAM_TYPE_VEC3, .semantic = TAM_SEMANTIC_LIGHT_SPECULAR},      \
    {.name = "u_material_ambient", .type = TAM_TYPE_VEC3, .semantic = TAM_SEMANTIC_MATERIAL_AMBIENT},  \
    {.name = "u_material_diffuse", .type = TAM_TYPE_VEC3, .semantic = TAM_SEMANTIC_MATERIAL_DIFFUSE},  \
    {.name = "u_material_specular", .type = TAM_TYPE_VEC3, .semantic = TAM_SEMANTIC_MATERIAL_SPECULAR},\
    {.name = "u_material_shininess", .type = TAM_TYPE_FLOAT, .semantic = TAM_SEMANTIC_MATERIAL_SHININESS}

/* The transforms and eye position a world-space reflection technique (cube map, equirect)
 * declares, fed by host semantics. */
#define TAM_WORLD_REFLECTION_UNIFORMS                                                                        \
    {.name = "u_model_view_projection", .type = TAM_TYPE_MAT4, .semantic = TAM_SEMANTIC_MODEL_VIEW_PROJECTION}, \
    {.name = "u_model", .type = TAM_TYPE_MAT4, .semantic = TAM_SEMANTIC_MODEL},                            \
    {.name = "u_model_normal_matrix", .type = TAM_TYPE_MAT3, .semantic = TAM_SEMANTIC_MODEL_NORMAL_MATRIX}, \
    {.name = "u_camera_position", .type = TAM_TYPE_VEC3, .semantic = TAM_SEMANTIC_CAMERA_POSITION}

#endif

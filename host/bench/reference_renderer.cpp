// [SECTION] The context the plugin's reference shading calls back into
// [SECTION] The ray-cast loop
#include "bench/reference_renderer.h"

#include <cmath>
#include <cstring>
#include <map>
#include <memory>

#include "reference/gl_sampling.h"
#include "reference/surface_intersection.h"
#include "render/technique_renderer.h"
#include "scene/frame_matrices.h"
#include "scene/procedural_environment.h"

// The opaque handle of the C ABI is this struct.
struct tam_reference_context {
    // Texture lookups are recorded at the two neighbouring pixels first, so that the centre's
    // lookup knows how far each coordinate moves per pixel: GL's footprint, hence its LOD.
    enum class Mode { record_dx, record_dy, shade } mode = Mode::shade;
    std::vector<glm::dvec2> dx_calls, dy_calls;
    std::size_t call = 0;
    struct Texture {
        std::unique_ptr<tamarin::ReferenceTexture2D> texture;
        tamarin::SampleFilter filter = tamarin::SampleFilter::trilinear;
        tamarin::SampleWrap wrap = tamarin::SampleWrap::repeat;
        int width = 1, height = 1;
    };
    std::map<std::string, Texture> textures;
    const tamarin::TechniquePlan* plan = nullptr;
    tamarin::ProceduralEnvironment environment;
};

namespace tamarin {
namespace {

// [SECTION] The context the plugin's reference shading calls back into

tam_result sample_2d(tam_reference_context* ctx, const char* sampler, const double st[2], double out[4]) {
    auto it = ctx->textures.find(sampler ? sampler : "");
    if (it == ctx->textures.end()) return TAM_ERROR_INVALID_ARGUMENT;
    const glm::dvec2 coord(st[0], st[1]);
    const std::size_t call = ctx->call++;
    if (ctx->mode == tam_reference_context::Mode::record_dx) ctx->dx_calls.push_back(coord);
    if (ctx->mode == tam_reference_context::Mode::record_dy) ctx->dy_calls.push_back(coord);
    double lod = 0.0;
    if (ctx->mode == tam_reference_context::Mode::shade) {
        // GL's scale factor ρ = max(|∂(u,v)/∂x|, |∂(u,v)/∂y|) in texels; λ = log2 ρ.
        const glm::dvec2 size(it->second.width, it->second.height);
        double rho = 0.0;
        if (call < ctx->dx_calls.size()) rho = std::max(rho, glm::length((ctx->dx_calls[call] - coord) * size));
        if (call < ctx->dy_calls.size()) rho = std::max(rho, glm::length((ctx->dy_calls[call] - coord) * size));
        lod = rho > 0.0 ? std::log2(rho) : 0.0;
    }
    const glm::dvec4 v = it->second.texture->sample(coord, it->second.filter, it->second.wrap, lod);
    for (int k = 0; k < 4; ++k) out[k] = v[k];
    return TAM_OK;
}

tam_result environment(tam_reference_context* ctx, const double direction[3], double out[3]) {
    const glm::dvec3 r = ctx->environment.radiance({direction[0], direction[1], direction[2]});
    out[0] = r.r;
    out[1] = r.g;
    out[2] = r.b;
    return TAM_OK;
}

tam_result uniform(tam_reference_context* ctx, const char* name, double* out, uint32_t count) {
    if (!name || !out) return TAM_ERROR_INVALID_ARGUMENT;
    for (const auto& setting : ctx->plan->entry.uniforms) {
        if (setting.name != name) continue;
        if (setting.values.size() != count) return TAM_ERROR_INVALID_ARGUMENT;
        std::copy(setting.values.begin(), setting.values.end(), out);
        return TAM_OK;
    }
    const UniformDescription* declared = ctx->plan->description.find_uniform(name);
    if (!declared || declared->semantic != TAM_SEMANTIC_NONE || component_count(declared->type) != count)
        return TAM_ERROR_INVALID_ARGUMENT;
    for (uint32_t k = 0; k < count; ++k) out[k] = declared->default_value[k];
    return TAM_OK;
}

SampleWrap wrap_of(tam_wrap wrap) {
    return wrap == TAM_WRAP_CLAMP ? SampleWrap::clamp : wrap == TAM_WRAP_MIRROR ? SampleWrap::mirror
                                                                               : SampleWrap::repeat;
}

void copy3(const glm::dvec3& v, double out[3]) {
    out[0] = v.x;
    out[1] = v.y;
    out[2] = v.z;
}

}  // namespace

// [SECTION] The ray-cast loop

Expected<ReferenceFrame> render_reference(const TechniquePlan& plan, const Workspace& workspace,
                                          int width, int height, double time, bool clamp_to_unit) {
    const tam_shade_reference_fn shade = plan.plugin->shade_reference();
    if (!shade)
        return Diagnostic::error(plan.plugin->path().string(), 0, 0,
                                 "plugin '" + plan.plugin->name() + "' has no reference shading");
    tam_reference_context ctx;
    ctx.plan = &plan;
    for (const auto& texture : plan.description.textures) {
        auto binding = resolve_sampler_binding(plan, texture.sampler, workspace);
        if (!binding || binding->source.is_cube()) continue;  // environments are evaluated exactly
        auto image = load_image_source(binding->source);
        if (!image) return image.error();
        tam_reference_context::Texture t;
        t.width = image->width;
        t.height = image->height;
        t.texture = std::make_unique<ReferenceTexture2D>(*image);
        // The ideal is the texture filtered over the pixel's footprint, whatever filter the
        // technique runs with: that is what the filter knob's error is measured against.
        t.filter = SampleFilter::trilinear;
        t.wrap = wrap_of(binding->sampler.wrap);
        ctx.textures.emplace(texture.sampler, std::move(t));
    }
    static const tam_reference_api api{sizeof(tam_reference_api), &sample_2d, &environment, &uniform};

    const FrameMatrices m =
        compute_frame_matrices(workspace.scene, time, static_cast<double>(width) / height);
    const LightDesc& light = workspace.scene.light;
    const MaterialDesc& material = plan.entry.material;
    tam_reference_sample sample{};
    sample.struct_size = sizeof sample;
    copy3(m.camera_position, sample.camera_position);
    copy3(light.position, sample.light_position);
    copy3(light.ambient, sample.light_ambient);
    copy3(light.diffuse, sample.light_diffuse);
    copy3(light.specular, sample.light_specular);
    copy3(material.ambient, sample.material_ambient);
    copy3(material.diffuse, sample.material_diffuse);
    copy3(material.specular, sample.material_specular);
    sample.material_shininess = material.shininess;

    ReferenceFrame frame;
    frame.width = width;
    frame.height = height;
    frame.color.assign(static_cast<std::size_t>(width) * height, glm::dvec3(0.0));
    frame.coverage.assign(frame.color.size(), 0);
    const auto hit_at = [&](double px, double py) {
        return intersect_surface(workspace.scene.mesh, m.model,
                                 camera_ray_at(m.view, m.projection, {px, py}, width, height));
    };
    const auto fill = [&](const SurfaceHit& hit) {
        copy3(hit.position, sample.position);
        copy3(hit.normal, sample.normal);
        sample.texcoord[0] = hit.texcoord.x;
        sample.texcoord[1] = hit.texcoord.y;
    };
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const auto hit = hit_at(x + 0.5, y + 0.5);
            if (!hit) continue;
            double rgb[3] = {0, 0, 0};
            // Screen-space neighbours: +x, and −y in image rows (+y on GL's screen).
            const auto right = hit_at(x + 1.5, y + 0.5);
            const auto up = hit_at(x + 0.5, y - 0.5);
            ctx.dx_calls.clear();
            ctx.dy_calls.clear();
            if (right) {
                fill(*right);
                ctx.mode = tam_reference_context::Mode::record_dx;
                ctx.call = 0;
                shade(&sample, &api, &ctx, rgb);
            }
            if (up) {
                fill(*up);
                ctx.mode = tam_reference_context::Mode::record_dy;
                ctx.call = 0;
                shade(&sample, &api, &ctx, rgb);
            }
            fill(*hit);
            ctx.mode = tam_reference_context::Mode::shade;
            ctx.call = 0;
            if (shade(&sample, &api, &ctx, rgb) != TAM_OK)
                return Diagnostic::error(plan.plugin->path().string(), 0, 0,
                                         "plugin '" + plan.plugin->name() + "': shade_reference failed");
            glm::dvec3 c(rgb[0], rgb[1], rgb[2]);
            if (clamp_to_unit) c = glm::clamp(c, 0.0, 1.0);
            const std::size_t i = static_cast<std::size_t>(y) * width + x;
            frame.color[i] = c;
            frame.coverage[i] = 1;
        }
    }
    return frame;
}

}  // namespace tamarin

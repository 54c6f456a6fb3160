// [SECTION] Types and GL mapping
// [SECTION] Binding: a source for every active uniform and sampler
// [SECTION] Drawing
#include "render/technique_renderer.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>

#include <glm/gtc/type_ptr.hpp>

#include "gl/program_builder.h"
#include "scene/frame_matrices.h"

namespace tamarin {

// [SECTION] Types and GL mapping

struct TechniqueRenderer::UniformSlot {
    enum class Source { semantic, value };
    std::string name;
    GLint location = -1;
    GLenum gl_type = 0;
    unsigned count = 0;           // components
    Source source = Source::value;
    tam_semantic semantic = TAM_SEMANTIC_NONE;
    std::array<float, 16> value{};
    bool plugin_driven = false;   // update() may set it
    double period = 0.0;          // > 0: reduced modulo the period in double before upload
    std::array<double, 16> exact{};  // value uniforms as the workspace wrote them
    std::array<float, 16> last{};
    bool uploaded = false;
};

struct TechniqueRenderer::SamplerSlot {
    std::string name;
    GLint location = -1;
    GLuint texture = 0;
    GLint unit = 0;
    std::shared_ptr<const gl::Texture> keep_alive;  // library textures; targets are owned here
};

// A plugin's offscreen target: a colour texture (2D, or a cube with six faces) with mipmaps
// regenerated after each write, and a depth buffer.
struct TechniqueRenderer::RenderTarget {
    RenderTargetDescription desc;
    int width = 0, height = 0;
    gl::Texture color;
    gl::Renderbuffer depth;
    std::vector<gl::Framebuffer> framebuffers;  // one per face
};

struct TechniqueRenderer::Pass {
    PassDescription desc;
    std::string display;  // fragment shader path, for messages
    gl::Program program;
    gl::ProgramReflection reflection;
    gl::VertexArray vao;
    std::vector<UniformSlot> uniforms;
    std::vector<SamplerSlot> samplers;
    bool legacy_matrices = false;  // reads gl_ModelViewMatrix & co. (or calls ftransform)
    bool legacy_lighting = false;  // reads gl_LightSource / gl_FrontMaterial
    RenderTarget* target = nullptr;  // null = the frame
    const GpuMesh* geometry = nullptr;
};

namespace {

// The tam type a reflected GL type accepts values as (bool takes int).
std::optional<tam_uniform_type> tam_type_of(GLenum type) {
    switch (type) {
        case GL_FLOAT: return TAM_TYPE_FLOAT;
        case GL_FLOAT_VEC2: return TAM_TYPE_VEC2;
        case GL_FLOAT_VEC3: return TAM_TYPE_VEC3;
        case GL_FLOAT_VEC4: return TAM_TYPE_VEC4;
        case GL_INT: case GL_BOOL: return TAM_TYPE_INT;
        case GL_INT_VEC2: case GL_BOOL_VEC2: return TAM_TYPE_IVEC2;
        case GL_INT_VEC3: case GL_BOOL_VEC3: return TAM_TYPE_IVEC3;
        case GL_INT_VEC4: case GL_BOOL_VEC4: return TAM_TYPE_IVEC4;
        case GL_FLOAT_MAT3: return TAM_TYPE_MAT3;
        case GL_FLOAT_MAT4: return TAM_TYPE_MAT4;
        default: return std::nullopt;
    }
}

bool is_int_type(GLenum type) {
    switch (type) {
        case GL_INT: case GL_INT_VEC2: case GL_INT_VEC3: case GL_INT_VEC4:
        case GL_BOOL: case GL_BOOL_VEC2: case GL_BOOL_VEC3: case GL_BOOL_VEC4:
            return true;
        default: return false;
    }
}

// x modulo period in [0, period), exact in double for any x a workspace can write.
double reduce_periodic(double x, double period) {
    const double r = std::fmod(x, period);
    return r < 0.0 ? r + period : r;
}

bool depends_on_model(tam_semantic s) {
    return s == TAM_SEMANTIC_MODEL || s == TAM_SEMANTIC_MODEL_VIEW ||
           s == TAM_SEMANTIC_MODEL_VIEW_PROJECTION || s == TAM_SEMANTIC_NORMAL_MATRIX ||
           s == TAM_SEMANTIC_MODEL_NORMAL_MATRIX;
}

bool depends_on_time(tam_semantic s) {
    return s == TAM_SEMANTIC_TIME || s == TAM_SEMANTIC_TIME_DELTA || s == TAM_SEMANTIC_FRAME;
}

template <class M>
void copy_matrix(const M& m, std::array<float, 16>& out) {
    const auto* p = glm::value_ptr(m);
    for (std::size_t i = 0; i < sizeof(M) / sizeof(double); ++i) out[i] = static_cast<float>(p[i]);
}

void colour_value(const glm::dvec3& c, std::array<float, 16>& out) {
    out[0] = static_cast<float>(c.r);
    out[1] = static_cast<float>(c.g);
    out[2] = static_cast<float>(c.b);
    out[3] = 1.0f;
}

struct SemanticContext {
    bool reversed_depth;
    const FrameMatrices& matrices;
    const FrameInfo& frame;
    int width, height;
    const LightDesc& light;
    const MaterialDesc& material;
};

void semantic_value(tam_semantic semantic, const SemanticContext& c, std::array<float, 16>& out) {
    out = {};
    const FrameMatrices& m = c.matrices;
    const FrameInfo& frame = c.frame;
    switch (semantic) {
        case TAM_SEMANTIC_MODEL: copy_matrix(m.model, out); break;
        case TAM_SEMANTIC_VIEW: copy_matrix(m.view, out); break;
        case TAM_SEMANTIC_PROJECTION: copy_matrix(m.projection, out); break;
        case TAM_SEMANTIC_MODEL_VIEW: copy_matrix(m.model_view, out); break;
        case TAM_SEMANTIC_VIEW_PROJECTION: copy_matrix(m.view_projection, out); break;
        case TAM_SEMANTIC_MODEL_VIEW_PROJECTION: copy_matrix(m.model_view_projection, out); break;
        case TAM_SEMANTIC_NORMAL_MATRIX: copy_matrix(m.normal, out); break;
        case TAM_SEMANTIC_MODEL_NORMAL_MATRIX: copy_matrix(m.model_normal, out); break;
        case TAM_SEMANTIC_CAMERA_POSITION:
            out[0] = static_cast<float>(m.camera_position.x);
            out[1] = static_cast<float>(m.camera_position.y);
            out[2] = static_cast<float>(m.camera_position.z);
            out[3] = 1.0f;
            break;
        case TAM_SEMANTIC_TIME: out[0] = static_cast<float>(frame.time); break;
        case TAM_SEMANTIC_TIME_DELTA: out[0] = static_cast<float>(frame.time_delta); break;
        case TAM_SEMANTIC_FRAME: out[0] = static_cast<float>(frame.index); break;
        case TAM_SEMANTIC_RESOLUTION:
            out[0] = static_cast<float>(c.width);
            out[1] = static_cast<float>(c.height);
            break;
        case TAM_SEMANTIC_INVERSE_VIEW_PROJECTION: copy_matrix(glm::inverse(m.view_projection), out); break;
        case TAM_SEMANTIC_LIGHT_POSITION: colour_value(c.light.position, out); break;
        case TAM_SEMANTIC_LIGHT_AMBIENT: colour_value(c.light.ambient, out); break;
        case TAM_SEMANTIC_LIGHT_DIFFUSE: colour_value(c.light.diffuse, out); break;
        case TAM_SEMANTIC_LIGHT_SPECULAR: colour_value(c.light.specular, out); break;
        case TAM_SEMANTIC_MATERIAL_AMBIENT: colour_value(c.material.ambient, out); break;
        case TAM_SEMANTIC_MATERIAL_DIFFUSE: colour_value(c.material.diffuse, out); break;
        case TAM_SEMANTIC_MATERIAL_SPECULAR: colour_value(c.material.specular, out); break;
        case TAM_SEMANTIC_MATERIAL_SHININESS: out[0] = static_cast<float>(c.material.shininess); break;
        case TAM_SEMANTIC_FAR_DEPTH: out[0] = c.reversed_depth ? 0.0f : 1.0f; break;
        default: break;
    }
}

void upload(GLuint program, const TechniqueRenderer::UniformSlot& slot,
            const std::array<float, 16>& v) {
    const GLint loc = slot.location;
    if (is_int_type(slot.gl_type)) {
        GLint i[4];
        for (unsigned k = 0; k < slot.count && k < 4; ++k) i[k] = static_cast<GLint>(std::lround(v[k]));
        switch (slot.count) {
            case 1: glProgramUniform1iv(program, loc, 1, i); break;
            case 2: glProgramUniform2iv(program, loc, 1, i); break;
            case 3: glProgramUniform3iv(program, loc, 1, i); break;
            default: glProgramUniform4iv(program, loc, 1, i); break;
        }
        return;
    }
    switch (slot.gl_type) {
        case GL_FLOAT: glProgramUniform1fv(program, loc, 1, v.data()); break;
        case GL_FLOAT_VEC2: glProgramUniform2fv(program, loc, 1, v.data()); break;
        case GL_FLOAT_VEC3: glProgramUniform3fv(program, loc, 1, v.data()); break;
        case GL_FLOAT_VEC4: glProgramUniform4fv(program, loc, 1, v.data()); break;
        case GL_FLOAT_MAT3: glProgramUniformMatrix3fv(program, loc, 1, GL_FALSE, v.data()); break;
        case GL_FLOAT_MAT4: glProgramUniformMatrix4fv(program, loc, 1, GL_FALSE, v.data()); break;
        default: break;
    }
}

const UniformSetting* find_setting(const TechniqueDesc& entry, const std::string& name) {
    for (const auto& u : entry.uniforms)
        if (u.name == name) return &u;
    return nullptr;
}

const SemanticBinding* find_semantic(const TechniqueDesc& entry, const std::string& name) {
    for (const auto& s : entry.semantics)
        if (s.uniform == name) return &s;
    return nullptr;
}

const TextureBinding* find_texture_binding(const TechniqueDesc& entry, const std::string& sampler) {
    for (const auto& t : entry.textures)
        if (t.sampler == sampler) return &t;
    return nullptr;
}

tam_filter to_tam(TextureFilter f) {
    switch (f) {
        case TextureFilter::nearest: return TAM_FILTER_NEAREST;
        case TextureFilter::bilinear: return TAM_FILTER_BILINEAR;
        case TextureFilter::trilinear: return TAM_FILTER_TRILINEAR;
        case TextureFilter::anisotropic: return TAM_FILTER_ANISOTROPIC;
    }
    return TAM_FILTER_TRILINEAR;
}

tam_wrap to_tam(TextureWrap w) {
    switch (w) {
        case TextureWrap::repeat: return TAM_WRAP_REPEAT;
        case TextureWrap::clamp: return TAM_WRAP_CLAMP;
        case TextureWrap::mirror: return TAM_WRAP_MIRROR;
    }
    return TAM_WRAP_REPEAT;
}

Diagnostic at(const SourceLocation& where, std::string message) {
    return Diagnostic::error(where.file, where.line, where.column, std::move(message));
}

// [SECTION] Binding: a source for every active uniform and sampler

// Gives the uniform a source; returns false (with an error in `report`) for a wrong binding.
bool bind_uniform(const gl::ActiveUniform& active, const TechniquePlan& plan,
                  TechniqueRenderer::UniformSlot& slot, Diagnostics& report,
                  const std::string& program_file) {
    using Slot = TechniqueRenderer::UniformSlot;
    const auto accepted = tam_type_of(active.type);
    const std::string type_name = gl::glsl_type_name(active.type);
    slot.name = active.name;
    slot.location = active.location;
    slot.gl_type = active.type;
    if (!accepted) {
        report.add(Diagnostic::warning(program_file, 0, 0,
                                       "active uniform '" + active.name + "' has type " + type_name +
                                           ", which the host cannot supply"));
        return true;
    }
    slot.count = component_count(*accepted);

    if (const SemanticBinding* binding = find_semantic(plan.entry, active.name)) {
        const tam_semantic semantic = *semantic_from_name(binding->semantic);  // checked by the plan
        if (!semantic_accepts(semantic, *accepted)) {
            report.add(at(binding->where, "semantic '" + binding->semantic + "' cannot feed uniform '" +
                                              active.name + "', a " + type_name + " in " + program_file));
            return false;
        }
        slot.source = Slot::Source::semantic;
        slot.semantic = semantic;
        return true;
    }
    const UniformDescription* declared = plan.description.find_uniform(active.name);
    if (declared && *accepted != declared->type) {
        report.add(Diagnostic::error(plan.plugin->path().string(), 0, 0,
                                     "plugin '" + plan.plugin->name() + "': uniform '" + active.name +
                                         "' is declared " + uniform_type_name(declared->type) +
                                         " but " + program_file + " declares it " + type_name));
        return false;
    }
    if (declared) slot.period = declared->period;
    if (declared && declared->semantic != TAM_SEMANTIC_NONE) {
        slot.source = Slot::Source::semantic;
        slot.semantic = declared->semantic;
        return true;
    }
    slot.source = Slot::Source::value;
    if (declared) {
        slot.value = declared->default_value;
        for (unsigned k = 0; k < 16; ++k) slot.exact[k] = declared->default_value[k];
        slot.plugin_driven = plan.plugin->has_update();
    }
    if (const UniformSetting* setting = find_setting(plan.entry, active.name)) {
        if (setting->values.size() != slot.count) {
            report.add(at(setting->where, "uniform '" + active.name + "' is a " + type_name + " in " +
                                              program_file + "; expected " + std::to_string(slot.count) +
                                              " number" + (slot.count == 1 ? "" : "s") + ", got " +
                                              std::to_string(setting->values.size())));
            return false;
        }
        for (unsigned k = 0; k < slot.count; ++k) {
            const double v = setting->values[k];
            if (declared && declared->has_range() &&
                (v < declared->min_value || v > declared->max_value)) {
                report.add(at(setting->where, "uniform '" + active.name + "': " + std::to_string(v) +
                                                  " is outside the plugin's range [" +
                                                  std::to_string(declared->min_value) + ", " +
                                                  std::to_string(declared->max_value) + "]"));
                return false;
            }
            slot.exact[k] = v;
        }
        // Reduced in double once: a float cannot hold 1e5 + 0.25 and its fraction both.
        for (unsigned k = 0; k < slot.count; ++k)
            slot.value[k] = static_cast<float>(slot.period > 0.0 ? reduce_periodic(slot.exact[k], slot.period)
                                                                 : slot.exact[k]);
        return true;
    }
    if (!declared)
        report.add(Diagnostic::warning(program_file, 0, 0,
                                       "active uniform '" + active.name +
                                           "' has no source: neither the plugin nor the workspace "
                                           "gives it a value or a semantic; it stays zero"));
    return true;
}

}  // namespace

TechniqueRenderer::~TechniqueRenderer() = default;

std::size_t TechniqueRenderer::uniform_slot_count() const {
    std::size_t n = 0;
    for (const auto& pass : m_passes) n += pass->uniforms.size();
    return n;
}

namespace {

GLenum target_format(tam_target_format format) {
    switch (format) {
        case TAM_FORMAT_RGBA8_SRGB: return GL_SRGB8_ALPHA8;
        case TAM_FORMAT_RGBA32F: return GL_RGBA32F;
        default: return GL_RGBA16F;
    }
}

// The GL cube-map face conventions: rendering face f with this view and a 90° projection
// gives the image that sampling direction f expects, with no flips.
glm::dmat4 cube_face_view(int face, const glm::dvec3& center) {
    static const glm::dvec3 dirs[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    static const glm::dvec3 ups[6] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};
    CameraDesc camera;
    camera.eye = center;
    camera.target = center + dirs[face];
    camera.up = ups[face];
    return view_matrix(camera);
}

}  // namespace

std::optional<SamplerBinding> resolve_sampler_binding(const TechniquePlan& plan, const std::string& sampler,
                                                      const Workspace& workspace) {
    const TextureDescription* declared = plan.description.find_texture(sampler);
    const TextureBinding* bound = find_texture_binding(plan.entry, sampler);
    if (!bound && !(declared && !declared->default_image.empty())) return std::nullopt;
    SamplerBinding out;
    TextureSource& source = out.source;
    const std::string generator =
        bound ? bound->generator : declared->default_image.substr(std::string("generate:").size());
    if (bound) {
        if (bound->file) source.file = *bound->file;
        source.faces = bound->cube_faces;
        if (bound->cross) source.cross = *bound->cross;
        if (bound->equirect) source.equirect = *bound->equirect;
        source.size = bound->generator_size;
        source.cells = bound->generator_cells;
        if (bound->face_size > 0) source.face_size = bound->face_size;
        source.layout = bound->layout;
        // Data (normal, height, mask) is linear unless the workspace says otherwise; colour is
        // what the file says, else sRGB.
        if (bound->color) source.encoding = *bound->color == TextureColor::linear ? ColorEncoding::linear : ColorEncoding::srgb;
        else if (bound->data != TextureData::color) source.encoding = ColorEncoding::linear;
        source.normal_map = bound->data == TextureData::normal;
    }
    const bool from_file = !source.file.empty() || !source.faces.empty() || !source.cross.empty() ||
                           !source.equirect.empty();
    source.generator = from_file ? "" : generator;
    if (source.generator == "environment" && source.layout.empty())
        source.layout = declared && declared->kind == TAM_TEXTURE_CUBE ? "cube" : "sphere";
    // A sphere map is the environment seen by this camera: eye space → world is the inverse
    // (transpose) of the view's rotation.
    source.eye_to_world = glm::transpose(glm::dmat3(view_matrix(workspace.scene.camera)));
    if (declared) out.sampler = {declared->filter, declared->wrap};
    if (bound && bound->filter) out.sampler.filter = to_tam(*bound->filter);
    if (bound && bound->wrap) out.sampler.wrap = to_tam(*bound->wrap);
    return out;
}

std::unique_ptr<TechniqueRenderer> TechniqueRenderer::create(TechniquePlan plan,
                                                             const Workspace& workspace,
                                                             SharedResources shared,
                                                             Diagnostics& report) {
    std::unique_ptr<TechniqueRenderer> renderer(new TechniqueRenderer());
    renderer->m_workspace = &workspace;
    renderer->m_plan = std::move(plan);
    const TechniquePlan& p = renderer->m_plan;
    const bool animated_model = workspace.scene.transform.spin_degrees_per_second != glm::dvec3(0.0);
    bool ok = true;
    GLint next_unit = 0;

    for (const auto& desc : p.description.render_targets) {
        auto target = std::make_unique<RenderTarget>();
        target->desc = desc;
        target->width = desc.width > 0 ? static_cast<int>(desc.width) : shared.frame_width;
        target->height = desc.height > 0 ? static_cast<int>(desc.height) : shared.frame_height;
        const bool cube = desc.kind == TAM_TARGET_CUBE;
        const int levels = std::bit_width(static_cast<unsigned>(std::max(target->width, target->height)));
        target->color = gl::Texture::create(cube ? GL_TEXTURE_CUBE_MAP : GL_TEXTURE_2D);
        glTextureStorage2D(target->color.name(), levels, target_format(desc.format), target->width,
                           target->height);
        glTextureParameteri(target->color.name(), GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
        glTextureParameteri(target->color.name(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
            glTextureParameteri(target->color.name(), wrap, GL_CLAMP_TO_EDGE);
        target->depth = gl::Renderbuffer::create();
        glNamedRenderbufferStorage(target->depth.name(), GL_DEPTH_COMPONENT32F, target->width, target->height);
        for (int face = 0; face < (cube ? 6 : 1); ++face) {
            gl::Framebuffer fbo = gl::Framebuffer::create();
            if (cube) glNamedFramebufferTextureLayer(fbo.name(), GL_COLOR_ATTACHMENT0, target->color.name(), 0, face);
            else glNamedFramebufferTexture(fbo.name(), GL_COLOR_ATTACHMENT0, target->color.name(), 0);
            glNamedFramebufferRenderbuffer(fbo.name(), GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, target->depth.name());
            target->framebuffers.push_back(std::move(fbo));
        }
        renderer->m_targets.push_back(std::move(target));
    }
    const auto find_target = [&](const std::string& name) -> RenderTarget* {
        for (auto& t : renderer->m_targets)
            if (t->desc.name == name) return t.get();
        return nullptr;
    };

    for (const auto& pass_plan : p.passes) {
        auto build = gl::build_program({{GL_VERTEX_SHADER, pass_plan.vertex},
                                        {GL_FRAGMENT_SHADER, pass_plan.fragment}});
        report.append(build.diagnostics);
        if (!build.ok()) {
            ok = false;
            continue;
        }
        auto pass = std::make_unique<Pass>();
        pass->desc = pass_plan.pass;
        pass->display = pass_plan.fragment.files.empty() ? "" : pass_plan.fragment.files[0];
        pass->program = std::move(build.program);
        pass->reflection = gl::reflect_program(pass->program.name());
        pass->target = pass->desc.target.empty() ? nullptr : find_target(pass->desc.target);
        pass->geometry = pass->desc.geometry == TAM_GEOMETRY_FULLSCREEN ? &shared.fullscreen : &shared.mesh;
        pass->vao = pass->geometry->make_vertex_array(pass->reflection, pass_plan.vertex.files[0], report,
                                                        p.entry.attributes);
        // ftransform() reads gl_ModelViewProjectionMatrix without listing it; compatibility
        // shaders get the fixed-function matrices whenever they read any gl_ state.
        pass->legacy_matrices = pass_plan.vertex.compatibility || pass->reflection.uses_builtin("gl_");
        pass->legacy_lighting = pass->reflection.uses_builtin("gl_LightSource") ||
                                pass->reflection.uses_builtin("gl_FrontMaterial") ||
                                pass->reflection.uses_builtin("gl_FrontLightProduct") ||
                                pass->reflection.uses_builtin("gl_LightModel");
        if (pass->legacy_matrices && animated_model) renderer->m_time_dependent = true;

        for (const auto& active : pass->reflection.uniforms) {
            if (active.is_builtin()) continue;
            if (gl::is_sampler_type(active.type)) {
                const TextureDescription* declared = p.description.find_texture(active.name);
                const TextureBinding* bound = find_texture_binding(p.entry, active.name);
                const bool cube_sampler = gl::is_cube_sampler_type(active.type);
                const SourceLocation where = bound ? bound->where : p.entry.where;
                GLuint texture = 0;
                std::shared_ptr<const gl::Texture> keep_alive;
                std::string what;
                if (!bound && declared && !declared->render_target.empty()) {
                    RenderTarget* target = find_target(declared->render_target);
                    if (target == pass->target) {
                        report.add(Diagnostic::error(pass->display, 0, 0,
                                                     "pass '" + pass->desc.name + "' samples render target '" +
                                                         target->desc.name + "' while drawing into it"));
                        ok = false;
                        continue;
                    }
                    if ((target->desc.kind == TAM_TARGET_CUBE) != cube_sampler) {
                        report.add(Diagnostic::error(pass->display, 0, 0,
                                                     "sampler '" + active.name + "' is a " +
                                                         gl::glsl_type_name(active.type) + " but render target '" +
                                                         target->desc.name + "' is " +
                                                         (cube_sampler ? "2D" : "a cube")));
                        ok = false;
                        continue;
                    }
                    texture = target->color.name();
                } else if (auto binding = resolve_sampler_binding(p, active.name, workspace)) {
                    const TextureSource& source = binding->source;
                    what = source.describe();
                    if (source.is_cube() != cube_sampler) {
                        report.add(at(where, "sampler '" + active.name + "' is a " +
                                                 gl::glsl_type_name(active.type) + " in " + pass->display +
                                                 " but " + what + " is " +
                                                 (source.is_cube() ? "a cube map" : "a 2D image") +
                                                 (cube_sampler ? "; bind { cube = [six faces] }, { cross = \"…\" }, "
                                                                 "{ equirect = \"…\" } or { generate = \"environment\", "
                                                                 "layout = \"cube\" }"
                                                               : "")));
                        ok = false;
                        continue;
                    }
                    auto bound_texture = shared.textures.get(source, binding->sampler);
                    if (!bound_texture) {
                        report.add(at(where, "texture '" + active.name + "': " +
                                                 format_diagnostic(bound_texture.error())));
                        ok = false;
                        continue;
                    }
                    texture = bound_texture->name();
                    keep_alive = bound_texture->texture;
                } else {
                    report.add(Diagnostic::warning(pass->display, 0, 0,
                                                   "active sampler '" + active.name +
                                                       "' has no texture: bind one in [technique.textures]"));
                    continue;
                }
                pass->samplers.push_back({active.name, active.location, texture, next_unit, keep_alive});
                glProgramUniform1i(pass->program.name(), active.location, next_unit);
                ++next_unit;
                continue;
            }
            UniformSlot slot;
            if (!bind_uniform(active, p, slot, report, pass->display)) {
                ok = false;
                continue;
            }
            if (slot.count == 0) continue;
            if (slot.source == UniformSlot::Source::semantic &&
                (depends_on_time(slot.semantic) || (animated_model && depends_on_model(slot.semantic))))
                renderer->m_time_dependent = true;
            if (slot.plugin_driven) renderer->m_time_dependent = true;
            pass->uniforms.push_back(slot);
        }
        renderer->m_passes.push_back(std::move(pass));
    }
    if (!ok) return nullptr;

    // Declared but used by no pass: the plugin and its shaders disagree, or the shader changed.
    const auto active_anywhere = [&](const std::string& name) {
        for (const auto& pass : renderer->m_passes)
            if (pass->reflection.find_uniform(name)) return true;
        return false;
    };
    // With the workspace's own shaders in place of the plugin's, unused declarations are
    // expected (the thesis's GLSL 1.10 reads gl_ state instead), so they are only notes.
    const bool overridden = p.entry.vertex || p.entry.fragment;
    const Severity unused = overridden ? Severity::note : Severity::warning;
    const std::string plugin_file = p.plugin->path().string();
    for (const auto& u : p.description.uniforms)
        if (!active_anywhere(u.name))
            report.add({unused, plugin_file, 0, 0,
                        "plugin '" + p.plugin->name() + "': declared uniform '" + u.name +
                            "' is not active in any pass of technique '" + p.entry.name + "'"});
    for (const auto& t : p.description.textures)
        if (!active_anywhere(t.sampler))
            report.add({unused, plugin_file, 0, 0,
                        "plugin '" + p.plugin->name() + "': declared texture '" + t.sampler +
                            "' is not sampled by any pass of technique '" + p.entry.name + "'"});
    for (const auto& u : p.entry.uniforms)
        if (!active_anywhere(u.name))
            report.add(Diagnostic::warning(u.where.file, u.where.line, u.where.column,
                                           "uniform '" + u.name + "' is not active in any pass"));
    for (const auto& t : p.entry.textures)
        if (!active_anywhere(t.sampler))
            report.add(Diagnostic::warning(t.where.file, t.where.line, t.where.column,
                                           "sampler '" + t.sampler + "' is not active in any pass"));

    auto instance = PluginInstance::create(p.plugin, renderer->m_plan.description);
    if (!instance) {
        report.add(instance.error());
        return nullptr;
    }
    renderer->m_instance = std::move(*instance);
    return renderer;
}

// [SECTION] Drawing

namespace {

void apply_pass_state(const PassDescription& d, const glm::dvec4& scene_clear, bool reversed_depth) {
    if (d.clear != TAM_CLEAR_NONE) {
        const auto c = d.clear_color.value_or(std::array<float, 4>{
            static_cast<float>(scene_clear.r), static_cast<float>(scene_clear.g),
            static_cast<float>(scene_clear.b), static_cast<float>(scene_clear.a)});
        glClearColor(c[0], c[1], c[2], c[3]);
        glClearDepth(reversed_depth ? 0.0 : 1.0);  // the far plane
        glDepthMask(GL_TRUE);
        const GLbitfield bits = d.clear == TAM_CLEAR_COLOR   ? GL_COLOR_BUFFER_BIT
                                : d.clear == TAM_CLEAR_DEPTH ? GL_DEPTH_BUFFER_BIT
                                                             : GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT;
        glClear(bits);
    }
    if (d.depth == TAM_DEPTH_OFF) {
        glDisable(GL_DEPTH_TEST);
    } else {
        glEnable(GL_DEPTH_TEST);
        // "Nearer" is greater depth when depth is reversed.
        if (reversed_depth) glDepthFunc(d.depth == TAM_DEPTH_LESS_WRITE ? GL_GREATER : GL_GEQUAL);
        else glDepthFunc(d.depth == TAM_DEPTH_LESS_WRITE ? GL_LESS : GL_LEQUAL);
        glDepthMask(d.depth == TAM_DEPTH_TEST_ONLY ? GL_FALSE : GL_TRUE);
    }
    if (d.cull == TAM_CULL_NONE) {
        glDisable(GL_CULL_FACE);
    } else {
        glEnable(GL_CULL_FACE);
        glCullFace(d.cull == TAM_CULL_FRONT ? GL_FRONT : GL_BACK);
    }
    if (d.blend == TAM_BLEND_OPAQUE) {
        glDisable(GL_BLEND);
    } else {
        glEnable(GL_BLEND);
        if (d.blend == TAM_BLEND_ALPHA) glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        else if (d.blend == TAM_BLEND_ADDITIVE) glBlendFunc(GL_ONE, GL_ONE);
        else glBlendFunc(GL_DST_COLOR, GL_ZERO);
    }
}

// GL's projection maps eye depth to z/w in [−1, 1]. For the GPU the host uses [0, 1] depth
// (glClipControl), and with `depth = "reversed"` reverses it: near → 1, far → 0. With a float
// depth buffer that spends its exponent range where perspective compresses depth, so precision
// stays nearly uniform from 1e-4 to 1e6. The remap is applied in double, before the one
// conversion.
void to_gpu_depth(FrameMatrices& m, bool reversed) {
    glm::dmat4 remap(1.0);
    remap[2][2] = reversed ? -0.5 : 0.5;  // z' = ∓½ z + ½ w
    remap[3][2] = 0.5;
    m.projection = remap * m.projection;
    m.view_projection = remap * m.view_projection;
    m.model_view_projection = remap * m.model_view_projection;
}

void load_legacy_state(const FrameMatrices& m, const LightDesc& light, const MaterialDesc& material,
                       bool lighting) {
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixd(glm::value_ptr(m.projection));
    glMatrixMode(GL_MODELVIEW);
    if (lighting) {
        // GL transforms the light position by the modelview current at the call: the view
        // alone, so the world-space position lands in eye space as gl_LightSource expects.
        glLoadMatrixd(glm::value_ptr(m.view));
        const auto rgba = [](const glm::dvec3& c) {
            return std::array<float, 4>{static_cast<float>(c.r), static_cast<float>(c.g),
                                        static_cast<float>(c.b), 1.0f};
        };
        const auto position = rgba(light.position);
        glLightfv(GL_LIGHT0, GL_POSITION, position.data());
        glLightfv(GL_LIGHT0, GL_AMBIENT, rgba(light.ambient).data());
        glLightfv(GL_LIGHT0, GL_DIFFUSE, rgba(light.diffuse).data());
        glLightfv(GL_LIGHT0, GL_SPECULAR, rgba(light.specular).data());
        glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, rgba(material.ambient).data());
        glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, rgba(material.diffuse).data());
        glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, rgba(material.specular).data());
        glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, static_cast<float>(material.shininess));
    }
    glLoadMatrixd(glm::value_ptr(m.model_view));
}

}  // namespace

void TechniqueRenderer::draw_pass(Pass& pass, const FrameMatrices& matrices, const FrameInfo& frame,
                                  int width, int height) {
    apply_pass_state(pass.desc, m_workspace->scene.clear_color, m_workspace->scene.camera.reversed_depth);
    if (pass.legacy_matrices)
        load_legacy_state(matrices, m_workspace->scene.light, m_plan.entry.material, pass.legacy_lighting);
    const SemanticContext context{m_workspace->scene.camera.reversed_depth, matrices, frame, width, height,
                                  m_workspace->scene.light, m_plan.entry.material};
    for (auto& slot : pass.uniforms) {
        std::array<float, 16> value = slot.value;
        if (slot.source == UniformSlot::Source::semantic) {
            semantic_value(slot.semantic, context, value);
            if (slot.semantic == TAM_SEMANTIC_TIME && slot.period > 0.0)
                value[0] = static_cast<float>(reduce_periodic(frame.time, slot.period));
        } else if (slot.plugin_driven) {
            const auto& set = m_instance->values();
            if (auto it = set.find(slot.name); it != set.end())
                std::copy(it->second.begin(), it->second.end(), value.begin());
        }
        if (slot.uploaded && value == slot.last) continue;
        upload(pass.program.name(), slot, value);
        slot.last = value;
        slot.uploaded = true;
        ++m_uniform_uploads;
    }
    for (const auto& sampler : pass.samplers)
        glBindTextureUnit(static_cast<GLuint>(sampler.unit), sampler.texture);
    glUseProgram(pass.program.name());
    pass.geometry->draw(pass.vao);
}

Status TechniqueRenderer::render(const FrameInfo& frame, const FrameTarget& target) {
    if (m_instance->has_update()) {
        tam_frame f{};
        f.struct_size = sizeof(tam_frame);
        f.index = frame.index;
        f.time = frame.time;
        f.time_delta = frame.time_delta;
        f.width = static_cast<uint32_t>(target.width());
        f.height = static_cast<uint32_t>(target.height());
        if (auto status = m_instance->update(f); !status) return status;
    }
    const double aspect = static_cast<double>(target.width()) / target.height();
    const bool reversed = m_workspace->scene.camera.reversed_depth;
    FrameMatrices matrices = compute_frame_matrices(m_workspace->scene, frame.time, aspect);
    to_gpu_depth(matrices, reversed);
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);

    for (auto& pass_ptr : m_passes) {
        Pass& pass = *pass_ptr;
        if (!pass.target) {
            target.bind();
            draw_pass(pass, matrices, frame, target.width(), target.height());
            continue;
        }
        RenderTarget& rt = *pass.target;
        glViewport(0, 0, rt.width, rt.height);
        glEnable(GL_FRAMEBUFFER_SRGB);
        if (rt.desc.kind == TAM_TARGET_CUBE) {
            // The surroundings as seen from the object's centre, one face at a time.
            FrameMatrices face = matrices;
            const glm::dvec3 center(matrices.model[3]);
            CameraDesc cube_camera;
            cube_camera.fov_y_degrees = 90.0;
            cube_camera.near_plane = m_workspace->scene.camera.near_plane;
            cube_camera.far_plane = m_workspace->scene.camera.far_plane;
            const glm::dmat4 face_projection = projection_matrix(cube_camera, 1.0);
            face.camera_position = center;
            for (int f = 0; f < 6; ++f) {
                glBindFramebuffer(GL_FRAMEBUFFER, rt.framebuffers[static_cast<std::size_t>(f)].name());
                face.view = cube_face_view(f, center);
                face.projection = face_projection;
                face.model_view = face.view * face.model;
                face.view_projection = face.projection * face.view;
                face.model_view_projection = face.view_projection * face.model;
                face.normal = normal_matrix(face.model_view);
                to_gpu_depth(face, reversed);
                draw_pass(pass, face, frame, rt.width, rt.height);
            }
        } else {
            glBindFramebuffer(GL_FRAMEBUFFER, rt.framebuffers[0].name());
            draw_pass(pass, matrices, frame, rt.width, rt.height);
        }
        glGenerateTextureMipmap(rt.color.name());
    }
    glUseProgram(0);
    glClipControl(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);  // leave GL's default for others
    if (const GLenum error = glGetError(); error != GL_NO_ERROR) {
        char code[16];
        std::snprintf(code, sizeof code, "0x%04X", error);
        return Diagnostic::error("technique '" + name() + "': OpenGL error " + code);
    }
    return ok_status();
}

// The window's view of the slots: read and written between frames on the render thread.
std::vector<TechniqueRenderer::UniformState> TechniqueRenderer::uniform_states() const {
    std::vector<UniformState> states;
    for (const auto& pass : m_passes)
        for (const auto& slot : pass->uniforms) {
            if (std::any_of(states.begin(), states.end(), [&](const UniformState& s) { return s.name == slot.name; }))
                continue;
            UniformState state{slot.name, static_cast<unsigned>(slot.gl_type), slot.count, TAM_SEMANTIC_NONE,
                               slot.plugin_driven, {}};
            if (slot.source == UniformSlot::Source::semantic) {
                state.semantic = slot.semantic;
                for (unsigned k = 0; k < 16; ++k) state.value[k] = slot.last[k];
            } else {
                state.value = slot.exact;
            }
            states.push_back(std::move(state));
        }
    return states;
}

bool TechniqueRenderer::set_uniform_value(const std::string& name, const std::vector<double>& values) {
    bool found = false;
    for (auto& pass : m_passes)
        for (auto& slot : pass->uniforms) {
            if (slot.name != name || slot.source != UniformSlot::Source::value || values.size() != slot.count) continue;
            for (unsigned k = 0; k < slot.count; ++k) {
                slot.exact[k] = values[k];
                slot.value[k] = static_cast<float>(slot.period > 0.0 ? reduce_periodic(values[k], slot.period) : values[k]);
            }
            found = true;
        }
    return found;
}

std::vector<TechniqueRenderer::TextureView> TechniqueRenderer::texture_views() const {
    std::vector<TextureView> views;
    for (const auto& pass : m_passes)
        for (const auto& sampler : pass->samplers)
            if (std::none_of(views.begin(), views.end(), [&](const TextureView& v) { return v.name == sampler.name; }))
                views.push_back({sampler.name, sampler.texture, false});
    for (const auto& target : m_targets) views.push_back({target->desc.name, target->color.name(), true});
    return views;
}

}  // namespace tamarin

// [SECTION] Types and GL mapping
// [SECTION] Binding: a source for every active uniform and sampler
// [SECTION] Drawing
#include "render/technique_renderer.h"

#include <cmath>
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
    std::array<float, 16> last{};
    bool uploaded = false;
};

struct TechniqueRenderer::SamplerSlot {
    std::string name;
    GLint location = -1;
    GLuint texture = 0;
    GLint unit = 0;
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

void semantic_value(tam_semantic semantic, const FrameMatrices& m, const FrameInfo& frame,
                    const FrameTarget& target, std::array<float, 16>& out) {
    out = {};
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
            out[0] = static_cast<float>(target.width());
            out[1] = static_cast<float>(target.height());
            break;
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
    if (declared && declared->semantic != TAM_SEMANTIC_NONE) {
        slot.source = Slot::Source::semantic;
        slot.semantic = declared->semantic;
        return true;
    }
    slot.source = Slot::Source::value;
    if (declared) {
        slot.value = declared->default_value;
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
            slot.value[k] = static_cast<float>(v);
        }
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

std::unique_ptr<TechniqueRenderer> TechniqueRenderer::create(TechniquePlan plan,
                                                             const Workspace& workspace,
                                                             const GpuMesh& mesh,
                                                             TextureLibrary& textures,
                                                             Diagnostics& report) {
    std::unique_ptr<TechniqueRenderer> renderer(new TechniqueRenderer());
    renderer->m_workspace = &workspace;
    renderer->m_mesh = &mesh;
    renderer->m_plan = std::move(plan);
    const TechniquePlan& p = renderer->m_plan;
    const bool animated_model = workspace.scene.transform.spin_degrees_per_second != glm::dvec3(0.0);
    bool ok = true;
    GLint next_unit = 0;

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
        pass->vao = mesh.make_vertex_array(pass->reflection, pass_plan.vertex.files[0], report);
        // ftransform() reads gl_ModelViewProjectionMatrix without listing it; compatibility
        // shaders get the fixed-function matrices whenever they read any gl_ state.
        pass->legacy_matrices = pass_plan.vertex.compatibility || pass->reflection.uses_builtin("gl_");
        if (pass->legacy_matrices && animated_model) renderer->m_time_dependent = true;

        for (const auto& active : pass->reflection.uniforms) {
            if (active.is_builtin()) continue;
            if (gl::is_sampler_type(active.type)) {
                const TextureDescription* declared = p.description.find_texture(active.name);
                const TextureBinding* bound = find_texture_binding(p.entry, active.name);
                const bool cube = gl::is_cube_sampler_type(active.type) ||
                                  (declared && declared->kind == TAM_TEXTURE_CUBE);
                if (!bound && !(declared && !declared->default_image.empty())) {
                    report.add(Diagnostic::warning(pass->display, 0, 0,
                                                   "active sampler '" + active.name +
                                                       "' has no texture: bind one in [technique.textures]"));
                    continue;
                }
                if (cube) {
                    const SourceLocation where = bound ? bound->where : p.entry.where;
                    report.add(at(where, "sampler '" + active.name +
                                             "' is a samplerCube; cube-map textures are not "
                                             "supported by this host yet, only 2D images"));
                    ok = false;
                    continue;
                }
                TextureSource source;
                SamplerState sampler;
                if (declared) sampler = {declared->filter, declared->wrap};
                if (bound) {
                    if (bound->file) source.file = *bound->file;
                    source.generator = bound->generator;
                    source.size = bound->generator_size;
                    source.cells = bound->generator_cells;
                    if (bound->filter) sampler.filter = to_tam(*bound->filter);
                    if (bound->wrap) sampler.wrap = to_tam(*bound->wrap);
                } else {
                    source.generator = declared->default_image.substr(std::string("generate:").size());
                }
                auto texture = textures.get(source, sampler);
                if (!texture) {
                    Diagnostic d = texture.error();
                    const SourceLocation where = bound ? bound->where : p.entry.where;
                    report.add(at(where, "texture '" + active.name + "': " + format_diagnostic(d)));
                    ok = false;
                    continue;
                }
                pass->samplers.push_back({active.name, active.location, *texture, next_unit});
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
    const FrameMatrices matrices = compute_frame_matrices(m_workspace->scene, frame.time, aspect);
    const glm::dvec4& clear = m_workspace->scene.clear_color;

    target.bind();
    for (std::size_t i = 0; i < m_passes.size(); ++i) {
        Pass& pass = *m_passes[i];
        const PassDescription& d = pass.desc;
        if (d.clear != TAM_CLEAR_NONE) {
            const auto c = d.clear_color.value_or(std::array<float, 4>{
                static_cast<float>(clear.r), static_cast<float>(clear.g),
                static_cast<float>(clear.b), static_cast<float>(clear.a)});
            glClearColor(c[0], c[1], c[2], c[3]);
            glDepthMask(GL_TRUE);
            const GLbitfield bits =
                (d.clear == TAM_CLEAR_COLOR ? GL_COLOR_BUFFER_BIT
                 : d.clear == TAM_CLEAR_DEPTH ? GL_DEPTH_BUFFER_BIT
                                               : GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            glClear(bits);
        }
        if (d.depth == TAM_DEPTH_OFF) {
            glDisable(GL_DEPTH_TEST);
        } else {
            glEnable(GL_DEPTH_TEST);
            glDepthFunc(d.depth == TAM_DEPTH_LESS_WRITE ? GL_LESS : GL_LEQUAL);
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

        if (pass.legacy_matrices) {
            glMatrixMode(GL_PROJECTION);
            glLoadMatrixd(glm::value_ptr(matrices.projection));
            glMatrixMode(GL_MODELVIEW);
            glLoadMatrixd(glm::value_ptr(matrices.model_view));
        }
        for (auto& slot : pass.uniforms) {
            std::array<float, 16> value = slot.value;
            if (slot.source == UniformSlot::Source::semantic) {
                semantic_value(slot.semantic, matrices, frame, target, value);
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
        m_mesh->draw(pass.vao);
    }
    glUseProgram(0);
    if (const GLenum error = glGetError(); error != GL_NO_ERROR)
        return Diagnostic::error("technique '" + name() + "': OpenGL error 0x" +
                                 [&] { char b[16]; std::snprintf(b, sizeof b, "%04X", error); return std::string(b); }());
    return ok_status();
}

}  // namespace tamarin

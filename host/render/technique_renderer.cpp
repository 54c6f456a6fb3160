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

#include "core/gl_state_names.h"
#include "core/watchdog.h"
#include "gl/info_log.h"
#include "gl/program_builder.h"
#include "plugin/uniform_type.h"
#include "render/semantic_value.h"
#include "render/uniform_upload.h"
#include "scene/frame_matrices.h"
#include "manifest/nearest_word.h"

namespace tamarin {

// [SECTION] Types and GL mapping

// Values stay double up to upload_uniform, which converts each scalar once for its own GL call.
struct TechniqueRenderer::UniformSlot {
    enum class Source { semantic, value };
    std::string name;             // the plan's name: "u_color", "Offset", "Offset[2]", "l.position"
    GLint location = -1;
    tam_uniform_type type = TAM_TYPE_FLOAT;
    GLenum gl_type = GL_FLOAT;    // as reflected, for the window's widgets
    GLsizei elements = 1;         // consecutive array elements from `location`
    Source source = Source::value;
    tam_semantic semantic = TAM_SEMANTIC_NONE;
    std::vector<double> value;    // value uniforms: as the plan resolved it
    bool plugin_driven = false;   // update() may set it
    double period = 0.0;          // > 0: update()'s values and TIME reduced modulo it in double
    std::vector<double> last;
    bool uploaded = false;
};

struct TechniqueRenderer::SamplerSlot {
    std::string name;
    GLint location = -1;
    GLuint texture = 0;
    GLint unit = 0;
    std::shared_ptr<const gl::Texture> keep_alive;  // library textures; targets are owned here
    bool cube = false;                               // a samplerCube's
};

// A plugin's offscreen target: a colour texture (2D, or a cube with six faces) with mipmaps
// regenerated after each write, and a depth buffer.
struct TechniqueRenderer::RenderTarget {
    RenderTargetDescription desc;
    int width = 0, height = 0;
    std::vector<gl::Texture> colors;            // one per colour attachment
    gl::Renderbuffer depth;                     // empty when the target has none
    std::vector<gl::Framebuffer> framebuffers;  // one per face
};

struct TechniqueRenderer::Pass {
    PassDescription desc;
    std::string display;  // fragment shader path, for messages
    std::string vertex_display;  // vertex shader path, for messages about what it declares
    gl::Program program;
    gl::ProgramReflection reflection;
    gl::VertexArray vao;
    std::vector<UniformSlot> uniforms;
    std::vector<SamplerSlot> samplers;
    bool legacy_matrices = false;  // reads gl_ModelViewMatrix & co. (or calls ftransform)
    bool legacy_lighting = false;  // reads gl_LightSource / gl_FrontMaterial
    RenderTarget* target = nullptr;  // null = the frame
    int index = 0;                   // in the technique's pass order: the pass_index semantic
    const GpuMesh* geometry = nullptr;
    std::unique_ptr<GpuMesh> own_mesh;  // geometry of its own (a built-in kind, a model)
};

namespace {

Diagnostic at(const SourceLocation& where, std::string message) {
    return Diagnostic::error(where.file, where.line, where.column, std::move(message));
}

// [SECTION] Binding: a source for every active uniform and sampler

// Whether a plugin's declaration fits the reflected type: the same type, or (as plugins built
// before bool types existed declared them) an int for a bool of as many components.
bool declared_type_fits(tam_uniform_type declared, tam_uniform_type reflected) {
    if (declared == reflected) return true;
    const UniformTypeInfo* d = uniform_type_info(declared);
    const UniformTypeInfo* r = uniform_type_info(reflected);
    return d && r && d->scalar == ScalarKind::int32 && r->scalar == ScalarKind::boolean && d->rows == r->rows;
}

// Gives the active uniform its sources: a semantic, or the plan's value for the whole array (or
// the uniform), then the plan's values for single elements ("Offset[2]"). Returns false (with an
// error in `report`) for a wrong binding. A uniform nothing sets gets no slot: it is never
// uploaded, so it keeps the initializer its declaration gives it.
bool bind_uniform(const gl::ActiveUniform& active, GLuint program, const TechniquePlan& plan,
                  std::vector<TechniqueRenderer::UniformSlot>& slots, Diagnostics& report,
                  const std::string& program_file) {
    using Slot = TechniqueRenderer::UniformSlot;
    const auto accepted = uniform_type_of(active.type);
    const std::string type_name = gl::glsl_type_name(active.type);
    if (!accepted) {
        report.add(Diagnostic::warning(program_file, 0, 0,
                                       "active uniform '" + active.name + "' has type " + type_name +
                                           ", which the host cannot supply"));
        return true;
    }
    const unsigned array_size = active.array_size > 1 ? static_cast<unsigned>(active.array_size) : 0u;
    const std::string where_type = "in " + program_file;
    Slot slot;
    slot.name = active.name;
    slot.location = active.location;
    slot.type = *accepted;
    slot.gl_type = active.type;
    slot.elements = std::max<GLint>(active.array_size, 1);

    const UniformDescription* declared = plan.description.find_uniform(active.name);
    if (const PlannedSemantic* planned = plan.find_semantic(active.name)) {
        const tam_semantic semantic = planned->semantic;
        if (!semantic_accepts(semantic, *accepted, array_size)) {
            const std::string message = "semantic '" + planned->written + "' cannot feed uniform '" + active.name +
                                        "', a " + uniform_type_text(*accepted, array_size) + " in " + program_file +
                                        "; it feeds " + semantic_type_rule(semantic);
            if (!planned->where.file.empty() || !plan.plugin) report.add(at(planned->where, message));
            else report.add(Diagnostic::error(plan.source_file(), 0, 0,
                                              "plugin '" + plan.plugin->name() + "': " + message));
            return false;
        }
        slot.source = Slot::Source::semantic;
        slot.semantic = semantic;
        if (declared) slot.period = declared->period;
        slots.push_back(std::move(slot));
        return true;
    }
    if (declared && !declared_type_fits(declared->type, *accepted)) {
        report.add(Diagnostic::error(plan.source_file(), 0, 0,
                                     "plugin '" + plan.plugin->name() + "': uniform '" + active.name +
                                         "' is declared " + uniform_type_text(declared->type, declared->array_length) +
                                         " but " + program_file + " declares it " +
                                         uniform_type_text(*accepted, array_size)));
        return false;
    }
    // The compiler may report fewer elements than the declaration has (those up to the last
    // one used); a declaration or a workspace value for the whole array is then cut to them.
    if (declared && array_size > declared->array_length) {
        report.add(Diagnostic::error(plan.source_file(), 0, 0,
                                     "plugin '" + plan.plugin->name() + "': uniform '" + active.name +
                                         "' is declared " + uniform_type_text(declared->type, declared->array_length) +
                                         " but " + program_file + " declares it " +
                                         uniform_type_text(*accepted, array_size)));
        return false;
    }
    const unsigned components = component_count(*accepted);
    bool has_source = false;
    if (const PlannedValue* value = plan.find_value(active.name)) {
        if (!declared && value->setting) {
            const std::size_t given = value->values.size();
            unsigned length = array_size;
            if (array_size > 0 && given % components == 0 && given / components > array_size)
                length = static_cast<unsigned>(given / components);
            if (auto e = value_shape_error(active.name, value->values, value->setting->shape, *accepted, length,
                                           where_type)) {
                report.add(at(value->setting->where, *e));
                return false;
            }
        }
        slot.source = Slot::Source::value;
        slot.value.assign(value->values.begin(),
                          value->values.begin() + static_cast<std::ptrdiff_t>(std::size_t{components} *
                                                                              static_cast<std::size_t>(slot.elements)));
        slot.period = value->period;
        slot.plugin_driven = declared && plan.plugin->has_update();
        slots.push_back(std::move(slot));
        has_source = true;
    }
    // Single elements the workspace sets on their own (after the whole array, so they win).
    for (unsigned i = 0; array_size > 0 && i < array_size; ++i) {
        const std::string element = active.name + "[" + std::to_string(i) + "]";
        const PlannedValue* value = plan.find_value(element);
        if (!value || !value->setting || declared) continue;  // a declared array's elements are in its value
        if (auto e = value_shape_error(element, value->values, value->setting->shape, *accepted, 0, where_type)) {
            report.add(at(value->setting->where, *e));
            return false;
        }
        Slot element_slot;
        element_slot.name = element;
        element_slot.location = glGetUniformLocation(program, element.c_str());
        element_slot.type = *accepted;
        element_slot.gl_type = active.type;
        element_slot.value = value->values;
        slots.push_back(std::move(element_slot));
        has_source = true;
    }
    if (!has_source)
        report.add(Diagnostic::warning(program_file, 0, 0,
                                       "active uniform '" + active.name +
                                           "' has no source: neither the plugin nor the workspace "
                                           "gives it a value or a semantic; it keeps its initializer "
                                           "from the shader (zero without one)"));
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

// In legacy colour an 8-bit target stores the values as written, like the frame.
GLenum target_format(tam_target_format format, ColorMode color) {
    switch (format) {
        case TAM_FORMAT_RGBA8_SRGB: return color == ColorMode::legacy ? GL_RGBA8 : GL_SRGB8_ALPHA8;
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


using RenderTarget = TechniqueRenderer::RenderTarget;
using Pass = TechniqueRenderer::Pass;

// A render target as the plan describes it: its colour attachments (2D or cube, mip-mapped or
// not), its depth, and one framebuffer per face.
std::unique_ptr<RenderTarget> make_render_target(const RenderTargetDescription& desc, ColorMode mode,
                                                 int frame_width, int frame_height) {
    auto target = std::make_unique<RenderTarget>();
    target->desc = desc;
    std::tie(target->width, target->height) = desc.size_for(frame_width, frame_height);
    const bool cube = desc.kind == TAM_TARGET_CUBE;
    const int levels = desc.mipmapped
                           ? std::bit_width(static_cast<unsigned>(std::max(target->width, target->height)))
                           : 1;
    for (uint32_t a = 0; a < desc.color_attachments; ++a) {
        gl::Texture color = gl::Texture::create(cube ? GL_TEXTURE_CUBE_MAP : GL_TEXTURE_2D);
        glTextureStorage2D(color.name(), levels, target_format(desc.format, mode), target->width, target->height);
        glTextureParameteri(color.name(), GL_TEXTURE_MIN_FILTER, desc.mipmapped ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
        glTextureParameteri(color.name(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
            glTextureParameteri(color.name(), wrap, GL_CLAMP_TO_EDGE);
        target->colors.push_back(std::move(color));
    }
    if (desc.depth) {
        target->depth = gl::Renderbuffer::create();
        glNamedRenderbufferStorage(target->depth.name(), GL_DEPTH_COMPONENT32F, target->width, target->height);
    }
    std::vector<GLenum> draw_buffers;
    for (uint32_t a = 0; a < desc.color_attachments; ++a) draw_buffers.push_back(GL_COLOR_ATTACHMENT0 + a);
    for (int face = 0; face < (cube ? 6 : 1); ++face) {
        gl::Framebuffer fbo = gl::Framebuffer::create();
        for (uint32_t a = 0; a < desc.color_attachments; ++a) {
            const GLuint color = target->colors[a].name();
            if (cube) glNamedFramebufferTextureLayer(fbo.name(), GL_COLOR_ATTACHMENT0 + a, color, 0, face);
            else glNamedFramebufferTexture(fbo.name(), GL_COLOR_ATTACHMENT0 + a, color, 0);
        }
        glNamedFramebufferDrawBuffers(fbo.name(), static_cast<GLsizei>(draw_buffers.size()), draw_buffers.data());
        if (desc.depth)
            glNamedFramebufferRenderbuffer(fbo.name(), GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, target->depth.name());
        target->framebuffers.push_back(std::move(fbo));
    }
    return target;
}

// Binds one element of an active sampler to the source the plan chose for it, a render
// target's attachment or an image from the library, on texture unit `unit`. False, with the
// reason in `report`, when the plan has none (never left unbound: the unit would show whatever
// another sampler put there) or the source does not fit what the program declares.
bool bind_sampler(const gl::ActiveUniform& active, const std::string& sampler_name, GLint location, GLint unit,
                  const TechniquePlan& plan, const PassPlan& pass_plan, Pass& pass,
                  const std::vector<std::unique_ptr<RenderTarget>>& targets, TextureLibrary& textures,
                  Diagnostics& report) {
    const bool cube_sampler = gl::is_cube_sampler_type(active.type);
    const SamplerSource* planned = pass_plan.sampler(sampler_name);
    if (!planned) {
        report.add(at(pass_plan.where.file.empty() ? plan.entry.where : pass_plan.where,
                      "sampler '" + sampler_name + "' of pass '" + pass.desc.name + "' (" + pass.display +
                          ") has no texture: no image or render target feeds it; bind one in [technique.textures], "
                          "or samplers = { " + sampler_name + " = \"target\" } in the pass"));
        return false;
    }
    const SourceLocation where = !planned->where.file.empty() ? planned->where : plan.entry.where;
    GLuint texture = 0;
    std::shared_ptr<const gl::Texture> keep_alive;
    if (planned->kind == SamplerSource::Kind::target) {
        const RenderTarget* target = nullptr;
        for (const auto& t : targets)
            if (t->desc.name == planned->target) target = t.get();
        if (target == pass.target) {
            report.add(at(where, "pass '" + pass.desc.name + "' samples render target '" + target->desc.name +
                                     "' (sampler '" + sampler_name + "' in " + pass.display + ") while drawing into it"));
            return false;
        }
        if ((target->desc.kind == TAM_TARGET_CUBE) != cube_sampler) {
            report.add(at(where, "sampler '" + sampler_name + "' of pass '" + pass.desc.name + "' is a " +
                                     gl::glsl_type_name(active.type) + " in " + pass.display + " but render target '" +
                                     target->desc.name + "' is " + (cube_sampler ? "2D" : "a cube")));
            return false;
        }
        texture = target->colors[planned->attachment].name();
    } else {
        const TextureSource& source = planned->image;
        if (source.is_cube() != cube_sampler) {
            report.add(at(where, "sampler '" + sampler_name + "' is a " + gl::glsl_type_name(active.type) + " in " +
                                     pass.display + " but " + source.describe() + " is " +
                                     (source.is_cube() ? "a cube map" : "a 2D image") +
                                     (cube_sampler ? "; bind { cube = [six faces] }, { cross = \"…\" }, "
                                                     "{ equirect = \"…\" } or { generate = \"environment\", "
                                                     "layout = \"cube\" }"
                                                   : "")));
            return false;
        }
        auto bound = textures.get(source, planned->state);
        if (!bound) {
            report.add(at(where, "texture '" + sampler_name + "': " + format_diagnostic(bound.error())));
            return false;
        }
        texture = bound->name();
        keep_alive = bound->texture;
    }
    pass.samplers.push_back({sampler_name, location, texture, unit, keep_alive, cube_sampler});
    glProgramUniform1i(pass.program.name(), location, unit);
    return true;
}

// What the plugin or the manifest declares that no pass's program uses: the plugin and its
// shaders disagree, the shader changed, or a name is mistyped ("did you mean").
void report_unused_declarations(const TechniquePlan& p, const std::vector<std::unique_ptr<Pass>>& passes,
                                Diagnostics& report) {
    const auto active_anywhere = [&](const std::string& name) {
        for (const auto& pass : passes) {
            if (pass->reflection.find_uniform(name)) return true;
            // An element "Offset[2]" of an active array.
            if (const std::size_t open = name.rfind('['); open != std::string::npos && name.back() == ']')
                if (const auto* array = pass->reflection.find_uniform(name.substr(0, open)))
                    if (std::atoi(name.c_str() + open + 1) < array->array_size) return true;
        }
        return false;
    };
    // "did you mean": the nearest name the programs do use, so a typo is named as one.
    const auto nearest_active = [&](const std::string& name) {
        std::vector<std::string> names;
        for (const auto& pass : passes)
            for (const auto& u : pass->reflection.uniforms)
                if (!u.is_builtin()) names.push_back(u.name);
        const std::string hint = nearest_word(name, names);
        return hint.empty() ? std::string() : "; did you mean '" + hint + "'?";
    };
    // With the workspace's own shaders in place of the plugin's, unused declarations are
    // expected (the thesis's GLSL 1.10 reads gl_ state instead), so they are only notes.
    const bool overridden = p.entry.vertex || p.entry.fragment;
    const Severity unused = overridden ? Severity::note : Severity::warning;
    const std::string plugin_file = p.source_file();
    const std::string plugin_name = p.plugin ? p.plugin->name() : "";
    for (const auto& u : p.description.uniforms)
        if (!active_anywhere(u.name))
            report.add({unused, plugin_file, 0, 0,
                        "plugin '" + plugin_name + "': declared uniform '" + u.name +
                            "' is not active in any pass of technique '" + p.entry.name + "'"});
    for (const auto& t : p.description.textures)
        if (!active_anywhere(t.sampler))
            report.add({unused, plugin_file, 0, 0,
                        "plugin '" + plugin_name + "': declared texture '" + t.sampler +
                            "' is not sampled by any pass of technique '" + p.entry.name + "'"});
    for (const auto& u : p.entry.uniforms)
        if (!active_anywhere(u.name))
            report.add(Diagnostic::warning(u.where.file, u.where.line, u.where.column,
                                           "uniform '" + u.name + "' is not active in any pass" +
                                               nearest_active(u.name)));
    for (const auto& s : p.entry.semantics)
        if (!active_anywhere(s.uniform))
            report.add(Diagnostic::warning(s.where.file, s.where.line, s.where.column,
                                           "semantic '" + s.semantic + "' is bound to uniform '" + s.uniform +
                                               "', which is not active in any pass" + nearest_active(s.uniform)));
    for (const auto& t : p.entry.textures)
        if (!active_anywhere(t.sampler))
            report.add(Diagnostic::warning(t.where.file, t.where.line, t.where.column,
                                           "sampler '" + t.sampler + "' is not active in any pass"));
}

}  // namespace

std::unique_ptr<TechniqueRenderer> TechniqueRenderer::create(TechniquePlan plan,
                                                             const Workspace& workspace,
                                                             SharedResources shared,
                                                             Diagnostics& report) {
    const watchdog::Stage stage(watchdog::StageKind::compile, plan.entry.name);
    std::unique_ptr<TechniqueRenderer> renderer(new TechniqueRenderer());
    renderer->m_workspace = &workspace;
    renderer->m_plan = std::move(plan);
    const TechniquePlan& p = renderer->m_plan;
    const bool animated_model = workspace.scene.transform.spin_degrees_per_second != glm::dvec3(0.0);
    bool ok = true;
    GLint next_unit = 0;

    for (const auto& desc : p.description.render_targets)
        renderer->m_targets.push_back(make_render_target(desc, p.color, shared.frame_width, shared.frame_height));
    const auto find_target = [&](const std::string& name) -> RenderTarget* {
        for (auto& t : renderer->m_targets)
            if (t->desc.name == name) return t.get();
        return nullptr;
    };

    for (const auto& pass_plan : p.passes) {
        std::vector<gl::ShaderStage> stages{{GL_VERTEX_SHADER, pass_plan.vertex}};
        for (const auto& s : pass_plan.extra_vertex) stages.push_back({GL_VERTEX_SHADER, s});
        stages.push_back({GL_FRAGMENT_SHADER, pass_plan.fragment});
        for (const auto& s : pass_plan.extra_fragment) stages.push_back({GL_FRAGMENT_SHADER, s});
        auto build = gl::build_program(stages);
        report.append(build.diagnostics);
        if (!build.ok()) {
            ok = false;
            continue;
        }
        auto pass = std::make_unique<Pass>();
        pass->desc = pass_plan.pass;
        pass->display = pass_plan.fragment.files.empty() ? "" : pass_plan.fragment.files[0];
        pass->vertex_display = pass_plan.vertex.files.empty() ? "" : pass_plan.vertex.files[0];
        pass->program = std::move(build.program);
        pass->reflection = gl::reflect_program(pass->program.name());
        pass->target = pass->desc.target.empty() ? nullptr : find_target(pass->desc.target);
        if (pass_plan.mesh) {
            pass->own_mesh = std::make_unique<GpuMesh>(*pass_plan.mesh);
            pass->geometry = pass->own_mesh.get();
        } else {
            pass->geometry = pass->desc.geometry == TAM_GEOMETRY_FULLSCREEN ? &shared.fullscreen : &shared.mesh;
        }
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
        for (const auto& t : p.entry.texture_matrices)
            if (pass->legacy_matrices && t.animated()) renderer->m_time_dependent = true;

        for (const auto& active : pass->reflection.uniforms) {
            if (active.is_builtin()) continue;
            if (gl::is_sampler_type(active.type)) {
                // A sampler array binds each element by its own name ("tex[1]"); element 0 and
                // a plain sampler also by the array's name.
                const GLint elements = std::max<GLint>(active.array_size, 1);
                for (GLint element = 0; element < elements; ++element) {
                    std::string sampler_name = active.name;
                    GLint sampler_location = active.location;
                    if (active.array_size > 1) {
                        const std::string indexed = active.name + "[" + std::to_string(element) + "]";
                        sampler_location = glGetUniformLocation(pass->program.name(), indexed.c_str());
                        const bool by_base = element == 0 && !pass_plan.sampler(indexed);
                        if (!by_base) sampler_name = indexed;
                    }
                    if (bind_sampler(active, sampler_name, sampler_location, next_unit, p, pass_plan, *pass,
                                     renderer->m_targets, shared.textures, report))
                        ++next_unit;
                    else
                        ok = false;
                }
                continue;
            }
            std::vector<UniformSlot> slots;
            // Messages name the file that declares it: the vertex shader's when only it reads it.
            const std::string& declaring = active.in_vertex && !active.in_fragment ? pass->vertex_display
                                                                                   : pass->display;
            if (!bind_uniform(active, pass->program.name(), p, slots, report, declaring)) {
                ok = false;
                continue;
            }
            for (auto& slot : slots) {
                if (slot.source == UniformSlot::Source::semantic &&
                    (semantic_depends_on_time(slot.semantic) ||
                     (animated_model && semantic_depends_on_model(slot.semantic))))
                    renderer->m_time_dependent = true;
                if (slot.plugin_driven) renderer->m_time_dependent = true;
                pass->uniforms.push_back(std::move(slot));
            }
        }
        pass->index = static_cast<int>(renderer->m_passes.size());
        renderer->m_passes.push_back(std::move(pass));
    }
    if (!ok) return nullptr;

    report_unused_declarations(p, renderer->m_passes, report);

    if (p.plugin) {
        auto instance = PluginInstance::create(p.plugin, renderer->m_plan.description);
        if (!instance) {
            report.add(instance.error());
            return nullptr;
        }
        renderer->m_instance = std::move(*instance);
    }
    return renderer;
}

// [SECTION] Drawing

namespace {

// core/gl_state_names.h spells GL's numbers without a GL header; each is GL's own constant.
#define TAMARIN_CHECK_GL_NUMBER(tam, name, gl, gl_name) static_assert((gl) == GL_##gl_name, name);
TAMARIN_BLEND_FACTORS(TAMARIN_CHECK_GL_NUMBER)
TAMARIN_BLEND_OPS(TAMARIN_CHECK_GL_NUMBER)
TAMARIN_COMPARES(TAMARIN_CHECK_GL_NUMBER)
#undef TAMARIN_CHECK_GL_NUMBER

GLenum gl_factor(tam_blend_factor f) { return gl_state_row(k_blend_factor_names, f).gl; }

GLenum gl_blend_op(tam_blend_op op) { return gl_state_row(k_blend_op_names, op).gl; }

// "Nearer" is greater depth when depth is reversed, so the comparison mirrors.
GLenum gl_compare(tam_compare c, bool reversed) {
    if (reversed) {
        switch (c) {
            case TAM_COMPARE_LEQUAL: c = TAM_COMPARE_GEQUAL; break;
            case TAM_COMPARE_GREATER: c = TAM_COMPARE_LESS; break;
            case TAM_COMPARE_GEQUAL: c = TAM_COMPARE_LEQUAL; break;
            case TAM_COMPARE_NEVER: case TAM_COMPARE_EQUAL: case TAM_COMPARE_NOTEQUAL: case TAM_COMPARE_ALWAYS: break;
            default: c = TAM_COMPARE_GREATER; break;  // less, and the default (less)
        }
    }
    return gl_state_row(k_compare_names, c).gl;
}

// Every state a pass names is set for each pass, so no pass inherits another's.
void apply_pass_state(const PassDescription& d, const glm::dvec4& scene_clear, bool reversed_depth,
                      ColorMode color, int width, int height) {
    // Linear colour encodes to sRGB on write and blends in linear light; legacy stores (and
    // blends) what the shader wrote, the clear colour included.
    if (color == ColorMode::legacy) glDisable(GL_FRAMEBUFFER_SRGB);
    else glEnable(GL_FRAMEBUFFER_SRGB);
    if (d.viewport) glViewport((*d.viewport)[0], (*d.viewport)[1], (*d.viewport)[2], (*d.viewport)[3]);
    else glViewport(0, 0, width, height);
    if (d.clear != TAM_CLEAR_NONE) {
        const auto c = d.clear_color.value_or(std::array<float, 4>{
            static_cast<float>(scene_clear.r), static_cast<float>(scene_clear.g),
            static_cast<float>(scene_clear.b), static_cast<float>(scene_clear.a)});
        glClearColor(c[0], c[1], c[2], c[3]);
        const double depth = d.clear_depth.value_or(1.0);  // the far plane
        glClearDepth(reversed_depth ? 1.0 - depth : depth);
        glDepthMask(GL_TRUE);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        const GLbitfield bits = d.clear == TAM_CLEAR_COLOR   ? GL_COLOR_BUFFER_BIT
                                : d.clear == TAM_CLEAR_DEPTH ? GL_DEPTH_BUFFER_BIT
                                                             : GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT;
        glClear(bits);
    }
    if (!d.depth.test) {
        glDisable(GL_DEPTH_TEST);
    } else {
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(gl_compare(d.depth.func, reversed_depth));
    }
    glDepthMask(d.depth.test && d.depth.write ? GL_TRUE : GL_FALSE);
    if (d.cull == TAM_CULL_NONE) {
        glDisable(GL_CULL_FACE);
    } else {
        glEnable(GL_CULL_FACE);
        glCullFace(d.cull == TAM_CULL_FRONT ? GL_FRONT : GL_BACK);
    }
    glFrontFace(d.front_face == TAM_FRONT_CW ? GL_CW : GL_CCW);
    glPolygonMode(GL_FRONT_AND_BACK, d.polygon == TAM_POLYGON_LINE    ? GL_LINE
                                     : d.polygon == TAM_POLYGON_POINT ? GL_POINT
                                                                      : GL_FILL);
    glLineWidth(d.line_width);
    glPointSize(d.point_size);
    glColorMask(d.color_mask[0], d.color_mask[1], d.color_mask[2], d.color_mask[3]);
    if (!d.blend.enabled) {
        glDisable(GL_BLEND);
    } else {
        glEnable(GL_BLEND);
        glBlendFuncSeparate(gl_factor(d.blend.src), gl_factor(d.blend.dst), gl_factor(d.blend.src_alpha),
                            gl_factor(d.blend.dst_alpha));
        glBlendEquationSeparate(gl_blend_op(d.blend.op), gl_blend_op(d.blend.op_alpha));
    }
}

// GL's defaults for what passes change, so whatever draws next (another technique, the
// window's blit) starts from them.
void restore_default_state() {
    glDisable(GL_BLEND);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glFrontFace(GL_CCW);
    glLineWidth(1.0f);
    glPointSize(1.0f);
    glEnable(GL_FRAMEBUFFER_SRGB);
}

// GL's projection maps eye depth to z/w in [−1, 1], and a plain context keeps it: window depth
// is (z/w + 1) / 2, which shaders with their own clip coordinates, gl_FragCoord.z and
// depth-reading effects rely on. Only `depth = "reversed"` changes it, to [0, 1] depth
// (glClipControl) with near → 1 and far → 0: with a float depth buffer that spends its exponent
// range where perspective compresses depth, so precision stays nearly uniform from 1e-4 to 1e6.
// The remap is applied in double, before the one conversion.
std::string pass_names(const std::vector<std::unique_ptr<TechniqueRenderer::Pass>>& passes) {
    std::string names;
    for (const auto& pass : passes) names += (names.empty() ? "'" : ", '") + pass->desc.name + "'";
    return names;
}

void to_gpu_depth(FrameMatrices& m, bool reversed) {
    if (!reversed) return;
    glm::dmat4 remap(1.0);
    remap[2][2] = -0.5;  // z' = −½ z + ½ w
    remap[3][2] = 0.5;
    m.projection = remap * m.projection;
    m.view_projection = remap * m.view_projection;
    m.model_view_projection = remap * m.model_view_projection;
}

std::array<float, 4> rgba(const glm::dvec3& c, double alpha = 1.0) {
    return {static_cast<float>(c.r), static_cast<float>(c.g), static_cast<float>(c.b), static_cast<float>(alpha)};
}

// The fixed-function state legacy shaders read. Every light and the material are written on
// every draw (not only the declared ones): another technique on the same context may have left
// its own in GL's state.
void load_legacy_state(const FrameMatrices& m, const SceneLights& lights, const glm::dvec3& model_ambient,
                       const MaterialDesc& material, bool lighting,
                       const std::vector<TextureMatrixDesc>& texture_matrices, double time) {
    // gl_TextureMatrix[0..7]: the declared ones, the identity elsewhere (as another technique
    // may have left its own).
    glMatrixMode(GL_TEXTURE);
    for (unsigned unit = 0; unit < 8; ++unit) {
        glActiveTexture(GL_TEXTURE0 + unit);
        glm::dmat4 matrix(1.0);
        for (const auto& desc : texture_matrices)
            if (desc.unit == unit) matrix = texture_matrix(desc, time);
        glLoadMatrixd(glm::value_ptr(matrix));
    }
    glActiveTexture(GL_TEXTURE0);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixd(glm::value_ptr(m.projection));
    glMatrixMode(GL_MODELVIEW);
    if (lighting) {
        // GL transforms a light's position and spot direction by the modelview current at the
        // call: the view for world-space lights, so they land in eye space as gl_LightSource
        // expects; the identity for eye-space ones, which stay where the camera is.
        for (unsigned i = 0; i < lights.size(); ++i) {
            const LightDesc& light = lights[i];
            const GLenum id = GL_LIGHT0 + i;
            glLoadMatrixd(glm::value_ptr(light.space == LightSpace::world ? m.view : glm::dmat4(1.0)));
            const glm::dvec4 p(light.position, light.kind == LightKind::directional ? 0.0 : 1.0);
            const std::array<float, 4> position{static_cast<float>(p.x), static_cast<float>(p.y),
                                                static_cast<float>(p.z), static_cast<float>(p.w)};
            glLightfv(id, GL_POSITION, position.data());
            glLightfv(id, GL_SPOT_DIRECTION, rgba(light.spot_direction).data());
            glLightf(id, GL_SPOT_EXPONENT, static_cast<float>(light.spot_exponent));
            glLightf(id, GL_SPOT_CUTOFF, static_cast<float>(light_spot_cutoff(light)));
            glLightf(id, GL_CONSTANT_ATTENUATION, static_cast<float>(light.attenuation.x));
            glLightf(id, GL_LINEAR_ATTENUATION, static_cast<float>(light.attenuation.y));
            glLightf(id, GL_QUADRATIC_ATTENUATION, static_cast<float>(light.attenuation.z));
            glLightfv(id, GL_AMBIENT, rgba(light.ambient).data());
            glLightfv(id, GL_DIFFUSE, rgba(light.diffuse).data());
            glLightfv(id, GL_SPECULAR, rgba(light.specular).data());
        }
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, rgba(model_ambient).data());
        glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, rgba(material.ambient).data());
        glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, rgba(material.diffuse).data());
        glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, rgba(material.specular).data());
        glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, rgba(glm::dvec3(0.0)).data());
        glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, static_cast<float>(material.shininess));
    }
    glLoadMatrixd(glm::value_ptr(m.model_view));
}

}  // namespace

void TechniqueRenderer::draw_pass(Pass& pass, const FrameMatrices& matrices, const FrameInfo& frame,
                                  int width, int height) {
    apply_pass_state(pass.desc, m_workspace->scene.clear_color, m_workspace->scene.camera.reversed_depth,
                     m_plan.color, width, height);
    const SceneDesc& scene = m_workspace->scene;
    if (pass.legacy_matrices)
        load_legacy_state(matrices, legacy_lights(scene), light_model_ambient(scene),
                          m_plan.entry.material.declared ? m_plan.entry.material : gl_default_material(),
                          pass.legacy_lighting, m_plan.entry.texture_matrices, frame.time);
    const SceneLights lights = semantic_lights(scene);
    const SemanticContext context{scene.camera.reversed_depth,
                                  matrices,
                                  {frame.index, frame.time, frame.time_delta},
                                  width,
                                  height,
                                  pass.index,
                                  lights,
                                  m_plan.entry.material,
                                  scene.time_cycle};
    std::vector<double> value;
    for (auto& slot : pass.uniforms) {
        if (slot.source == UniformSlot::Source::semantic) {
            semantic_value(slot.semantic, context, slot.type, static_cast<unsigned>(slot.elements), value);
            if (slot.semantic == TAM_SEMANTIC_TIME && slot.period > 0.0)
                value[0] = reduce_periodic(frame.time, slot.period);
        } else {
            value = slot.value;
            if (slot.plugin_driven) {
                const auto& set = m_instance->values();
                if (auto it = set.find(slot.name); it != set.end()) {
                    std::copy_n(it->second.begin(), std::min(value.size(), it->second.size()), value.begin());
                    if (slot.period > 0.0)
                        for (double& v : value) v = reduce_periodic(v, slot.period);
                }
            }
        }
        if (slot.uploaded && value == slot.last) continue;
        upload_uniform(pass.program.name(), slot.location, slot.type, slot.elements, value.data());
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
    const watchdog::Stage stage(watchdog::StageKind::frame, name(), frame.index);
    if (m_instance && m_instance->has_update()) {
        tam_frame f{};
        f.struct_size = sizeof(tam_frame);
        f.index = frame.index;
        f.time = frame.time;
        f.time_delta = frame.time_delta;
        f.width = static_cast<uint32_t>(target.width());
        f.height = static_cast<uint32_t>(target.height());
        if (auto status = m_instance->update(f); !status) return status;
    }
    const bool reversed = m_workspace->scene.camera.reversed_depth;
    FrameMatrices matrices = compute_frame_matrices(m_workspace->scene, frame.time, target.width(), target.height());
    to_gpu_depth(matrices, reversed);
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    glClipControl(GL_LOWER_LEFT, reversed ? GL_ZERO_TO_ONE : GL_NEGATIVE_ONE_TO_ONE);

    for (auto& pass_ptr : m_passes) {
        Pass& pass = *pass_ptr;
        if (!pass.target) {
            target.bind();
            draw_pass(pass, matrices, frame, target.width(), target.height());
            continue;
        }
        RenderTarget& rt = *pass.target;
        if (rt.desc.kind == TAM_TARGET_CUBE) {
            // The surroundings as seen from the object's centre, one face at a time.
            FrameMatrices face = matrices;
            const glm::dvec3 center(matrices.model[3]);
            CameraDesc cube_camera;
            cube_camera.fov_y_degrees = 90.0;
            cube_camera.near_plane = m_workspace->scene.camera.near_plane;
            cube_camera.far_plane = m_workspace->scene.camera.far_plane;
            const glm::dmat4 face_projection = projection_matrix(cube_camera, 1.0, 1.0);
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
        if (rt.desc.mipmapped)
            for (const auto& color : rt.colors) glGenerateTextureMipmap(color.name());
    }
    glUseProgram(0);
    restore_default_state();
    glClipControl(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);  // leave GL's default for others
    if (const GLenum error = glGetError(); error != GL_NO_ERROR)
        return Diagnostic::error("technique '" + name() + "': OpenGL reported " + gl::error_name(error) +
                                 " after drawing its passes (" + pass_names(m_passes) + ")");
    return ok_status();
}

// The window's view of the slots: read and written between frames on the render thread.
std::vector<TechniqueRenderer::UniformState> TechniqueRenderer::uniform_states() const {
    std::vector<UniformState> states;
    for (const auto& pass : m_passes)
        for (const auto& slot : pass->uniforms) {
            if (std::any_of(states.begin(), states.end(), [&](const UniformState& s) { return s.name == slot.name; }))
                continue;
            const unsigned components = component_count(slot.type);
            UniformState state{slot.name, static_cast<unsigned>(slot.gl_type), components, TAM_SEMANTIC_NONE,
                               slot.plugin_driven, static_cast<unsigned>(slot.elements), {}};
            const std::vector<double>& shown = slot.source == UniformSlot::Source::semantic ? slot.last : slot.value;
            if (slot.source == UniformSlot::Source::semantic) state.semantic = slot.semantic;
            // Every element, padded with zeros where a semantic has not been uploaded yet.
            state.value.assign(std::size_t{components} * state.elements, 0.0);
            std::copy_n(shown.begin(), std::min(shown.size(), state.value.size()), state.value.begin());
            states.push_back(std::move(state));
        }
    return states;
}

bool TechniqueRenderer::set_uniform_value(const std::string& name, const std::vector<double>& values) {
    bool found = false;
    for (auto& pass : m_passes)
        for (auto& slot : pass->uniforms) {
            if (slot.name != name || slot.source != UniformSlot::Source::value) continue;
            const std::size_t components = component_count(slot.type);
            if (values.empty() || values.size() % components != 0 || values.size() > slot.value.size()) continue;
            // In double, reduced as the plan reduces the manifest's value: upload_uniform converts once.
            for (std::size_t k = 0; k < values.size(); ++k)
                slot.value[k] = slot.period > 0.0 ? reduce_periodic(values[k], slot.period) : values[k];
            found = true;
        }
    return found;
}

std::vector<TechniqueRenderer::TextureView> TechniqueRenderer::texture_views() const {
    std::vector<TextureView> views;
    for (const auto& pass : m_passes)
        for (const auto& sampler : pass->samplers)
            if (std::none_of(views.begin(), views.end(), [&](const TextureView& v) { return v.name == sampler.name; }))
                views.push_back({sampler.name, sampler.texture, false, sampler.cube});
    for (const auto& target : m_targets)
        views.push_back({target->desc.name, target->colors.front().name(), true, target->desc.kind == TAM_TARGET_CUBE});
    return views;
}

}  // namespace tamarin

#include "render/program_stages.h"

namespace tamarin {

namespace {

Diagnostic at(const SourceLocation& where, const std::string& plugin_file, std::string message) {
    if (where.file.empty()) return Diagnostic::error(plugin_file, 0, 0, std::move(message));
    return Diagnostic::error(where.file, where.line, where.column, std::move(message));
}

std::string context_version() {
    const int v = epoxy_gl_version();
    return std::to_string(v / 10) + "." + std::to_string(v % 10);
}

const char* primitive_class(GLenum mode) {
    switch (mode) {
        case GL_POINTS: return "points";
        case GL_LINES: case GL_LINE_STRIP: case GL_LINE_LOOP: return "lines";
        case GL_LINES_ADJACENCY: case GL_LINE_STRIP_ADJACENCY: return "lines_adjacency";
        case GL_TRIANGLES_ADJACENCY: case GL_TRIANGLE_STRIP_ADJACENCY: return "triangles_adjacency";
        default: return "triangles";
    }
}

const char* primitive_class(Primitive p) {
    switch (p) {
        case Primitive::points: return "points";
        case Primitive::lines: case Primitive::line_strip: case Primitive::line_loop: return "lines";
        default: return "triangles";  // quads reach a geometry shader as triangles
    }
}

std::string first_file(const PlannedStage& stage) {
    return stage.sources.empty() || stage.sources.front().files.empty() ? "" : stage.sources.front().files.front();
}

}  // namespace

Status append_pass_stages(const PassStages& stages, const std::string& plugin_file, std::vector<gl::ShaderStage>& out) {
    if (!stages.geometry.empty() && epoxy_gl_version() < 32)
        return at(stages.geometry.where, plugin_file,
                  "geometry_shader: this OpenGL " + context_version() + " context has no geometry stage (OpenGL 3.2 or later)");
    if (stages.tessellated()) {
        if (epoxy_gl_version() < 40 && !epoxy_has_gl_extension("GL_ARB_tessellation_shader"))
            return at(stages.tess_evaluation.where, plugin_file,
                      "tess_evaluation: this OpenGL " + context_version() +
                          " context has no tessellation stages (OpenGL 4.0 or GL_ARB_tessellation_shader)");
        GLint max_vertices = 0;
        glGetIntegerv(GL_MAX_PATCH_VERTICES, &max_vertices);
        if (stages.patch_vertices > max_vertices)
            return at(stages.patch_where, plugin_file,
                      "patch_vertices: " + std::to_string(stages.patch_vertices) + " is more than this context's " +
                          "GL_MAX_PATCH_VERTICES (" + std::to_string(max_vertices) + ")");
    }
    for (const auto& s : stages.tess_control.sources) out.push_back({GL_TESS_CONTROL_SHADER, s});
    for (const auto& s : stages.tess_evaluation.sources) out.push_back({GL_TESS_EVALUATION_SHADER, s});
    for (const auto& s : stages.geometry.sources) out.push_back({GL_GEOMETRY_SHADER, s});
    return ok_status();
}

Status check_geometry_input(GLuint program, const PassStages& stages, Primitive drawn, const std::string& plugin_file) {
    if (stages.geometry.empty()) return ok_status();
    GLint input = GL_TRIANGLES;
    glGetProgramiv(program, GL_GEOMETRY_INPUT_TYPE, &input);
    std::string reaching = primitive_class(drawn);
    std::string from = "the pass draws " + reaching;
    if (stages.tessellated()) {
        GLint mode = GL_TRIANGLES, point_mode = GL_FALSE;
        glGetProgramiv(program, GL_TESS_GEN_MODE, &mode);
        glGetProgramiv(program, GL_TESS_GEN_POINT_MODE, &point_mode);
        reaching = point_mode ? "points" : mode == GL_ISOLINES ? "lines" : "triangles";
        from = "the tessellation evaluation shader makes " + reaching;
    }
    const std::string takes = primitive_class(static_cast<GLenum>(input));
    if (takes == reaching) return ok_status();
    return at(stages.geometry.where, plugin_file,
              "geometry_shader: '" + first_file(stages.geometry) + "' takes " + takes + " (layout(" + takes +
                  ") in) but " + from + ": declare layout(" + reaching + ") in, or draw another geometry");
}

PatchDraw patch_draw(const PassStages& stages) {
    PatchDraw patch;
    if (!stages.tessellated()) return patch;
    patch.vertices = stages.patch_vertices;
    patch.default_levels = stages.tess_control.empty();
    patch.outer = stages.outer;
    patch.inner = stages.inner;
    return patch;
}

void draw_mesh(const GpuMesh& mesh, const gl::VertexArray& vao, const PatchDraw& patch) {
    if (patch.vertices == 0) {
        mesh.draw(vao);
        return;
    }
    glPatchParameteri(GL_PATCH_VERTICES, patch.vertices);
    // Default levels are context state another pass may have changed: set them on every draw.
    if (patch.default_levels) {
        glPatchParameterfv(GL_PATCH_DEFAULT_OUTER_LEVEL, patch.outer.data());
        glPatchParameterfv(GL_PATCH_DEFAULT_INNER_LEVEL, patch.inner.data());
    }
    mesh.draw(vao, GL_PATCHES);
}

std::string declaring_file(const gl::ActiveUniform& active, const PassPlan& pass, const std::string& vertex_display,
                           const std::string& fragment_display) {
    if (active.in_fragment) return fragment_display;
    if (active.in_vertex) return vertex_display;
    const PlannedStage& stage = active.in_geometry        ? pass.stages.geometry
                                : active.in_tess_control ? pass.stages.tess_control
                                                         : pass.stages.tess_evaluation;
    // Of a stage of several files, the one that names it (the first, if none does).
    for (const auto& source : stage.sources)
        if (!source.files.empty() && source.text.find(active.name) != std::string::npos) return source.files.front();
    const std::string file = first_file(stage);
    return file.empty() ? fragment_display : file;
}

}  // namespace tamarin

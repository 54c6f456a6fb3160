// A pass's geometry and tessellation stages on a context: the shaders appended to the
// program's stages once the context is known to run them, the check that the geometry shader
// takes the primitive the pass draws, and the patch state a tessellated draw sets. Internal
// to render/.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/expected.h"
#include "gl/program_builder.h"
#include "gl/program_reflection.h"
#include "plan/pass_plan.h"
#include "render/gpu_mesh.h"

namespace tamarin {

// What a tessellated pass sets before it draws GL_PATCHES.
struct PatchDraw {
    GLint vertices = 0;              // 0 = the pass is not tessellated
    bool default_levels = false;     // no control shader: GL's default levels are the pass's
    std::array<float, 4> outer{};
    std::array<float, 2> inner{};
};

// Appends the pass's geometry, tessellation control and evaluation shaders to `out`. A stage
// the context cannot run (geometry before GL 3.2, tessellation before 4.0 without
// GL_ARB_tessellation_shader) or more patch vertices than GL_MAX_PATCH_VERTICES is an error at
// the manifest line that asked for it (`plugin_file` for a plugin's pass).
Status append_pass_stages(const PassStages& stages, const std::string& plugin_file, std::vector<gl::ShaderStage>& out);

// A linked program's geometry shader must take what reaches it: the mesh's primitive (points,
// lines, triangles) or, tessellated, what the evaluation shader makes. GL would refuse each
// draw with GL_INVALID_OPERATION; this says which file and what it takes.
Status check_geometry_input(GLuint program, const PassStages& stages, Primitive drawn, const std::string& plugin_file);

PatchDraw patch_draw(const PassStages& stages);

// Draws the pass's mesh: as patches of `patch.vertices` when tessellated, else as its primitive.
void draw_mesh(const GpuMesh& mesh, const gl::VertexArray& vao, const PatchDraw& patch);

// The file a message about `active` names: the fragment shader's when it reads it, else the
// vertex shader's, else the geometry or tessellation shader's that does.
std::string declaring_file(const gl::ActiveUniform& active, const PassPlan& pass, const std::string& vertex_display,
                           const std::string& fragment_display);

}  // namespace tamarin

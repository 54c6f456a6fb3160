// How binding gives each pass its sources: every active uniform and sampler of a linked program
// matched to what the plan decided for it, before technique_renderer.cpp draws. Internal to
// render/.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/diagnostic.h"
#include "gl/program_reflection.h"
#include "plan/technique_plan.h"
#include "render/render_target.h"
#include "render/technique_pass.h"
#include "render/texture_library.h"

namespace tamarin {

// Gives the active uniform its sources: a semantic, or the plan's value for the whole array (or
// the uniform), then the plan's values for single elements ("Offset[2]"). The error is a wrong
// binding; `warnings` gets what the host cannot supply or nothing feeds. A uniform nothing sets
// gets no slot: it is never uploaded, so it keeps the initializer its declaration gives it.
Expected<std::vector<UniformSlot>> bind_uniform(const gl::ActiveUniform& active, GLuint program,
                                                const TechniquePlan& plan, Diagnostics& warnings,
                                                const std::string& program_file);

// Binds one element of an active sampler to the source the plan chose for it, a render
// target's attachment or an image from the library, on texture unit `unit`. An error when the
// plan has none (never left unbound: the unit would show whatever another sampler put there)
// or the source does not fit what the program declares.
Expected<SamplerSlot> bind_sampler(const gl::ActiveUniform& active, const std::string& sampler_name,
                                   GLint location, GLint unit, const TechniquePlan& plan,
                                   const PassPlan& pass_plan, const TechniquePass& pass,
                                   const std::vector<std::unique_ptr<RenderTarget>>& targets,
                                   TextureLibrary& textures);

// What the plugin or the manifest declares that no pass's program uses: the plugin and its
// shaders disagree, the shader changed, or a name is mistyped ("did you mean").
// `more`: the programs of compute passes, which use declarations too.
void report_unused_declarations(const TechniquePlan& p, const std::vector<std::unique_ptr<TechniquePass>>& passes,
                                Diagnostics& report, std::vector<const gl::ProgramReflection*> more = {});

}  // namespace tamarin

// What a RenderMonkey (.rfx) or Shader Designer (.gdp) project says, read into plain values and
// nothing decided yet: the readers fill it from XML, the workspace writer turns it into a
// workspace. Every element keeps the line it came from, so the import report can name it.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/diagnostic.h"

namespace tamarin::import {

enum class ProjectFormat { render_monkey, shader_designer };

enum class VariableKind {
    boolean,
    integer,
    scalar,        // RmFloatVariable, Shader Designer float
    vector,        // RmVectorVariable (4 components), Shader Designer vec2–vec4
    color,         // RmColorVariable (RGBA), or a Shader Designer colour widget
    matrix,        // RmMatrixVariable: 16 values in RenderMonkey's order (row-major)
    texture_2d,
    texture_cube,
    texture_3d,
    renderable,    // RmRenderableTexture: a render target
    string,
};

struct Variable {
    std::string name;
    VariableKind kind = VariableKind::scalar;
    std::vector<double> values;     // as written; empty for textures
    std::string semantic;           // VARIABLE_SEMANTIC, e.g. "ViewProjection"; "" = none
    bool artist_editable = false;
    std::optional<double> min, max; // the editor's range, where the file gives one
    bool clamp = false;             // the editor clamps to [min, max]
    bool normalize = false;         // RmVectorVariable NORMALIZE
    std::optional<double> step;     // Shader Designer slider step
    std::string file;               // textures: FILE_NAME as written (Windows separators kept)
    int origin = 0;                 // textures: ORIGIN (0 = upper left)
    // Render targets (RmRenderableTexture):
    uint32_t width = 0, height = 0;
    uint32_t format = 0;            // RenderMonkey's D3DFORMAT-style code
    bool use_viewport_size = false;
    bool mipmaps = false;
    int line = 0;
};

// An RmState (pass render state or texture object state): its number and value, as written
// (RenderMonkey's own numbering, gl_states.h). Floats (line width, LOD bias) are IEEE-754 bits.
struct StateValue {
    std::string name;               // NAME as written, e.g. "GL_CullMode"
    uint32_t state = 0;             // STATE: RenderMonkey's number (or a GL enum)
    uint32_t value = 0;             // VALUE
    int line = 0;
};

struct TextureObject {              // RmTextureObject: one sampler's texture and its states
    std::string sampler;            // NAME: the GLSL sampler it binds
    int unit = 0;                   // STATE_INDEX
    std::string texture;            // RmTextureReference: a texture variable's name
    std::vector<StateValue> states;
    int line = 0;
};

enum class ShaderStage { vertex, fragment };

struct ShaderCode {
    ShaderStage stage = ShaderStage::vertex;
    std::string name;               // RmGLShader NAME
    std::string code;               // the GLSL as written (a CDATA block), or a file's text
    std::filesystem::path file;     // Shader Designer: the file it names (empty for .rfx)
    int line = 0;                   // the code's first line in the project file
};

struct RenderTargetUse {            // RmRenderTarget in a pass
    std::string name;               // the RmRenderableTexture drawn into
    bool to_screen = false;
    bool clear_color = true, clear_depth = true;
    std::array<double, 4> color{0, 0, 0, 0};
    double depth = 1.0;
    int line = 0;
};

struct Pass {
    std::string name;
    int index = 0;                  // PASS_INDEX: passes run in this order
    bool enabled = true;
    std::vector<ShaderCode> shaders;          // none: reuse the previous pass's program
    std::string model;              // RmModelReference
    std::string camera;             // RmCameraReference ("" = the effect's active camera)
    std::optional<RenderTargetUse> target;
    std::string stream_map;         // RmStreamMapReference
    std::vector<StateValue> states; // RmRenderStateBlock
    std::vector<TextureObject> textures;
    std::vector<Variable> variables;          // pass-local variables (shadow the effect's)
    int line = 0;
};

struct StreamChannel {              // RmStreamChannel: one vertex attribute
    std::string name;
    std::string attribute;          // ATTRIBUTE_NAME (1.6 and later): the GLSL attribute it feeds
    int usage = 0;                  // 0 position, 3 normal, 5 texcoord, 6 tangent, 7 binormal, 10 colour
    int usage_index = 0;
    int data_type = 0;
    int data_size = 0;
    int line = 0;
};

struct StreamMap {
    std::string name;
    std::vector<StreamChannel> channels;
    int line = 0;
};

struct Model {                      // RmModelData
    std::string name;
    std::string file;               // as written
    int orientation = 0;            // ORIENTATION
    int line = 0;
};

struct Camera {                     // RmCamera
    std::string name;
    std::array<double, 3> position{0, 0, 0}, look_at{0, 0, -1}, up{0, 1, 0};
    double fov_degrees = 45, near_plane = 0.1, far_plane = 1000;
    int line = 0;
};

// Shader Designer's fixed-function state (BuiltInStates and the processor blocks).
struct FixedLight {
    bool enabled = false;
    std::array<double, 4> position{0, 0, 1, 0};      // eye space; w = 0: directional
    std::array<double, 4> ambient{0, 0, 0, 1}, diffuse{0, 0, 0, 1}, specular{0, 0, 0, 1};
    std::array<double, 3> spot_direction{0, 0, -1};
    double spot_exponent = 0, spot_cutoff = 180;
    double constant_attenuation = 1, linear_attenuation = 0, quadratic_attenuation = 0;
};

struct FixedMaterial {
    std::array<double, 4> ambient{0.2, 0.2, 0.2, 1}, diffuse{0.8, 0.8, 0.8, 1},
        specular{0, 0, 0, 1}, emission{0, 0, 0, 1};
    double shininess = 0;
};

struct FixedFunctionState {
    std::array<double, 4> light_model_ambient{0.2, 0.2, 0.2, 1};
    FixedMaterial front, back;
    std::array<FixedLight, 8> lights{};
    bool cull_face = false;
    uint32_t polygon_mode_front = 0x1B02, polygon_mode_back = 0x1B02;  // GL_FILL
    bool blending = false;
    uint32_t blend_src = 1, blend_dst = 0, blend_equation = 0x8006;     // GL_ONE, GL_ZERO, GL_FUNC_ADD
    bool depth_test = true;
    uint32_t depth_func = 0x0201;                                        // GL_LESS
    bool alpha_test = false;
    uint32_t alpha_func = 0x0207;                                        // GL_ALWAYS
    double alpha_ref = 0;
    std::array<double, 4> clear_color{0, 0, 0, 1};
    std::string background_image;   // BackGroundMode 1: an image behind the model
    double motion_speed = 0;        // MotionData: the model spins when rotation is on
    bool motion_rotation = false;
    int line = 0;
};

// A Shader Designer texture unit.
struct TextureUnit {
    int unit = 0;
    uint32_t target = 0x0DE1;       // GL_TEXTURE_2D or GL_TEXTURE_CUBE_MAP (0x8513)
    std::string file;               // 2D
    std::array<std::string, 6> faces;  // cube: +X −X +Y −Y +Z −Z
    uint32_t min_filter = 0, mag_filter = 0, wrap_s = 0, wrap_t = 0, wrap_r = 0;
    int line = 0;
};

struct Effect {
    std::string name;               // dotted with its groups: "Group.Effect"
    bool opengl = true;             // an RmDirectXEffect is read only to be reported as skipped
    std::string active_camera;
    std::vector<Pass> passes;       // sorted by index
    // Variables and assets visible to the effect, nearest scope first (effect, its groups,
    // the workspace): lookups take the first match, as RenderMonkey resolved names.
    std::vector<Variable> variables;
    std::vector<Model> models;
    std::vector<Camera> cameras;
    std::vector<StreamMap> stream_maps;
    // Shader Designer only:
    std::optional<FixedFunctionState> fixed_function;
    std::vector<TextureUnit> texture_units;
    int line = 0;

    const Variable* find_variable(const Pass* pass, const std::string& wanted) const;
    const Model* find_model(const std::string& wanted) const;
    const Camera* find_camera(const std::string& wanted) const;
    const StreamMap* find_stream_map(const std::string& wanted) const;
};

struct EffectProject {
    ProjectFormat format = ProjectFormat::render_monkey;
    std::filesystem::path file;     // the project file as given
    std::string version;            // XML_VERSION, e.g. "RenderMonkey 1.5"
    std::vector<Effect> effects;    // OpenGL and DirectX, in file order
    Diagnostics notes;              // warnings met while reading (unknown elements, bad numbers)
};

}  // namespace tamarin::import

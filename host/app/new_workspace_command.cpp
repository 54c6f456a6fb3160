// tamarin new NAME [--glsl 450|110]: a workspace that needs no plugin and draws a lit sphere at
// once: workspace.toml (written by write_workspace from a Workspace built here, with comments
// before its sections), a vertex and a fragment shader, and a README, written whole or not at
// all by write_new_folder (core/atomic_file.h), so nothing that exists is touched.
#include <cstdio>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "app/commands.h"
#include "core/atomic_file.h"
#include "manifest/manifest_writer.h"

namespace tamarin {

namespace fs = std::filesystem;

namespace {

constexpr const char* k_vertex_450 = R"(#version 450 core
// The scene's mesh. Tamarin feeds a_position, a_normal and a_texcoord from the mesh by name,
// and each u_ matrix from the [technique.semantics] line of workspace.toml that names it.
in vec3 a_position;
in vec3 a_normal;
in vec2 a_texcoord;

uniform mat4 u_model_view_projection;
uniform mat4 u_model;
uniform mat3 u_model_normal_matrix;

out vec3 v_world;
out vec3 v_normal;
out vec2 v_texcoord;

void main() {
    gl_Position = u_model_view_projection * vec4(a_position, 1.0);
    v_world = (u_model * vec4(a_position, 1.0)).xyz;
    v_normal = u_model_normal_matrix * a_normal;
    v_texcoord = a_texcoord;
}
)";

constexpr const char* k_fragment_450 = R"(#version 450 core
// Blinn-Phong in linear light: the frame is sRGB, so Tamarin encodes what is written here.
// Edit and save: the window (tamarin run) and tamarin watch show the result at once.
in vec3 v_world;
in vec3 v_normal;
in vec2 v_texcoord;

uniform vec3 u_light_position;   // semantics: the scene's light, camera and time
uniform vec3 u_camera_position;
uniform float u_time;
uniform vec3 u_color;            // [technique.uniforms]: the panel edits these, Save writes them
uniform float u_shininess;

out vec4 frag_color;

void main() {
    vec3 n = normalize(v_normal);
    vec3 l = normalize(u_light_position - v_world);
    vec3 v = normalize(u_camera_position - v_world);
    float diffuse = max(dot(n, l), 0.0);
    float specular = diffuse > 0.0 ? pow(max(dot(n, normalize(l + v)), 0.0), u_shininess) : 0.0;
    float bands = 0.85 + 0.15 * sin(40.0 * v_texcoord.y - 2.0 * u_time);  // they move with time
    frag_color = vec4(u_color * bands * (0.08 + 0.92 * diffuse) + vec3(specular), 1.0);
}
)";

constexpr const char* k_vertex_110 = R"(#version 110
// GLSL 1.10, as RenderMonkey-era shaders are written: the fixed-function built-ins
// (gl_Vertex, gl_Normal, gl_ModelViewProjectionMatrix, gl_LightSource[0] ...) carry the scene.
varying vec3 v_normal;
varying vec3 v_eye;

void main() {
    vec4 eye = gl_ModelViewMatrix * gl_Vertex;
    v_eye = eye.xyz;
    v_normal = gl_NormalMatrix * gl_Normal;
    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
)";

constexpr const char* k_fragment_110 = R"(#version 110
// Blinn-Phong in eye space with the scene's light 0. A legacy technique writes display values:
// what the shader writes is the byte stored, as in a plain GL context.
uniform vec3 u_color;       // [technique.uniforms]: the panel edits these, Save writes them
uniform float u_shininess;
varying vec3 v_normal;
varying vec3 v_eye;

void main() {
    vec3 n = normalize(v_normal);
    vec3 l = normalize(gl_LightSource[0].position.xyz - v_eye);
    vec3 v = normalize(-v_eye);
    float diffuse = max(dot(n, l), 0.0);
    float specular = diffuse > 0.0 ? pow(max(dot(n, normalize(l + v)), 0.0), u_shininess) : 0.0;
    gl_FragColor = vec4(u_color * (0.08 + 0.92 * diffuse) + vec3(specular), 1.0);
}
)";

// The workspace as data: the scene Tamarin would pick anyway, one technique of one pass.
Workspace starting_workspace(const fs::path& root, int glsl) {
    Workspace workspace;
    workspace.root = root;
    // The same dark blue-grey on screen: a linear (4.50) technique's frame is sRGB-encoded.
    workspace.scene.clear_color = glsl == 450 ? glm::dvec4{0.004, 0.004, 0.006, 1.0} : glm::dvec4{0.05, 0.05, 0.07, 1.0};
    workspace.scene.camera.eye = {0.0, 0.4, 3.0};
    // Declared, so that gl_LightSource[0] (GLSL 1.10) is this light too, not GL's headlight.
    workspace.scene.lights = {workspace.scene.light};
    workspace.scene.single_light = true;
    TechniqueDesc technique;
    technique.name = "effect";
    technique.uniforms = {{"u_color", {1.0, 0.35, 0.1}, {3}, {}}, {"u_shininess", {48.0}, {}, {}}};
    WidgetSetting colour;
    colour.uniform = "u_color";
    colour.color = true;
    WidgetSetting shininess;
    shininess.uniform = "u_shininess";
    shininess.min = 1.0;
    shininess.max = 128.0;
    technique.widgets = {colour, shininess};
    if (glsl == 450)
        for (const auto& [uniform, semantic] :
             {std::pair{"u_model_view_projection", "model_view_projection"}, {"u_model", "model"},
              {"u_model_normal_matrix", "model_normal_matrix"}, {"u_light_position", "light_position"},
              {"u_camera_position", "camera_position"}, {"u_time", "time"}})
            technique.semantics.push_back({uniform, semantic, {}});
    PassEntry pass;
    pass.name = "main";
    pass.vertex = Located<fs::path>{root / "effect.vert", {}};
    pass.fragment = Located<fs::path>{root / "effect.frag", {}};
    technique.passes.push_back(pass);
    workspace.techniques.push_back(technique);
    return workspace;
}

// A comment above each section a first effect touches.
std::string with_comments(const std::string& text, const std::string& name, int glsl) {
    const std::map<std::string, std::string> before = {
        {"[scene]", "# The scene every technique draws: a built-in mesh (kind = \"torus\", or file = \"model.obj\"),\n"
                    "# the camera and one light. `tamarin help manifest` lists every key of this file."},
        {"[scene.light]", "# gl_LightSource[0] and the light_position semantic: where the light is, its colours."},
        {"[[technique]]", "# One technique, written as data (no plugin): its passes, the values of its uniforms, and\n"
                          "# the host's values (semantics) it reads."},
        {"[technique.uniforms]", "# The shader's own uniforms: the window's panel edits them and Save writes them here."},
        {"[technique.semantics]", "# Uniforms the host computes every frame (README, \"Semantics\")."},
        {"[technique.widgets]", "# How the panel edits a uniform: as a colour, or a slider over a range."},
        {"[[technique.pass]]", "# The shaders: save either file and Tamarin recompiles it; an error names its line."},
    };
    std::string out = "# " + name + ": made by `tamarin new` (GLSL " + (glsl == 450 ? "4.50" : "1.10") + ").\n" +
                      "#   tamarin run " + name + "      a window; saving a shader or this file reloads it\n" +
                      "#   tamarin replay " + name + "   the frame as an image, in out/" + name + "/\n\n";
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string::npos) end = text.size();
        const std::string line = text.substr(start, end - start);
        if (const auto comment = before.find(line); comment != before.end()) out += comment->second + "\n";
        out += line + "\n";
        start = end + 1;
    }
    return out;
}

std::string readme(const std::string& name, int glsl) {
    return "# " + name + "\n\nA Tamarin workspace made by `tamarin new` (GLSL " + (glsl == 450 ? "4.50" : "1.10") +
           "): a lit sphere drawn by `effect.vert` and `effect.frag`.\n\n"
           "    tamarin run " + name + "       # a window; save a shader to see the change\n"
           "    tamarin watch " + name + "     # the same offscreen, frames in out/" + name + "/\n"
           "    tamarin replay " + name + "    # one frame, for a regression test\n\n"
           "`workspace.toml` says what is drawn; `tamarin help manifest` lists every key.\n";
}

}  // namespace

int new_workspace_command(const NewWorkspaceOptions& options) {
    const fs::path dir = options.dir;
    const std::string name = dir.filename().string();
    if (name.empty() || name == "." || name == "..") {
        std::fprintf(stderr, "tamarin: error: new: expected the name of a folder to create, got '%s'\n", dir.c_str());
        return k_exit_error;
    }
    if (options.glsl != 450 && options.glsl != 110) {
        std::fprintf(stderr, "tamarin: error: new: --glsl is 450 (linear colour, core profile) or 110 (the "
                             "fixed-function built-ins, legacy colour), got %d\n", options.glsl);
        return k_exit_error;
    }
    std::error_code ec;
    if (fs::exists(fs::symlink_status(dir, ec))) {
        std::fprintf(stderr, "%s: error: new: it exists; nothing was written (pick a new name)\n", dir.c_str());
        return k_exit_error;
    }
    const fs::path parent = dir.parent_path().empty() ? fs::path(".") : dir.parent_path();
    if (!fs::is_directory(parent, ec)) {
        std::fprintf(stderr, "%s: error: new: the parent folder does not exist\n", parent.c_str());
        return k_exit_error;
    }
    // The manifest's paths are written relative to the root, so the folder it is written in
    // stands for the one it becomes.
    const Workspace workspace = starting_workspace(fs::absolute(dir, ec), options.glsl);
    const std::vector<std::pair<fs::path, std::string>> files = {
        {"workspace.toml", with_comments(write_workspace(workspace), name, options.glsl)},
        {"effect.vert", options.glsl == 450 ? k_vertex_450 : k_vertex_110},
        {"effect.frag", options.glsl == 450 ? k_fragment_450 : k_fragment_110},
        {"README.md", readme(name, options.glsl)},
    };
    if (auto written = write_new_folder(dir, files, "new"); !written) {
        print_diagnostic(written.error());
        return k_exit_error;
    }
    std::printf("wrote %s/: workspace.toml, effect.vert, effect.frag, README.md\n"
                "  tamarin run %s      a window; save a shader to see the change\n"
                "  tamarin replay %s   the frame as an image\n",
                dir.c_str(), dir.c_str(), dir.c_str());
    return k_exit_ok;
}

// The command's row (main.cpp): its flags, bound to the options run_new_workspace() reads.
namespace {
NewWorkspaceOptions g_new_workspace;
}  // namespace

void add_new_workspace_options(CLI::App& command) {
    command.add_option("name", g_new_workspace.dir, "Folder to create; its name is the workspace's")->required();
    command.add_option("--glsl", g_new_workspace.glsl,
                       "450: GLSL 4.50, linear colour (default); 110: GLSL 1.10 with the fixed-function built-ins");
}

int run_new_workspace(const StageReporter&) { return new_workspace_command(g_new_workspace); }

}  // namespace tamarin

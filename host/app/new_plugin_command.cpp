// tamarin new-plugin NAME [DIR]: a complete plugin folder that builds against the installed SDK
// (its own CMake project, or plain cc + pkg-config) and replays as written. The folder is
// made beside DIR under a temporary name and renamed into place, so it appears whole or not
// at all, and nothing that exists is overwritten.
#include <cstdio>
#include <string>
#include <vector>

#include "app/commands.h"
#include "core/atomic_file.h"
#include "core/data_dirs.h"

namespace tamarin {

namespace fs = std::filesystem;

namespace {

// @NAME@ is replaced by the plugin's name.
constexpr const char* k_source = R"(/* @NAME@: a Tamarin technique plugin, written by `tamarin new-plugin`.
 *
 * Lambert shading with a rim light: the surface colour u_color × tex lit by the scene light, plus
 * u_rim_color where the surface turns away from the eye (Schlick's (1 − N·V)^u_rim_power).
 * describe() declares the passes, uniforms and textures; shade_reference() is the same formula
 * in double precision, which `tamarin bench` scores the GLSL against (leave it out and the
 * technique is timed but not scored). See tamarin/plugin.h for every field and its default. */
#include <math.h>

#include "tamarin/plugin_helpers.h"

static const tam_pass_desc k_passes[] = {
    {.name = "main", .vertex_shader = "@NAME@/@NAME@.vert", .fragment_shader = "@NAME@/@NAME@.frag"},
};

static const tam_uniform_desc k_uniforms[] = {
    {.name = "u_model_view_projection", .type = TAM_TYPE_MAT4, .semantic = TAM_SEMANTIC_MODEL_VIEW_PROJECTION},
    {.name = "u_model", .type = TAM_TYPE_MAT4, .semantic = TAM_SEMANTIC_MODEL},
    {.name = "u_model_normal_matrix", .type = TAM_TYPE_MAT3, .semantic = TAM_SEMANTIC_MODEL_NORMAL_MATRIX},
    {.name = "u_camera_position", .type = TAM_TYPE_VEC3, .semantic = TAM_SEMANTIC_CAMERA_POSITION},
    {.name = "u_light_position", .type = TAM_TYPE_VEC3, .semantic = TAM_SEMANTIC_LIGHT_POSITION},
    /* Value uniforms: the default here, then the workspace's [technique.uniforms]. */
    {.name = "u_color", .type = TAM_TYPE_VEC3, .default_value = {0.8f, 0.3f, 0.1f},
     .min_value = 0.0f, .max_value = 1.0f},
    {.name = "u_rim_color", .type = TAM_TYPE_VEC3, .default_value = {0.3f, 0.6f, 1.0f},
     .min_value = 0.0f, .max_value = 4.0f},
    {.name = "u_rim_power", .type = TAM_TYPE_FLOAT, .default_value = {3.0f},
     .min_value = 0.5f, .max_value = 16.0f},
};

/* The surface colour is u_color times this texture: the host's checker unless the workspace
 * binds an image ([technique.textures] tex = "wood.png"). */
static const tam_texture_desc k_textures[] = {
    {.sampler = "tex", .default_generator = TAM_GENERATOR_CHECKER},
};

static tam_result describe(const tam_host* host, tam_technique_desc* out) {
    (void)host;
    return TAM_SET_TECHNIQUE(out, "@NAME@: Lambert with a rim light", k_passes, k_uniforms, k_textures);
}

static double dot3(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
static void normalize3(double v[3]) {
    const double length = sqrt(dot3(v, v));
    if (length > 0.0)
        for (int k = 0; k < 3; ++k) v[k] /= length;
}

static tam_result shade_reference(const tam_reference_sample* s, const tam_reference_api* api,
                                  tam_reference_context* ctx, double out[3]) {
    double color[3], rim_color[3], rim_power, texel[4];
    if (api->uniform(ctx, "u_color", color, 3) != TAM_OK ||
        api->sample_2d(ctx, "tex", s->texcoord, texel) != TAM_OK ||
        api->uniform(ctx, "u_rim_color", rim_color, 3) != TAM_OK ||
        api->uniform(ctx, "u_rim_power", &rim_power, 1) != TAM_OK)
        return TAM_ERROR_FAILED;
    double l[3], v[3];
    for (int k = 0; k < 3; ++k) {
        l[k] = s->light_position[k] - s->position[k];
        v[k] = s->camera_position[k] - s->position[k];
    }
    normalize3(l);
    normalize3(v);
    const double diffuse = fmax(dot3(s->normal, l), 0.0);
    const double rim = pow(1.0 - fmax(dot3(s->normal, v), 0.0), rim_power);
    for (int k = 0; k < 3; ++k) out[k] = color[k] * texel[k] * (0.1 + 0.9 * diffuse) + rim_color[k] * rim;
    return TAM_OK;
}

TAM_DEFINE_PLUGIN_WITH_REFERENCE("@NAME@", describe, shade_reference)
)";

constexpr const char* k_vertex = R"(#version 450 core
// @NAME@: world-space position, normal and texture coordinates for the fragment shader.
in vec3 a_position;
in vec3 a_normal;
in vec2 a_texcoord;

uniform mat4 u_model_view_projection;
uniform mat4 u_model;
uniform mat3 u_model_normal_matrix;

out vec3 v_world_position;
out vec3 v_world_normal;
out vec2 v_texcoord;

void main() {
    gl_Position = u_model_view_projection * vec4(a_position, 1.0);
    v_texcoord = a_texcoord;
    v_world_position = (u_model * vec4(a_position, 1.0)).xyz;
    v_world_normal = u_model_normal_matrix * a_normal;
}
)";

constexpr const char* k_fragment = R"(#version 450 core
// @NAME@: Lambert with a rim light, in linear colour (the frame is sRGB-encoded on write).
in vec3 v_world_position;
in vec3 v_world_normal;
in vec2 v_texcoord;

uniform sampler2D tex;
uniform vec3 u_camera_position;
uniform vec3 u_light_position;
uniform vec3 u_color;
uniform vec3 u_rim_color;
uniform float u_rim_power;

out vec4 frag_color;

void main() {
    vec3 N = normalize(v_world_normal);
    vec3 L = normalize(u_light_position - v_world_position);
    vec3 V = normalize(u_camera_position - v_world_position);
    float diffuse = max(dot(N, L), 0.0);
    float rim = pow(1.0 - max(dot(N, V), 0.0), u_rim_power);
    vec3 surface = u_color * texture(tex, v_texcoord).rgb;
    frag_color = vec4(surface * (0.1 + 0.9 * diffuse) + u_rim_color * rim, 1.0);
}
)";

constexpr const char* k_cmake = R"(# @NAME@: a Tamarin technique plugin, built against an installed Tamarin:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/tamarin/is/installed
#   cmake --build build
#   tamarin replay workspace --plugin-path build
cmake_minimum_required(VERSION 3.25)
project(@NAME@ LANGUAGES C)

find_package(Tamarin 0.1 REQUIRED)
# build/@NAME@.so, with build/shaders linked to ./shaders: the host looks there first for the
# shader paths the plugin declares, and `tamarin watch` sees your saves through the link.
tamarin_add_plugin(@NAME@ SOURCES @NAME@.c SHADERS shaders)
target_link_libraries(@NAME@ PRIVATE m)
)";

constexpr const char* k_workspace = R"(# A workspace for @NAME@: `tamarin replay workspace --plugin-path build` (or `watch`, `run`).
[scene.mesh]
kind = "uv_sphere"
segments = 64
rings = 32

[scene.camera]
eye = [0, 0.6, 3.2]
fov_y = 40

[scene.light]
position = [3, 4, 5]

[[technique]]
plugin = "@NAME@"

[technique.uniforms]
u_rim_power = 2.5

[replay]
size = [256, 256]
)";

constexpr const char* k_readme = R"(# @NAME@

A Tamarin technique plugin. `@NAME@.c` describes it (passes, uniforms, reference shading);
`shaders/@NAME@/` holds its GLSL; `workspace/` shows it on a sphere.

With CMake (the Tamarin package):

    cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/tamarin/is/installed
    cmake --build build
    tamarin replay workspace --plugin-path build      # images under out/workspace/
    tamarin watch workspace --plugin-path build       # rewritten on every save and rebuild

With a plain compiler (pkg-config; add PREFIX/share/pkgconfig to PKG_CONFIG_PATH):

    cc -std=c99 -shared -fPIC -fvisibility=hidden $(pkg-config --cflags tamarin-plugin) @NAME@.c -lm -o @NAME@.so
    tamarin replay workspace --plugin-path .

The host looks for the plugin's shader paths in the folder of `@NAME@.so`, then in `shaders/`
beside it, then in the shader library (`tamarin describe @NAME@ --plugin-path build` lists
what the plugin declares).
)";

std::string expand(const char* text, const std::string& name) {
    std::string out = text;
    const std::string key = "@NAME@";
    for (std::size_t at = out.find(key); at != std::string::npos; at = out.find(key, at + name.size()))
        out.replace(at, key.size(), name);
    return out;
}

bool valid_name(const std::string& name) {
    if (name.empty() || name.size() > 64 || !(name[0] >= 'a' && name[0] <= 'z')) return false;
    for (char c : name)
        if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return false;
    return true;
}

}  // namespace

int new_plugin_command(const NewPluginOptions& options) {
    const std::string& name = options.name;
    if (!valid_name(name)) {
        std::fprintf(stderr, "tamarin: error: new-plugin: expected a plugin name [a-z][a-z0-9_]* (it is "
                             "the library's file name and the workspace's plugin = \"…\"), got '%s'\n",
                     name.c_str());
        return k_exit_error;
    }
    const fs::path dir = options.dir.empty() ? fs::path(name) : options.dir;
    std::error_code ec;
    if (fs::exists(fs::symlink_status(dir, ec))) {
        std::fprintf(stderr, "%s: error: new-plugin: the folder exists; nothing was written (pick a new folder)\n",
                     dir.c_str());
        return k_exit_error;
    }
    // A name already on the plugin path would shadow it, or be shadowed by it.
    auto registry = make_registry({});
    if (const auto taken = registry->find_all(name); !taken.empty()) {
        std::fprintf(stderr, "%s: error: new-plugin: a plugin named '%s' is already on the plugin path; "
                             "pick another name\n", taken.front().c_str(), name.c_str());
        return k_exit_error;
    }

    const fs::path parent = dir.parent_path().empty() ? fs::path(".") : dir.parent_path();
    if (const auto status = fs::status(parent, ec); !fs::is_directory(status)) {
        const std::string why = fs::exists(status) ? "it is not a folder"
                                : ec && ec != std::errc::no_such_file_or_directory ? ec.message()
                                                                                   : "it does not exist";
        std::fprintf(stderr, "%s: error: new-plugin: cannot create the folder in '%s': %s\n", dir.c_str(),
                     parent.c_str(), why.c_str());
        return k_exit_error;
    }
    const std::vector<std::pair<fs::path, std::string>> files = {
        {name + ".c", expand(k_source, name)},
        {fs::path("shaders") / name / (name + ".vert"), expand(k_vertex, name)},
        {fs::path("shaders") / name / (name + ".frag"), expand(k_fragment, name)},
        {"CMakeLists.txt", expand(k_cmake, name)},
        {fs::path("workspace") / "workspace.toml", expand(k_workspace, name)},
        {"README.md", expand(k_readme, name)},
    };
    if (auto written = write_new_folder(dir, files, "new-plugin"); !written) {
        print_diagnostic(written.error());
        return k_exit_error;
    }
    // Where find_package(Tamarin) is, when this tamarin is an installed one.
    const fs::path prefix = (builtin_plugin_dir() / "../../..").lexically_normal();
    const bool installed = fs::exists(prefix / "include/tamarin/plugin.h", ec);
    std::printf("wrote %s/: %s.c, shaders/%s/%s.{vert,frag}, CMakeLists.txt, workspace/workspace.toml, README.md\n",
                dir.c_str(), name.c_str(), name.c_str(), name.c_str());
    std::printf("build and replay it:\n  cmake -S %s -B %s/build -DCMAKE_PREFIX_PATH=%s\n  cmake --build %s/build\n"
                "  tamarin replay %s/workspace --plugin-path %s/build\n",
                dir.c_str(), dir.c_str(), installed ? prefix.c_str() : "<where tamarin is installed>",
                dir.c_str(), dir.c_str(), dir.c_str());
    return k_exit_ok;
}

// The command's row (main.cpp): its flags, bound to the options run_new_plugin() reads.
namespace {
NewPluginOptions g_new_plugin;
}  // namespace

void add_new_plugin_options(CLI::App& command) {
    command.add_option("name", g_new_plugin.name, "Plugin name, [a-z][a-z0-9_]*")->required();
    command.add_option("dir", g_new_plugin.dir, "Folder to create (default ./NAME)");
}

int run_new_plugin(const StageReporter&) { return new_plugin_command(g_new_plugin); }

}  // namespace tamarin

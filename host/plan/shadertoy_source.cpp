#include "plan/shadertoy_source.h"

#include "core/diagnostic.h"
#include "workspace/shadertoy_inputs.h"

namespace tamarin {

namespace fs = std::filesystem;

std::string shadertoy_wrapper_text(const std::string& name, bool image_pass) {
    // GLSL ES 3.00 is what Shadertoy compiles (WebGL 2); desktop GL takes it through
    // ARB_ES3_compatibility (core in 4.3), so ES rules (no implicit int-to-float in some places,
    // precision qualifiers) hold as in the browser.
    std::string text =
        "#version 300 es\n"
        "precision highp float;\n"
        "precision highp int;\n"
        "precision highp sampler3D;\n";
    for (const auto& input : k_shadertoy_inputs) {
        text += std::string("uniform ") + input.glsl_type + " " + input.uniform;
        if (input.array_length) text += "[" + std::to_string(input.array_length) + "]";
        text += ";\n";
    }
    text += "out vec4 tamarin_FragColor;\n";
    text += "#include \"" + name + "\"\n";
    text += "void main() {\n"
            "    vec4 color = vec4(0.0, 0.0, 0.0, 1.0);\n"
            "    mainImage(color, gl_FragCoord.xy);\n";
    if (image_pass) text += "    color.a = 1.0;\n";
    text += "    tamarin_FragColor = color;\n"
            "}\n";
    return text;
}

Expected<gl::ShaderSource> load_shadertoy_source(const fs::path& file, const std::vector<fs::path>& include_dirs,
                                                 const std::vector<fs::path>& roots, bool image_pass) {
    const std::string display = display_path(file);
    const std::string name = file.filename().string();
    if (name.find_first_of("\"\n\r") != std::string::npos)
        return Diagnostic::error(display, 0, 0, "a Shadertoy file's name cannot contain a quote or a line break");
    // The include is resolved against the folder as displayed, so the driver's messages name
    // the file as the user wrote it.
    const fs::path folder = fs::path(display).parent_path();
    auto source = gl::preprocess_shader_text(shadertoy_wrapper_text(name, image_pass),
                                             display + " (Shadertoy wrapper)", folder, include_dirs, 0, roots);
    if (!source) return source.error();
    return source;
}

}  // namespace tamarin

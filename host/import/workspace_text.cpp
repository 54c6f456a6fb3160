#include "import/workspace_text.h"

namespace tamarin::import {

namespace {

// Shader Designer's eight lights are OpenGL's, given in eye space: each becomes a light of the
// same index (gl_LightSource[i] reads it), up to the last one enabled; GLSL sees a disabled
// light's values too, so they are written as they are.
std::string lights_toml(const FixedFunctionState& state) {
    std::size_t count = 0;
    for (std::size_t i = 0; i < state.lights.size(); ++i)
        if (state.lights[i].enabled) count = i + 1;
    std::string out;
    for (std::size_t i = 0; i < count; ++i) {
        const FixedLight& light = state.lights[i];
        const bool directional = light.position[3] == 0.0;
        const bool spot = !directional && light.spot_cutoff >= 0.0 && light.spot_cutoff <= 90.0;
        out += "\n[[scene.lights]]" + std::string(light.enabled ? "" : "  # disabled in the project") + "\ntype = " +
               toml_string(directional ? "directional" : spot ? "spot" : "point") + "\nspace = \"eye\"\n";
        if (directional) {
            out += "direction = " + numbers(light.position, 3) + "\n";
        } else {
            std::array<double, 3> position{light.position[0] / light.position[3], light.position[1] / light.position[3],
                                           light.position[2] / light.position[3]};
            out += "position = " + numbers(position) + "\n";
            out += "attenuation = " + numbers(std::array<double, 3>{light.constant_attenuation, light.linear_attenuation,
                                                                    light.quadratic_attenuation}) + "\n";
        }
        out += "ambient = " + numbers(light.ambient, 3) + "\ndiffuse = " + numbers(light.diffuse, 3) + "\nspecular = " +
               numbers(light.specular, 3) + "\n";
        if (spot)
            out += "spot_direction = " + numbers(light.spot_direction) + "\nspot_exponent = " + number(light.spot_exponent) +
                   "\nspot_cutoff = " + number(light.spot_cutoff) + "\n";
    }
    return out;
}

std::string pass_toml(const PassDraft& pass) {
    auto files = [](const std::vector<std::string>& list) {
        if (list.size() == 1) return toml_string(list[0]);
        std::string out = "[";
        for (std::size_t i = 0; i < list.size(); ++i) out += (i ? ", " : "") + toml_string(list[i]);
        return out + "]";
    };
    // The project's name in a comment, through the escaper too: a newline in it would end the
    // comment and write the rest as TOML.
    std::string out = pass.project_name.empty() ? "" : "# " + toml_string(valid_utf8(pass.project_name)) + " in the project\n";
    out += "[[technique.pass]]\nname = " + toml_string(pass.name) + "\nvertex = " + files(pass.vertex) +
           "\nfragment = " + files(pass.fragment) + "\n";
    if (!pass.target.empty()) out += "target = " + toml_string(pass.target) + "\n";
    if (pass.clear == "none") out += "clear = \"none\"\n";
    else if (pass.clear != "default") {
        out += "clear = {";
        bool color = pass.clear == "color" || pass.clear == "color_depth";
        bool depth = pass.clear == "depth" || pass.clear == "color_depth";
        if (color) out += " color = " + numbers(pass.clear_color);
        if (depth) out += std::string(color ? "," : "") + " depth = " + number(pass.clear_depth);
        out += " }\n";
    }
    const auto& s = pass.states;
    if (s.blend.value_or(false)) {
        out += "blend = { src = " + toml_string(s.blend_source.value_or("one")) + ", dst = " +
               toml_string(s.blend_destination.value_or("zero")) + ", op = " + toml_string(s.blend_equation.value_or("add")) + " }\n";
    }
    if (s.depth_test == false) out += "depth = \"off\"\n";
    else if (s.depth_function || s.depth_write)
        out += "depth = { test = " + toml_string(s.depth_function.value_or("less")) + ", write = " +
               (s.depth_write.value_or(true) ? "true" : "false") + " }\n";
    if (s.cull.has_value()) out += "cull = " + toml_string(*s.cull ? s.cull_face.value_or("back") : "none") + "\n";
    if (s.front_face) out += "front_face = " + toml_string(*s.front_face) + "\n";
    if (s.polygon && *s.polygon != "fill") out += "polygon = " + toml_string(*s.polygon) + "\n";
    if (s.color_mask) {
        out += "color_mask = [";
        for (std::size_t i = 0; i < 4; ++i) out += std::string(i ? ", " : "") + ((*s.color_mask)[i] ? "true" : "false");
        out += "]\n";
    }
    if (!pass.geometry.empty()) out += "geometry = " + toml_string(pass.geometry) + "\n";
    if (!pass.samplers.empty()) {
        out += "samplers = {";
        for (std::size_t i = 0; i < pass.samplers.size(); ++i)
            out += std::string(i ? "," : "") + " " + key(pass.samplers[i].first) + " = " + toml_string(pass.samplers[i].second);
        out += " }\n";
    }
    return out;
}

}  // namespace

std::string workspace_toml(const std::filesystem::path& project, const std::string& version, const SceneDraft& m_scene,
                           const std::vector<TechniqueDraft>& m_techniques) {
    std::string out = "# Imported from " + toml_string(valid_utf8(project.filename().string())) + " (" + toml_string(valid_utf8(version)) +
                      ") by `tamarin import`.\n# What could not be carried over is listed in import-report.txt.\n\n";
    out += "[scene]\n";
    if (m_scene.clear_color) out += "clear_color = " + numbers(*m_scene.clear_color) + "\n";
    if (m_scene.lights) out += "light_model_ambient = " + numbers(m_scene.lights->light_model_ambient, 3) + "\n";
    out += "\n[scene.mesh]\n";
    if (m_scene.model_file) out += "file = " + toml_string(*m_scene.model_file) + "\n";
    else out += "kind = " + toml_string(m_scene.stand_in_kind.empty() ? "uv_sphere" : m_scene.stand_in_kind) + "\n";
    if (m_scene.spin_degrees_per_second)
        out += "\n[scene.transform]\nspin = [0, " + number(*m_scene.spin_degrees_per_second) + ", 0]\n";
    out += "\n[scene.camera]\n";
    if (m_scene.camera) {
        const auto& camera = *m_scene.camera;
        out += "eye = " + numbers(camera.position) + "\ntarget = " + numbers(camera.look_at) + "\nup = " +
               numbers(camera.up) + "\nfov_y = " + number(camera.fov_degrees) + "\nnear = " + number(camera.near_plane) +
               "\nfar = " + number(camera.far_plane) + "\n";
    }
    if (m_scene.frame_camera || !m_scene.camera) out += "frame = true\n";
    if (m_scene.lights) out += lights_toml(*m_scene.lights);

    for (const auto& technique : m_techniques) {
        out += "\n[[technique]]\nname = " + toml_string(technique.name) + "\ncolor = \"legacy\"\n";
        if (technique.assume_version) out += "assume_version = " + std::to_string(technique.assume_version) + "\n";
        for (const auto& target : technique.targets) {
            out += "\n[[technique.target]]\nname = " + toml_string(target.name) + "\n";
            if (target.width && target.height)
                out += "size = [" + std::to_string(target.width) + ", " + std::to_string(target.height) + "]\n";
            out += "format = " + toml_string(target.format) + "\n";
            out += std::string("mipmapped = ") + (target.mipmaps ? "true" : "false") + "\n";
        }
        for (const auto& pass : technique.passes) out += "\n" + pass_toml(pass);
        if (!technique.textures.empty()) {
            out += "\n[technique.textures]\n";
            for (const auto& texture : technique.textures) out += key(texture.sampler) + " = " + texture.inline_table + "\n";
        }
        if (!technique.uniforms.empty()) {
            out += "\n[technique.uniforms]\n";
            for (const auto& [name, values] : technique.uniforms) out += key(name) + " = " + numbers(values) + "\n";
        }
        if (!technique.semantics.empty()) {
            out += "\n[technique.semantics]\n";
            for (const auto& [name, semantic] : technique.semantics) out += key(name) + " = " + toml_string(semantic) + "\n";
        }
        if (!technique.attributes.empty()) {
            out += "\n[technique.attributes]\n";
            for (const auto& [name, stream] : technique.attributes) out += key(name) + " = " + toml_string(stream) + "\n";
        }
        if (!technique.widgets.empty()) {
            out += "\n[technique.widgets]\n";
            for (const auto& widget : technique.widgets) {
                std::string fields;
                if (widget.color) fields += ", color = true";
                if (widget.min) fields += ", min = " + number(*widget.min);
                if (widget.max) fields += ", max = " + number(*widget.max);
                if (widget.step) fields += ", step = " + number(*widget.step);
                out += key(widget.uniform) + " = {" + fields.substr(1) + " }\n";
            }
        }
        if (technique.material) {
            const auto& material = *technique.material;
            out += "\n[technique.material]\nambient = " + numbers(material.ambient, 3) + "\ndiffuse = " +
                   numbers(material.diffuse, 3) + "\nspecular = " + numbers(material.specular, 3) +
                   "\nshininess = " + number(material.shininess) + "\n";
        }
    }
    return out;
}

}  // namespace tamarin::import

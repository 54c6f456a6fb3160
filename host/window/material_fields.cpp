#include "window/material_fields.h"

namespace tamarin {

namespace {

std::vector<double> channels(const glm::dvec3& colour) { return {colour.r, colour.g, colour.b}; }

}  // namespace

std::vector<std::pair<std::string, std::vector<double>>> material_fields(const MaterialDesc& material) {
    return {{"ambient", channels(material.ambient)},
            {"diffuse", channels(material.diffuse)},
            {"specular", channels(material.specular)},
            {"shininess", {material.shininess}}};
}

bool set_material_field(MaterialDesc& material, const std::string& name, const std::vector<double>& value) {
    glm::dvec3* colour = name == "ambient" ? &material.ambient
                         : name == "diffuse" ? &material.diffuse
                         : name == "specular" ? &material.specular
                                              : nullptr;
    if (colour) {
        if (value.size() != 3) return false;
        *colour = {value[0], value[1], value[2]};
        return true;
    }
    if (name != "shininess" || value.size() != 1) return false;
    material.shininess = value[0];
    return true;
}

}  // namespace tamarin

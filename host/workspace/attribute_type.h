// The GLSL type of values given in the workspace: a vertex attribute's, or a buffer's elements.
#pragma once

namespace tamarin {

// The GLSL type of a vertex attribute given in the workspace: float, vec2…vec4 (uploaded as
// floats), int, ivec2…4 or uint, uvec2…4 (uploaded as integers: they arrive exactly).
enum class AttributeScalar { f32, i32, u32 };
struct AttributeType {
    AttributeScalar scalar = AttributeScalar::f32;
    int components = 1;  // 1…4
    bool operator==(const AttributeType&) const = default;
};
const char* attribute_type_name(AttributeType type);  // "vec3", "ivec2", "uint" …

}  // namespace tamarin

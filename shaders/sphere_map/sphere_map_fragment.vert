#version 450 core
// Sphere mapping, per fragment: the vertex stage only hands on eye-space position and normal.
in vec3 a_position;
in vec3 a_normal;
in vec2 a_texcoord;

uniform mat4 u_model_view_projection;
uniform mat4 u_model_view;
uniform mat3 u_normal_matrix;

out vec2 v_texcoord;
out vec3 v_eye_position;
out vec3 v_eye_normal;

void main() {
    gl_Position = u_model_view_projection * vec4(a_position, 1.0);
    v_texcoord = a_texcoord;
    v_eye_position = vec3(u_model_view * vec4(a_position, 1.0));
    v_eye_normal = u_normal_matrix * a_normal;
}

#version 330 core
// The vertex shader of a single plain fragment shader (`tamarin replay shader.frag`):
// geometry = "fullscreen", a_position already in clip space.
in vec3 a_position;
void main() {
    gl_Position = vec4(a_position.xy, 0.0, 1.0);
}

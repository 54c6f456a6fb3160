#version 300 es
// The vertex shader of a `shadertoy = true` pass: GLSL ES 3.00 like its wrapped fragment shader
// (one program cannot link ES and desktop stages). geometry = "fullscreen": a_position is
// already in clip space.
in vec3 a_position;
void main() {
    gl_Position = vec4(a_position.xy, 0.0, 1.0);
}

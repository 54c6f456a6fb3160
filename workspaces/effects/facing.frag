#version 450 core
// Green where GL sees the front of a triangle, red where it sees the back: what culling and
// the winding rule keep.
out vec4 frag_color;

void main() {
    frag_color = gl_FrontFacing ? vec4(0.10, 0.80, 0.20, 1.0) : vec4(0.90, 0.10, 0.10, 1.0);
}

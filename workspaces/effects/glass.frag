#version 450 core
// A tinted pane: a constant colour, 30 % opaque. Drawn with depth writes off and no culling,
// both walls of the sphere lie over the backdrop, whatever order the triangles come in.
out vec4 frag_color;

void main() {
    frag_color = vec4(0.30, 0.60, 0.90, 0.30);
}

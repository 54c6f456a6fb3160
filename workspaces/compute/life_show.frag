#version 450
// Live cells light, dead ones dark, one texel per cell.
in vec2 v_uv;
out vec4 frag_color;
uniform usampler2D u_cells;
void main() {
    uint alive = texture(u_cells, v_uv).r;
    frag_color = alive == 1u ? vec4(0.95, 0.8, 0.3, 1.0) : vec4(0.03, 0.04, 0.08, 1.0);
}

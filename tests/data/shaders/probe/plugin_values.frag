#version 450 core
// One band of 4 pixels per check, left to right: green = the value arrived exactly.
uniform int u_big;
uniform float u_weights[3];
uniform vec2 u_offsets[3];
uniform uvec2 u_counter;
out vec4 frag_color;
void main() {
    bool checks[5] = bool[5](
        u_big == 1270617403,
        u_weights[0] == 0.25 && u_weights[1] == 0.5 && u_weights[2] == 0.75,
        u_offsets[0] == vec2(-1.0, -1.0) && u_offsets[1] == vec2(0.0, -1.0) && u_offsets[2] == vec2(1.0, -1.0),
        u_counter == uvec2(4000000001u, 7u),
        true);
    int band = int(gl_FragCoord.x) / 4;
    frag_color = band < 5 ? (checks[band] ? vec4(0.0, 1.0, 0.0, 1.0) : vec4(1.0, 0.0, 0.0, 1.0)) : vec4(0.0, 0.0, 1.0, 1.0);
}

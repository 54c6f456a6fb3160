#version 450
// Slow particles blue, fast ones orange.
in float v_speed;
out vec4 frag_color;
void main() {
    frag_color = vec4(mix(vec3(0.2, 0.4, 1.0), vec3(1.0, 0.6, 0.2), clamp(v_speed / 2.0, 0.0, 1.0)), 1.0) * 0.6;
}

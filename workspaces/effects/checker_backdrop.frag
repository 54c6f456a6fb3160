#version 450 core
// A backdrop of 16-pixel squares, so that what lies over it shows whether it lets it through.
out vec4 frag_color;

void main() {
    float cell = mod(floor(gl_FragCoord.x / 16.0) + floor(gl_FragCoord.y / 16.0), 2.0);
    frag_color = vec4(mix(vec3(0.90, 0.85, 0.70), vec3(0.10, 0.15, 0.25), cell), 1.0);
}

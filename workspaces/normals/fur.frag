#version 450 core
// Strands: a hashed cell pattern over the texture coordinates; a cell keeps its strand up to
// a height of its own, so the shells thin towards the tips.
in vec3 g_normal;
in vec2 g_texcoord;
in float g_height;

uniform vec3 u_light_position;

out vec4 frag_color;

// An integer hash: the same strands on every GPU (a sin-based hash is not).
float hash(vec2 cell) {
    uint h = uint(cell.x) * 73856093u ^ uint(cell.y) * 19349663u;
    h ^= h >> 13;
    h *= 0x5bd1e995u;
    h ^= h >> 15;
    return float(h & 1023u) / 1024.0;
}

void main() {
    vec2 cell = floor(g_texcoord * vec2(320.0, 160.0));
    float strand = hash(cell);
    if (strand < g_height) discard;
    float diffuse = max(dot(normalize(g_normal), normalize(u_light_position)), 0.0);
    vec3 fur = mix(vec3(0.35, 0.2, 0.1), vec3(0.9, 0.75, 0.5), g_height);
    frag_color = vec4(fur * (0.3 + 0.7 * diffuse), 1.0);
}

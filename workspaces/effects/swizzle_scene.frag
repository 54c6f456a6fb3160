#version 450 core
// Reads the first pass's image at this very pixel and swaps red and blue: the same mesh, its
// colour taken from the render target rather than computed.
uniform sampler2D scene;

out vec4 frag_color;

void main() {
    frag_color = vec4(texelFetch(scene, ivec2(gl_FragCoord.xy), 0).bgr, 1.0);
}

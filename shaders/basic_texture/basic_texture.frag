#version 450 core
// Basic texturing (seed §2.1), GLSL 4.50: the colour is the texel.
in vec2 v_texcoord;

uniform sampler2D tex;

out vec4 frag_color;

void main() {
    frag_color = texture(tex, v_texcoord);
}

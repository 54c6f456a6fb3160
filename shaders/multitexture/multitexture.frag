#version 450 core
// Multitexturing (seed §2.2), GLSL 4.50: the colour is the product of the two texels.
in vec2 v_texcoord0;
in vec2 v_texcoord1;

uniform sampler2D tex1;
uniform sampler2D tex2;

out vec4 frag_color;

void main() {
    frag_color = texture(tex1, v_texcoord0) * texture(tex2, v_texcoord1);
}

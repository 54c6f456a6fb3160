#version 450 core
out vec4 c;
void main() { c = vec4(0.0, 1.0, 0.0, 1.0); }

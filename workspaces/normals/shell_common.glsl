#version 450 core
// Shared by the fur's geometry shader: how far out shell k of k_shells lies, in [0, 1].
const int k_shells = 8;
float shell_height(int k) { return float(k + 1) / float(k_shells); }

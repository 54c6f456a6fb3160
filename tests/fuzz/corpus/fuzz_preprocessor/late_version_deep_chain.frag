

#version 150 compatibility
#extension GL_ARB_separate_shader_objects : enable
#include "chain0.glsl"

#version 460
#include "../outside.glsl"
#include "missing.glsl"

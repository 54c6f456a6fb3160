#version 330
#include <lib.glsl>
#include "self.glsl"

#version 450
#extension GL_GOOGLE_include_directive : require
// The layers pass: splat.frag with PSPLAT_LAYERS (engine/splat_layers.h).
#define PSPLAT_LAYERS 1
#include "splat_frag.glsl"

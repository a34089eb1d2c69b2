// core/composite.glsl in C++ (float32, operation for operation what shaders/splat_tiles.comp
// computes), for the hardware model's compute policy. Compile without floating-point
// contraction (-ffp-contract=off), as everything that includes core/splat_math.h.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <glm/glm.hpp>

#include "core/compute_shared.h"

#define PSPLAT_PRECISE
#define PSPLAT_FN inline
namespace psplat::f32 {
namespace compositing {
using real = float;
using vec4 = glm::vec4;
using uint = std::uint32_t;
using std::max;
using std::min;
inline float roundEven(float x) { return std::nearbyint(x); }  // the default rounding: ties to even
#include "core/composite.glsl"
}  // namespace compositing
using compositing::compositeStep;
using compositing::terminated;
using compositing::unormCode;
using compositing::compositeLayers;
using compositing::layerContribution;
using compositing::layerBestAfter;
using compositing::layerTakesId;
}  // namespace psplat::f32
#undef PSPLAT_PRECISE
#undef PSPLAT_FN

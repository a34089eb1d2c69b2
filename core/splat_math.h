// core/splat_math.glsl (and core/spherical_harmonics.glsl, view-dependent colour) in C++, twice: psplat::f32 in float, operation for operation what the
// GPU computes (the hardware model's vertex and fragment stages), and psplat::f64 in double (the
// reference, and the CPU's culling and draw-path choice). Both come from the one GLSL source, so
// the engine, the model and the reference cannot drift apart; each namespace names its `real`
// and core/splat_math_instance.h does the rest.
//
// Code including this header must be compiled without floating-point contraction
// (-ffp-contract=off): core/CMakeLists.txt sets it for core/, hwmodel/ and the tests that use it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <glm/glm.hpp>

#include "core/splat_shared.h"

#define PSPLAT_PRECISE
#define PSPLAT_FN inline
#define PSPLAT_OUT
namespace psplat::f32 {
using real = float;
#include "core/splat_math_instance.h"
}  // namespace psplat::f32

namespace psplat::f64 {
using real = double;
#include "core/splat_math_instance.h"
}  // namespace psplat::f64
#undef PSPLAT_PRECISE
#undef PSPLAT_FN
#undef PSPLAT_OUT

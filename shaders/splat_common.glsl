// What splat.vert and splat.frag share: the push constants, the specialization constants, and
// core/splat_math.glsl in float32 (the one definition of the primitive's mathematics).
#include "core/splat_shared.h"

#define real float
#define PSPLAT_FN
#define PSPLAT_PRECISE precise
#define PSPLAT_OUT out
layout(constant_id = PSPLAT_SPEC_KERNEL) const uint kKernel = PSPLAT_KERNEL_GAUSSIAN;
layout(constant_id = PSPLAT_SPEC_AA) const uint kAA = PSPLAT_AA_SWAN;
layout(constant_id = PSPLAT_SPEC_FOOTPRINT) const uint kFootprint = PSPLAT_FOOTPRINT_PLANE;
layout(constant_id = PSPLAT_SPEC_PATH) const uint kPath = PSPLAT_PATH_POINT;
layout(constant_id = PSPLAT_SPEC_SHAPE) const uint kShape = PSPLAT_SHAPE_SPHERE;

layout(push_constant) uniform Push { FrameParams frame; };

#include "core/splat_math.glsl"
#include "core/spherical_harmonics.glsl"

// The frame's constants, as core/splat_math.glsl builds them on the CPU too.
SplatFrame splatFrame() { return splatFrameFrom(frame); }

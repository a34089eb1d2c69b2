// Footprint evaluation: every covered pixel maps its centre to a footprint coordinate (the
// plane, ray or exact mapping of core/splat_math.glsl), samples the kernel's footprint table
// there, and emits premultiplied colour.
#include "splat_common.glsl"

layout(std430, set = 0, binding = PSPLAT_BINDING_FOOTPRINT) readonly buffer Footprint { float table[]; };

layout(location = 0) flat in vec2 inCenter;
layout(location = 1) flat in float inRadius;
layout(location = 2) flat in vec4 inColor;
layout(location = 3) flat in vec4 inConic0;
layout(location = 4) flat in vec3 inConic1;
layout(location = 5) flat in vec4 inWhite0;
layout(location = 6) flat in vec4 inWhite1;
layout(location = 7) flat in vec3 inWhite2;
#ifdef PSPLAT_LAYERS
// The layers pass (splat_layers.frag, engine/splat_layers.h): no colour; each fragment reads its
// pixel's layer state from the two attachments it writes (input attachments in rasterization
// order, VK_EXT_rasterization_order_attachment_access) and composites itself into them with
// core/composite.glsl's steps, as the compute backend's tile pass does in registers.
#include "core/compute_shared.h"
layout(constant_id = PSPLAT_SPEC_COMPOSITE) const uint kComposite = PSPLAT_COMPOSITE_OVER;
layout(input_attachment_index = 0, set = 1, binding = PSPLAT_BINDING_LAYER_SUMS) uniform subpassInput layerSums;
layout(input_attachment_index = 1, set = 1, binding = PSPLAT_BINDING_LAYER_STATE) uniform usubpassInput layerState;
layout(location = 8) flat in vec4 inLayer;
layout(location = 9) flat in uint inId;
layout(location = 0) out vec4 outSums;    // sum depth a T, sum normal a T
layout(location = 1) out uvec4 outState;  // float bits of colour's alpha, of the best a T; its id; 0
#include "core/composite.glsl"

void compositeLayerState(float alpha) {
  vec4 sums = subpassLoad(layerSums);
  const uvec4 state = subpassLoad(layerState);
  float accAlpha = uintBitsToFloat(state.x);
  float best = uintBitsToFloat(state.y);
  uint id = state.z;
  // Under stops where the compute backend's early termination stops (its colour does not here).
  if (!(kComposite == PSPLAT_COMPOSITE_UNDER && terminated(vec4(0.0, 0.0, 0.0, accAlpha)))) {
    precise vec4 weighted = inLayer * alpha;
    sums = compositeLayers(sums, weighted, alpha, accAlpha, kComposite);
    const float contribution = layerContribution(alpha, accAlpha, kComposite);
    const float kept = layerBestAfter(best, alpha, kComposite);
    if (layerTakesId(contribution, kept, kComposite)) {
      best = contribution;
      id = inId;
    } else {
      best = kept;
    }
    accAlpha = compositeStep(vec4(0.0, 0.0, 0.0, accAlpha), vec4(0.0, 0.0, 0.0, alpha), kComposite).w;
  }
  outSums = sums;
  outState = uvec4(floatBitsToUint(accAlpha), floatBitsToUint(best), id, 0u);
}
#else
layout(location = 0) out vec4 outColor;
#endif

// The kernel's table of `entries` values at u = i/(entries-1), interpolated linearly
// (core/splat_math.glsl).
float sampleFootprint(float u) {
  const uint entries = uint(frame.lut.x);
  const TablePosition at = tablePosition(u, entries);
  const uint i = kKernel * entries + at.index;
  return interpolateTable(table[i], table[i + 1u], at.fraction);
}

void main() {
  SplatSetup setup = emptySetup();
  setup.center = inCenter;
  setup.radius = inRadius;
  setup.t0 = inConic0.xy;
  setup.t1 = inConic0.zw;
  setup.t2 = inConic1.xy;
  setup.invDet = inConic1.z;
  setup.awc = inWhite0.xyz;
  setup.depthOverFocal = inWhite0.w;
  setup.ar = inWhite1.xyz;
  setup.lambdaC = inWhite1.w;
  setup.ad = inWhite2;
  const SplatFrame f = splatFrame();
  vec2 coordinate;
  if (kShape == PSPLAT_SHAPE_ELLIPSOID)
    coordinate = ellipsoidCoordinate(setup, gl_FragCoord.xy, f, kFootprint);
  else
    coordinate = vec2(sphereCoordinate(setup, gl_FragCoord.xy, f, kFootprint), 1.0);
  const float u = coordinate.x;
  if (u >= 1.0) discard;
  precise float value = sampleFootprint(u);
  // The exact mapping's lambda_c / lambda_p for ellipsoids (1 for spheres, and not applied).
  if (kShape == PSPLAT_SHAPE_ELLIPSOID) value = value * coordinate.y;
  precise float alpha = inColor.a * value;
  precise vec3 premultiplied = inColor.rgb * alpha;
#ifdef PSPLAT_LAYERS
  compositeLayerState(alpha);
#else
  outColor = vec4(premultiplied, alpha);
#endif
}

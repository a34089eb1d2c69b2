#version 450
// Footprint evaluation: every covered pixel maps its centre to a footprint coordinate (the
// plane, ray or exact mapping of core/splat_math.glsl), samples the kernel's footprint table
// there, and emits premultiplied colour.
#extension GL_GOOGLE_include_directive : require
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
layout(location = 0) out vec4 outColor;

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
  outColor = vec4(premultiplied, alpha);
}

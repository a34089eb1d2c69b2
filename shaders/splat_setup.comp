#version 450
// The compute backend's first pass: splat.vert's set-up (core/splat_math.glsl), once per splat,
// and the pixels the raster backend's point sprite or quad would cover, so that the tile pass
// shades exactly those pixels. The coverage follows lavapipe's rules as the hardware model
// states them (hwmodel/splat_unit.cpp): the vertex stage's clip coordinate and the viewport
// transform back, snapped to 2^-subpixelBits pixel with ties away from zero; a point's size
// clamped to [1, 255] and snapped alike; the top-left rule on [lo, hi).
#extension GL_GOOGLE_include_directive : require
#include "splat_common.glsl"
#include "core/compute_shared.h"

layout(local_size_x = 64) in;

layout(std430, set = 0, binding = PSPLAT_CBINDING_SPLATS) readonly buffer Splats { GpuSplat splats[]; };
layout(std430, set = 0, binding = PSPLAT_CBINDING_SHAPES) readonly buffer Shapes { GpuShape shapes[]; };
layout(std430, set = 0, binding = PSPLAT_CBINDING_PARAMS) readonly buffer Params { ComputeParams params; };
layout(std430, set = 0, binding = PSPLAT_CBINDING_SETUP) writeonly buffer Setup { TileSplat setups[]; };
layout(std430, set = 0, binding = PSPLAT_CBINDING_SETUP_SHAPES) writeonly buffer SetupShapes { TileShape setupShapes[]; };
layout(std430, set = 0, binding = PSPLAT_CBINDING_PATHS) readonly buffer Paths { uint quadBits[]; };

// Round to the sub-pixel grid, ties away from zero, exactly for every float32 (no + 0.5 that
// could round). Coordinates are clamped far outside any image first so the doubled units fit
// an int; a clamped edge still lies outside the image, so the covered pixels are unchanged.
int snapToSubpixel(float x) {
  const float clamped = clamp(x, -65536.0, 65536.0);
  precise float scaled = abs(clamped) * float(1u << params.subpixelBits);
  const float whole = floor(scaled);
  precise float fraction = scaled - whole;
  const int magnitude = int(whole) + (fraction >= 0.5 ? 1 : 0);
  return clamped < 0.0 ? -magnitude : magnitude;
}

// splat.vert's clip coordinate (position / size * 2 - 1) and the viewport transform back.
int snappedWindowCoordinate(float position, float size) {
  precise float scaled = position / size;
  precise float ndc = scaled * 2.0 - 1.0;
  precise float halfSize = size * 0.5;
  precise float product = ndc * halfSize;
  precise float window = product + halfSize;
  return snapToSubpixel(window);
}

void main() {
  const uint index = gl_GlobalInvocationID.x;
  if (index >= params.splatCount) return;
  const GpuSplat s = splats[index];
  const SplatFrame f = splatFrame();
  SplatSetup setup;
  if (kShape == PSPLAT_SHAPE_ELLIPSOID) {
    const GpuShape g = shapes[index];
    setup = setupEllipsoid(s.relPosition.xyz, g.axis[0].xyz, g.axis[1].xyz, g.axis[2].xyz,
                           vec3(g.axis[0].w, g.axis[1].w, g.axis[2].w), f, kAA, kFootprint);
  } else {
    setup = setupSphere(s.relPosition.xyz, s.relPosition.w, f, kAA, kFootprint);
  }
  precise float alpha = s.colorAlpha.a * setup.alphaScale;

  // The path the draw order chose (a point sprite is clipped by its centre, a quad is not).
  const bool quad = ((quadBits[index >> 5u] >> (index & 31u)) & 1u) != 0u;
  ivec4 coverage;
  const float cx = setup.center.x, cy = setup.center.y, cover = setup.cover;
  if (!quad) {
    precise float size = 2.0 * cover;
    const int snappedSize = snapToSubpixel(clamp(size, 1.0, 255.0));
    const int sx = snappedWindowCoordinate(cx, f.width), sy = snappedWindowCoordinate(cy, f.height);
    coverage = ivec4(2 * sx - snappedSize, 2 * sx + snappedSize, 2 * sy - snappedSize, 2 * sy + snappedSize);
  } else {
    precise float x0 = cx + -1.0 * cover, x1 = cx + 1.0 * cover;
    precise float y0 = cy + -1.0 * cover, y1 = cy + 1.0 * cover;
    coverage = ivec4(2 * snappedWindowCoordinate(x0, f.width), 2 * snappedWindowCoordinate(x1, f.width),
                     2 * snappedWindowCoordinate(y0, f.height), 2 * snappedWindowCoordinate(y1, f.height));
  }
  setups[index].colorAlpha = vec4(s.colorAlpha.rgb, alpha);
  setups[index].centerRadius = vec4(setup.center, setup.radius, setup.invDet);
  setups[index].coverage = coverage;
  if (kShape == PSPLAT_SHAPE_ELLIPSOID) {
    setupShapes[index].t01 = vec4(setup.t0, setup.t1);
    setupShapes[index].t2Extra = vec4(setup.t2, setup.depthOverFocal, setup.lambdaC);
    setupShapes[index].awc = vec4(setup.awc, 0.0);
    setupShapes[index].ar = vec4(setup.ar, 0.0);
    setupShapes[index].ad = vec4(setup.ad, 0.0);
  }
}

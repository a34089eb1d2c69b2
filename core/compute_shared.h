// One header for GLSL and C++: what the compute backend's tile pass (shaders/splat_tiles.comp)
// reads from the CPU that sets up and bins the splats (core/tile_bins.h,
// engine/compute_renderer.cpp): one TileSplat (and, for ellipsoids, one TileShape) per drawn
// splat, and per bin the list of its splats in draw order.
#ifndef PSPLAT_COMPUTE_SHARED_H
#define PSPLAT_COMPUTE_SHARED_H

#ifdef __cplusplus
#include <cstdint>
#include <glm/glm.hpp>
#include "core/splat_shared.h"
namespace psplat::gpu {
#endif

// Specialization constants beyond core/splat_shared.h's (ids 0-4). The workgroup is
// TILE_X x TILE_Y pixels; TILE_X is a multiple of PSPLAT_BIN_WIDTH.
#define PSPLAT_SPEC_COMPOSITE 5  // 0 over, 1 xray, 2 under (scenes/scene.h's Composite)
#define PSPLAT_SPEC_OUTPUT 6     // PSPLAT_OUTPUT_*: how the tile pass packs its pixels
#define PSPLAT_SPEC_TILE_X 7     // tile width = workgroup width, pixels
#define PSPLAT_SPEC_TILE_Y 8     // tile height

#define PSPLAT_COMPOSITE_OVER 0
#define PSPLAT_COMPOSITE_XRAY 1
#define PSPLAT_COMPOSITE_UNDER 2

// The target formats the tile pass packs to (engine/headless.h's TargetFormat, in order).
#define PSPLAT_OUTPUT_RGBA8 0
#define PSPLAT_OUTPUT_RGBA16 1
#define PSPLAT_OUTPUT_RGBA16F 2
#define PSPLAT_OUTPUT_RGBA32F 3

// Descriptor bindings of the tile pass (set 0); every one is always written.
#define PSPLAT_CBINDING_FOOTPRINT 0     // texel buffer RG32F: the raster backend's footprint tables, entries i and i + 1 in texel i
#define PSPLAT_CBINDING_PARAMS 1        // ComputeParams
#define PSPLAT_CBINDING_SPLATS 2        // texel buffer RGBA32UI: TileSplat[], in draw order
#define PSPLAT_CBINDING_SHAPES 3        // texel buffer RGBA32UI: TileShape[] (one stand-in for spheres)
#define PSPLAT_CBINDING_TILES 4         // per bin: first list entry, count
#define PSPLAT_CBINDING_LIST 5          // texel buffer R32UI: per bin, its splats' draw-order indices
#define PSPLAT_CBINDING_PIXELS 6        // the packed output image, rows tightly packed, row 0 at the top
#define PSPLAT_CBINDING_SKIPPED 7       // under: per pixel, the list entries early termination skipped
#define PSPLAT_CBINDING_ACCUMULATION 8  // per pixel float32 RGBA between passes (one record with one pass)
#define PSPLAT_CBINDING_COUNT 9

// Splats are binned per row of PSPLAT_BIN_WIDTH pixels: the width of llvmpipe's SIMD (8 lanes
// of 32 bits in 256 bits), whose lanes run the pixels of one row of a workgroup together and
// execute every entry of the list that any lane takes. A bin is exact: each of its splats
// covers at least one of its pixels.
#define PSPLAT_BIN_WIDTH 8u

// List entries one tile pass walks per pixel: llvmpipe stops an invocation's loops after 65,535
// iterations in all, so longer lists take several passes (ComputeParams::passes).
#define PSPLAT_LIST_WINDOW 65000u

// Front-to-back early termination: a pixel whose transmittance 1 - alpha falls below this takes
// no more splats. What it leaves out adds at most this much to any premultiplied channel.
#define PSPLAT_UNDER_TERMINATION 0.0009765625  // 2^-10, under half a step of an 8-bit output

// Frame constants of the compute passes (std430, 32 bytes).
struct ComputeParams {
  uint binsX;   // bins per image row
  uint passes;  // tile passes: the longest list over PSPLAT_LIST_WINDOW, rounded up
  uint unused0;
  uint unused1;
};

// One splat as the tile pass reads it: three RGBA32UI texels of a texel buffer (48 bytes).
// core/splat_math.glsl's set-up in float32, as splat.vert computes it (and the hardware model),
// with the columns the raster backend's point sprite or quad covers in the splat's rows. The
// tile pass reads texel 0 for every list entry, texel 1 for the pixels covered, texel 2 for
// ellipsoids in the plane mapping. (Texel fetches, not storage-buffer loads: llvmpipe gathers a
// texel for 8 lanes at once, but loads a storage buffer at a per-lane offset lane by lane,
// measured 5x slower per word; docs/rendering.md.)
struct TileSplat {
  uint columns;       // first and last covered column, 16 bits each (first | last << 16)
  float centerX;      // sub-pixel centre, pixels
  float centerY;
  float radius;       // sphere: screen radius R; ellipsoid: its bounding radius
  vec4 colorAlpha;    // straight colour, alpha after Eq. 12 or the filter's compensation
  float invDet;       // ellipsoid, plane mapping: 1 / det of the conic
  uint unused0;
  uint unused1;
  uint unused2;
};

// An ellipsoid's set-up, five RGBA32UI texels (80 bytes): the plane mapping's conic, the ray and
// exact mappings' whitened frame.
struct TileShape {
  vec4 t01;        // t0, t1
  vec4 t2Extra;    // t2, depth / focal, lambda_c
  vec4 awc;        // xyz
  vec4 ar;         // xyz
  vec4 ad;         // xyz
};

#ifdef __cplusplus
static_assert(sizeof(ComputeParams) == 16, "ComputeParams must match std430");
static_assert(sizeof(TileSplat) == 48, "TileSplat must match std430");
static_assert(sizeof(TileShape) == 80, "TileShape must match std430");
}  // namespace psplat::gpu
#endif

#endif

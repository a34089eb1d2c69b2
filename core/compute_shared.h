// One header for GLSL and C++: what the compute backend's two passes share with the CPU that
// bins the splats (engine/compute_renderer.cpp) and the hardware model that reproduces them
// (hwmodel/compute_model.cpp). shaders/splat_setup.comp writes one TileSplat (and, for
// ellipsoids, one TileShape) per drawn splat; shaders/splat_tiles.comp reads them per tile.
#ifndef PSPLAT_COMPUTE_SHARED_H
#define PSPLAT_COMPUTE_SHARED_H

#ifdef __cplusplus
#include <cstdint>
#include <glm/glm.hpp>
#include "core/splat_shared.h"
namespace psplat::gpu {
using ivec4 = glm::ivec4;
#endif

// Specialization constants beyond core/splat_shared.h's (ids 0-4).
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

// Descriptor bindings of both passes (set 0); every one is always written.
#define PSPLAT_CBINDING_SPLATS 0     // GpuSplat[], in draw order (as the raster backend uploads)
#define PSPLAT_CBINDING_SHAPES 1     // GpuShape[] (one stand-in record for spheres)
#define PSPLAT_CBINDING_FOOTPRINT 2  // the footprint tables, as the raster backend's
#define PSPLAT_CBINDING_PARAMS 3     // ComputeParams
#define PSPLAT_CBINDING_SETUP 4      // TileSplat[], written by the setup pass
#define PSPLAT_CBINDING_SETUP_SHAPES 5  // TileShape[] (ellipsoids; one stand-in record for spheres)
#define PSPLAT_CBINDING_TILES 6      // per tile: first list entry and count (uvec2 as 2 uints)
#define PSPLAT_CBINDING_LIST 7       // per tile, its splats' draw-order indices, in draw order
#define PSPLAT_CBINDING_PIXELS 8     // the packed output image, rows tightly packed, row 0 at the top
#define PSPLAT_CBINDING_SKIPPED 9    // under: per pixel, the list entries early termination skipped
#define PSPLAT_CBINDING_PATHS 10     // one bit per splat, set for the quad path (core/draw_order.h)
#define PSPLAT_CBINDING_ACCUMULATION 11  // per pixel float32 RGBA between passes (one record with one pass)
#define PSPLAT_CBINDING_COUNT 12

// List entries one tile pass walks per pixel: llvmpipe stops an invocation's loops after 65,535
// iterations in all, so longer lists take several passes (ComputeParams::passes).
#define PSPLAT_LIST_WINDOW 65000u

// Front-to-back early termination: a pixel whose transmittance 1 - alpha falls below this takes
// no more splats. What it leaves out adds at most this much to any premultiplied channel.
#define PSPLAT_UNDER_TERMINATION 0.0009765625  // 2^-10, under half a step of an 8-bit output

// Frame constants of the compute passes (std430, 32 bytes).
struct ComputeParams {
  uint splatCount;
  uint tilesX;
  uint tilesY;
  uint subpixelBits;  // the rasterizer's, whose coverage the tile pass reproduces: 8 on lavapipe
  uint passes;        // tile passes: the longest list over PSPLAT_LIST_WINDOW, rounded up
  uint unused0;
  uint unused1;
  uint unused2;
};

// One splat as the tile pass reads it (std430, 48 bytes): core/splat_math.glsl's set-up and the
// pixels the raster backend would cover, as lo <= (2i+1) 2^subpixelBits < hi per axis (the
// doubled sub-pixel units of hwmodel/splat_unit.h's VertexOutput).
struct TileSplat {
  vec4 colorAlpha;    // straight colour, alpha after Eq. 12 or the filter's compensation
  vec4 centerRadius;  // sub-pixel centre, screen radius, ellipsoid plane mapping: 1/det
  ivec4 coverage;     // loX, hiX, loY, hiY
};

// An ellipsoid's set-up (std430, 80 bytes): the plane mapping's conic, the ray and exact
// mappings' whitened frame.
struct TileShape {
  vec4 t01;        // t0, t1
  vec4 t2Extra;    // t2, depth / focal, lambda_c
  vec4 awc;        // xyz
  vec4 ar;         // xyz
  vec4 ad;         // xyz
};

#ifdef __cplusplus
static_assert(sizeof(ComputeParams) == 32, "ComputeParams must match std430");
static_assert(sizeof(TileSplat) == 48, "TileSplat must match std430");
static_assert(sizeof(TileShape) == 80, "TileShape must match std430");
}  // namespace psplat::gpu
#endif

#endif

// One header for GLSL and C++: what the compute backend's tile pass (shaders/splat_tiles.comp)
// reads from the CPU that sets up and bins the splats (core/tile_bins.h,
// engine/compute_renderer.cpp): one TileSplat (and, for ellipsoids, its shape texels) per drawn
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
// TILE_X x TILE_Y pixels, a whole number of bins.
#define PSPLAT_SPEC_COMPOSITE 5  // 0 over, 1 xray, 2 under (psplat/scene.h's Composite)
#define PSPLAT_SPEC_OUTPUT 6     // PSPLAT_OUTPUT_*: how the tile pass packs its pixels
#define PSPLAT_SPEC_TILE_X 7     // tile width = workgroup width, pixels
#define PSPLAT_SPEC_TILE_Y 8     // tile height
#define PSPLAT_SPEC_BIN_WIDTH 9  // bin width (its height is the bin's pixels / width)
#define PSPLAT_SPEC_BIN_PIXELS 10  // pixels per bin: 8, 16, 32 or 64
#define PSPLAT_SPEC_LAYERS 12      // 1: also the layers of core/layers.h (PSPLAT_CBINDING_LAYER*)

#define PSPLAT_COMPOSITE_OVER 0
#define PSPLAT_COMPOSITE_XRAY 1
#define PSPLAT_COMPOSITE_UNDER 2

// The target formats the tile pass packs to (app/headless.h's TargetFormat, in order).
#define PSPLAT_OUTPUT_RGBA8 0
#define PSPLAT_OUTPUT_RGBA16 1
#define PSPLAT_OUTPUT_RGBA16F 2
#define PSPLAT_OUTPUT_RGBA32F 3

// Descriptor bindings of the tile pass (set 0); every one is always written.
#define PSPLAT_CBINDING_FOOTPRINT 0     // texel buffer RG32F: the footprint tables, entries i and i + 1 in texel i
#define PSPLAT_CBINDING_PARAMS 1        // ComputeParams
#define PSPLAT_CBINDING_SPLATS 2        // texel buffer RGBA32UI: TileSplat[], by tile
#define PSPLAT_CBINDING_SHAPES 3        // texel buffer RGBA32UI: ellipsoids' shape texels (one stand-in for spheres)
#define PSPLAT_CBINDING_TILES 4         // per bin: first list entry, count
#define PSPLAT_CBINDING_LIST 5          // texel buffer R32UI (8-pixel bins) or RG32UI: per bin, its entries in draw order
#define PSPLAT_CBINDING_PIXELS 6        // the packed output image, rows tightly packed, row 0 at the top
#define PSPLAT_CBINDING_SKIPPED 7       // under: per pixel, the list entries early termination skipped
#define PSPLAT_CBINDING_ACCUMULATION 8  // per pixel float32 RGBA between passes (one record with one pass)
// The layers (core/layers.h; RenderSettings::layers), else a one-record stand-in each:
#define PSPLAT_CBINDING_LAYER_SPLATS 9  // texel buffer RGBA32UI: TileLayer[], at its TileSplat's slot
#define PSPLAT_CBINDING_LAYERS 10       // per pixel PSPLAT_LAYER_WORDS words: Z, N.xyz, id, the best a T, 0, 0
#define PSPLAT_CBINDING_COUNT 11
#define PSPLAT_LAYER_WORDS 8u

// Splats are binned per bin of 8, 16, 32 or 64 pixels (PSPLAT_SPEC_BIN_PIXELS), a rectangle of
// binWidth x binHeight, both powers of two: by default the device's subgroup size clamped to
// [8, 64] (engine/compute_renderer.h's binShapeForSubgroup), since a subgroup's lanes run
// consecutive invocations of a workgroup together and execute every entry of the list that any
// lane takes; the tile pass maps each bin's pixels to that many consecutive invocations. On
// llvmpipe a subgroup is one SIMD vector, 8 lanes of 32 bits in 256 bits. A bin is exact: each
// of its splats covers at least one of its pixels. docs/rendering.md measures the shapes.
#define PSPLAT_BIN_PIXELS 8u  // the smallest, lavapipe's: 4x2 (8x1, 2x4 selectable); 16 is 4x4, 32 8x4, 64 8x8
#define PSPLAT_BIN_WIDTH 4u   // the default shape of 8 pixels
#define PSPLAT_BIN_HEIGHT 2u
#define PSPLAT_BIN_PIXELS_MAX 64u

// A list entry names the record's slot and the rectangle of the bin's pixels the splat covers:
// its first and last column (log2 binWidth bits each), then its first and last row (log2
// binHeight bits each), 2 log2(bin pixels) bits in all. Bins of PSPLAT_BIN_PIXELS: one 32-bit
// word, the slot in its low PSPLAT_LIST_SLOT_BITS bits and the rectangle in the six above them
// (an R32UI texel). Larger bins: two words, the slot, then the rectangle (an RG32UI texel).
// core/tile_bins.h's writeListEntry writes both.
#define PSPLAT_LIST_SLOT_BITS 26u
#define PSPLAT_LIST_SLOT_MASK 0x3ffffffu

// List entries one tile pass walks per pixel: llvmpipe stops an invocation's loops after 65,535
// iterations in all, so longer lists take several passes (ComputeParams::passes).
#define PSPLAT_LIST_WINDOW 65000u

// Front-to-back early termination: a pixel whose transmittance 1 - alpha falls below this takes
// no more splats. What it leaves out adds at most this much to any premultiplied channel.
#define PSPLAT_UNDER_TERMINATION 0.0009765625  // 2^-10, under half a step of an 8-bit output

// Frame constants of the compute passes (std430, 16 bytes).
struct ComputeParams {
  uint binsX;   // bins per image row
  uint passes;  // tile passes: the longest list over PSPLAT_LIST_WINDOW, rounded up
  uint unused0;
  uint unused1;
};

// One splat as the tile pass reads it: two RGBA32UI texels of a texel buffer (32 bytes).
// core/splat_math.glsl's set-up in float32, as splat.vert computes it (and the hardware model).
// The tile pass reads both for every list entry, and an ellipsoid's shape texels too. (Texel
// fetches, not storage-buffer loads: llvmpipe gathers a texel for 8 lanes at once, but loads a
// storage buffer at a per-lane offset lane by lane, measured 5x slower per word;
// docs/rendering.md.)
struct TileSplat {
  float centerX;      // sub-pixel centre, pixels
  float centerY;
  float shape0;       // sphere: screen radius R; ellipsoid: t0.x of the plane mapping's conic
  float shape1;       // sphere: unused; ellipsoid: t0.y
  vec4 colorAlpha;    // straight colour, alpha after Eq. 12 or the filter's compensation
};

// One splat's layer values (core/layers.h), rounded once from float64: two RGBA32UI texels.
// Between tile passes a pixel's record of PSPLAT_CBINDING_LAYERS holds the running sums
// (depth a T, normal a T), the id and the best contribution; the last pass writes Z in place of
// the first sum.
struct TileLayer {
  float depth;   // the centre's depth along the view axis
  float normalX, normalY, normalZ;  // unit, facing the eye, or zero
  uint id;       // the splat's index in the scene
  uint unused0, unused1, unused2;
};

// An ellipsoid's further set-up, RGBA32UI texels after its TileSplat's: in the plane mapping one,
// (t1, t2), the rest of the conic, whose 1 / det the tile pass recomputes
// (conicInverseDeterminant: one texel fewer to fetch per entry); in the ray and exact mappings
// four, (depth / focal, lambda_c, 0, 0) and the whitened frame's A w_c, A right, A down.
#define PSPLAT_SHAPE_TEXELS_PLANE 1
#define PSPLAT_SHAPE_TEXELS_WHITENED 4

#ifdef __cplusplus
static_assert(sizeof(ComputeParams) == 16, "ComputeParams must match std430");
static_assert(sizeof(TileSplat) == 32, "TileSplat must match std430");
static_assert(sizeof(TileLayer) == 32, "TileLayer must be two texels");
}  // namespace psplat::gpu
#endif

#endif

// The compute backend's CPU side (no Vulkan): each drawn splat's float32 set-up, exactly as the
// raster backend's vertex stage computes it (core/splat_math.glsl), the pixels the raster
// backend's point sprite or quad covers (lavapipe's rules, as the hardware model states them:
// hwmodel/splat_unit.h), and the bins: per row of PSPLAT_BIN_WIDTH pixels, the splats that
// cover any of them, in draw order (a stable counting sort by bin of the draw order, so every
// list keeps the draw order's depth order without sorting again).
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "core/compute_shared.h"
#include "core/splat_math.h"
#include "core/splat_shared.h"

namespace psplat {

// An inclusive pixel range, clipped to the image; empty when x0 > x1 or y0 > y1.
struct PixelBox {
  std::int32_t x0 = 0, y0 = 0, x1 = -1, y1 = -1;
  bool empty() const { return x0 > x1 || y0 > y1; }
};

// What the rasterizer does with a splat's sprite (quad = false: a point of size 2 cover at the
// centre, clamped to [1, maxPointSize]) or quad ([c - cover, c + cover]^2, two triangles): the
// vertex stage's clip coordinate and the viewport transform back, snapped to
// 2^-subpixelBits pixel with ties away from zero, the top-left rule.
PixelBox coveredPixels(const f32::SplatSetup& setup, bool quad, const f32::SplatFrame& frame, int subpixelBits,
                       float maxPointSize);

// The inputs of one frame's splats, in draw order, as the raster backend uploads them:
// input(n, splat, shape) fills splat n's (and for ellipsoids its shape) and returns whether the
// draw order chose the quad path for it. Called from several threads at once.
struct TileInputs {
  std::function<bool(std::size_t, gpu::GpuSplat&, gpu::GpuShape&)> input;
  std::size_t count = 0;
  gpu::FrameParams params{};
  bool ellipsoids = false;
  std::uint32_t aa = 0, mapping = 0;
  int subpixelBits = 8;
  float maxPointSize = 255.0f;
};

// Set up every splat: its TileSplat (and TileShape for ellipsoids) and its covered pixels, on
// `threads` threads (0: all cores). `shapes` may be null for spheres.
void setUpTileSplats(const TileInputs& in, gpu::TileSplat* splats, gpu::TileShape* shapes, PixelBox* covered,
                     unsigned threads = 0);

struct TileBins {
  std::uint32_t binWidth = PSPLAT_BIN_WIDTH;
  std::uint32_t binsX = 0, rows = 0;
  std::vector<std::uint32_t> ranges;   // per bin (row-major): first list entry, count
  std::vector<std::uint32_t> list;     // record slots, bin by bin, each bin's in draw order
  std::size_t entries = 0;             // list length (in bins.list or the caller's storage)
  // Where each splat's record goes (kNoSlot for splats that cover no pixel): ordered by the
  // screen tile of its first covered pixel, and by draw order within a tile, so that the splats
  // one workgroup reads lie together in memory. (In draw order they are scattered over the whole
  // record array, and the tile pass measured 3x slower, waiting for memory.)
  std::vector<std::uint32_t> slot;
  std::uint32_t records = 0;
  std::uint64_t pixelEvaluations = 0;  // sum over bins of list length x the bin's pixels
  std::uint32_t longestList = 0;
};

constexpr std::uint32_t kNoSlot = 0xffffffffu;

// Bin `covered` (in draw order) into rows of binWidth pixels over a width x height image, and
// place the records by tiles of tileWidth x tileHeight pixels (the tile pass's workgroups). The
// list goes where listStorage(entries) says (the caller's upload buffer, say), or into
// bins.list when it is empty; rows are binned on `threads` threads (0: all cores).
void binSplats(const std::vector<PixelBox>& covered, std::uint32_t width, std::uint32_t height,
               std::uint32_t binWidth, std::uint32_t tileWidth, std::uint32_t tileHeight, TileBins& bins,
               const std::function<std::uint32_t*(std::size_t)>& listStorage = {}, unsigned threads = 0);

}  // namespace psplat

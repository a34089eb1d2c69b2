// Binning for the compute backend: which screen tiles each drawn splat may cover, and per tile
// the list of its splats in draw order (a stable counting sort by tile of the draw order, so
// every list keeps the draw order's depth order without sorting again). No Vulkan.
#pragma once

#include <cstdint>
#include <vector>

#include "core/splat_math.h"
#include "core/splat_shared.h"

namespace psplat {

// An inclusive pixel range; empty when x0 > x1 or y0 > y1.
struct PixelBox {
  std::int32_t x0 = 0, y0 = 0, x1 = -1, y1 = -1;
};

// The pixels a splat's sprite or quad can cover, from core/splat_math.glsl's float32 set-up (the
// values the GPU's set-up computes): its centre +- its cover, widened by one pixel for the
// rasterizer's snapping and the smallest point, clamped to the image. Conservative: a pixel
// outside it is one the raster backend does not shade.
PixelBox coverBox(const f32::SplatSetup& setup, std::uint32_t width, std::uint32_t height);

// The same for splats n = 0..count-1 as uploaded (GpuSplat, GpuShape for ellipsoids), on
// `threads` threads (0: all cores).
std::vector<PixelBox> coverBoxes(const gpu::GpuSplat* splats, const gpu::GpuShape* shapes, std::size_t count,
                                 const gpu::FrameParams& params, bool ellipsoids, std::uint32_t aa,
                                 std::uint32_t mapping, unsigned threads = 0);

struct TileBins {
  std::uint32_t tileWidth = 16, tileHeight = 16;
  std::uint32_t tilesX = 0, tilesY = 0;
  std::vector<std::uint32_t> ranges;  // per tile (row-major): first list entry, count
  std::vector<std::uint32_t> list;    // splat indices (into the boxes' order), tile by tile
  std::uint64_t pixelEvaluations = 0; // sum over tiles of list length x the tile's pixels in the image
};

// Bin `boxes` (in draw order) into tiles of tileWidth x tileHeight pixels over a width x height
// image. Every tile's list is in draw order.
void binSplats(const std::vector<PixelBox>& boxes, std::uint32_t width, std::uint32_t height, std::uint32_t tileWidth,
               std::uint32_t tileHeight, TileBins& bins);

}  // namespace psplat

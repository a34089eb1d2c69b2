#include "core/tile_bins.h"

#include <algorithm>
#include <cmath>
#include <thread>

#include "core/primitive.h"

namespace psplat {

PixelBox coverBox(const f32::SplatSetup& setup, std::uint32_t width, std::uint32_t height) {
  PixelBox box;
  const double cx = setup.center.x, cy = setup.center.y;
  const double reach = std::max(double(setup.cover), 0.5) + 1.0;
  if (!(std::isfinite(cx) && std::isfinite(cy) && std::isfinite(reach))) {
    // No finite bound: every tile (the tile pass's own coverage test decides).
    box = {0, 0, std::int32_t(width) - 1, std::int32_t(height) - 1};
    return box;
  }
  // Pixel i's centre is i + 0.5; a centre in [c - reach, c + reach] has i in this range.
  auto lo = [](double v, std::uint32_t size) { return std::int32_t(std::clamp(std::ceil(v - 0.5), -1.0, double(size))); };
  auto hi = [](double v, std::uint32_t size) { return std::int32_t(std::clamp(std::floor(v - 0.5), -1.0, double(size))); };
  box.x0 = std::max(lo(cx - reach, width), 0);
  box.x1 = std::min(hi(cx + reach, width), std::int32_t(width) - 1);
  box.y0 = std::max(lo(cy - reach, height), 0);
  box.y1 = std::min(hi(cy + reach, height), std::int32_t(height) - 1);
  return box;
}

std::vector<PixelBox> coverBoxes(const gpu::GpuSplat* splats, const gpu::GpuShape* shapes, std::size_t count,
                                 const gpu::FrameParams& params, bool ellipsoids, std::uint32_t aa,
                                 std::uint32_t mapping, unsigned threads) {
  std::vector<PixelBox> boxes(count);
  const f32::SplatFrame frame = splatFrame32(params);
  const std::uint32_t width = std::uint32_t(params.viewport.x), height = std::uint32_t(params.viewport.y);
  auto work = [&](std::size_t begin, std::size_t end) {
    for (std::size_t n = begin; n < end; ++n) {
      const glm::vec3 rel(splats[n].relPosition);
      f32::SplatSetup setup;
      if (ellipsoids) {
        const gpu::GpuShape& g = shapes[n];
        setup = f32::setupEllipsoid(rel, glm::vec3(g.axis[0]), glm::vec3(g.axis[1]), glm::vec3(g.axis[2]),
                                    glm::vec3(g.axis[0].w, g.axis[1].w, g.axis[2].w), frame, aa, mapping);
      } else {
        setup = f32::setupSphere(rel, splats[n].relPosition.w, frame, aa, mapping);
      }
      boxes[n] = coverBox(setup, width, height);
    }
  };
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = unsigned(std::clamp<std::size_t>(count / 20000, 1, threads));
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work, count * t / threads, count * (t + 1) / threads);
  work(0, count / threads);
  for (auto& t : pool) t.join();
  return boxes;
}

void binSplats(const std::vector<PixelBox>& boxes, std::uint32_t width, std::uint32_t height, std::uint32_t tileWidth,
               std::uint32_t tileHeight, TileBins& bins) {
  bins.tileWidth = tileWidth;
  bins.tileHeight = tileHeight;
  bins.tilesX = (width + tileWidth - 1) / tileWidth;
  bins.tilesY = (height + tileHeight - 1) / tileHeight;
  const std::size_t tiles = std::size_t(bins.tilesX) * bins.tilesY;
  // Counting sort by tile, stable: count, prefix sum, then place in draw order.
  std::vector<std::uint32_t> counts(tiles + 1, 0);
  for (const PixelBox& b : boxes) {
    if (b.x0 > b.x1 || b.y0 > b.y1) continue;
    for (std::uint32_t ty = std::uint32_t(b.y0) / tileHeight; ty <= std::uint32_t(b.y1) / tileHeight; ++ty)
      for (std::uint32_t tx = std::uint32_t(b.x0) / tileWidth; tx <= std::uint32_t(b.x1) / tileWidth; ++tx)
        ++counts[std::size_t(ty) * bins.tilesX + tx];
  }
  bins.ranges.assign(2 * tiles, 0);
  std::uint64_t total = 0;
  bins.pixelEvaluations = 0;
  for (std::size_t t = 0; t < tiles; ++t) {
    bins.ranges[2 * t] = std::uint32_t(total);
    bins.ranges[2 * t + 1] = counts[t];
    const std::uint32_t tx = std::uint32_t(t % bins.tilesX), ty = std::uint32_t(t / bins.tilesX);
    const std::uint64_t pixels = std::uint64_t(std::min(tileWidth, width - tx * tileWidth)) *
                                 std::min(tileHeight, height - ty * tileHeight);
    bins.pixelEvaluations += pixels * counts[t];
    counts[t] = std::uint32_t(total);  // now the next free slot
    total += bins.ranges[2 * t + 1];
  }
  bins.list.resize(total);
  for (std::size_t n = 0; n < boxes.size(); ++n) {
    const PixelBox& b = boxes[n];
    if (b.x0 > b.x1 || b.y0 > b.y1) continue;
    for (std::uint32_t ty = std::uint32_t(b.y0) / tileHeight; ty <= std::uint32_t(b.y1) / tileHeight; ++ty)
      for (std::uint32_t tx = std::uint32_t(b.x0) / tileWidth; tx <= std::uint32_t(b.x1) / tileWidth; ++tx)
        bins.list[counts[std::size_t(ty) * bins.tilesX + tx]++] = std::uint32_t(n);
  }
}

}  // namespace psplat

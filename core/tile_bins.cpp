#include "core/tile_bins.h"

#include <algorithm>
#include <cmath>
#include <thread>
#include <utility>

#include "core/primitive.h"

namespace psplat {
namespace {

// Round to the 2^-bits grid, ties away from zero: lavapipe's fixed-point conversion.
std::int64_t snapToSubpixel(float x, int bits) { return std::int64_t(std::round(double(x) * double(std::int64_t(1) << bits))); }

// The vertex stage's clip coordinate (position / size * 2 - 1) and the viewport transform back.
std::int64_t snappedWindowCoordinate(float position, float size, int bits) {
  const float scaled = position / size;
  const float ndc = scaled * 2.0f - 1.0f;
  const float half = size * 0.5f;
  const float product = ndc * half;
  const float window = product + half;
  return snapToSubpixel(window, bits);
}

std::int64_t ceilDiv(std::int64_t a, std::int64_t b) { return a >= 0 ? (a + b - 1) / b : -((-a) / b); }

// Pixels i with lo <= (2i + 1) 2^bits < hi (doubled sub-pixel units), clipped to [0, size).
void coveredRange(std::int64_t lo, std::int64_t hi, int bits, std::uint32_t size, std::int32_t& first,
                  std::int32_t& last) {
  const std::int64_t unit = std::int64_t(1) << bits;
  const std::int64_t a = ceilDiv(lo - unit, 2 * unit), b = ceilDiv(hi - unit, 2 * unit) - 1;
  first = std::int32_t(std::clamp<std::int64_t>(a, 0, size));
  last = std::int32_t(std::clamp<std::int64_t>(b, -1, std::int64_t(size) - 1));
}

}  // namespace

PixelBox coveredPixels(const f32::SplatSetup& setup, bool quad, const f32::SplatFrame& frame, int bits,
                       float maxPointSize) {
  const float cx = setup.center.x, cy = setup.center.y, cover = setup.cover;
  const float width = frame.width, height = frame.height;
  PixelBox box;
  if (!(std::isfinite(cx) && std::isfinite(cy) && std::isfinite(cover))) return box;
  std::int64_t loX, hiX, loY, hiY;
  if (!quad) {
    const float size = 2.0f * cover;
    const std::int64_t s = snapToSubpixel(std::clamp(size, 1.0f, maxPointSize), bits);
    const std::int64_t sx = snappedWindowCoordinate(cx, width, bits), sy = snappedWindowCoordinate(cy, height, bits);
    loX = 2 * sx - s, hiX = 2 * sx + s, loY = 2 * sy - s, hiY = 2 * sy + s;
  } else {
    const float x0 = cx + -1.0f * cover, x1 = cx + 1.0f * cover;
    const float y0 = cy + -1.0f * cover, y1 = cy + 1.0f * cover;
    loX = 2 * snappedWindowCoordinate(x0, width, bits), hiX = 2 * snappedWindowCoordinate(x1, width, bits);
    loY = 2 * snappedWindowCoordinate(y0, height, bits), hiY = 2 * snappedWindowCoordinate(y1, height, bits);
  }
  coveredRange(loX, hiX, bits, std::uint32_t(width), box.x0, box.x1);
  coveredRange(loY, hiY, bits, std::uint32_t(height), box.y0, box.y1);
  return box;
}

void setUpTileSplats(const TileInputs& in, gpu::TileSplat* splats, gpu::TileShape* shapes, PixelBox* covered,
                     unsigned threads) {
  const f32::SplatFrame frame = splatFrame32(in.params);
  auto work = [&](std::size_t begin, std::size_t end) {
    gpu::GpuSplat s;
    gpu::GpuShape g;
    for (std::size_t n = begin; n < end; ++n) {
      const bool quad = in.input(n, s, g);
      const glm::vec3 rel(s.relPosition);
      f32::SplatSetup setup;
      if (in.ellipsoids) {
        setup = f32::setupEllipsoid(rel, glm::vec3(g.axis[0]), glm::vec3(g.axis[1]), glm::vec3(g.axis[2]),
                                    glm::vec3(g.axis[0].w, g.axis[1].w, g.axis[2].w), frame, in.aa, in.mapping);
      } else {
        setup = f32::setupSphere(rel, s.relPosition.w, frame, in.aa, in.mapping);
      }
      const float alpha = s.colorAlpha.a * setup.alphaScale;  // splat.vert's outColor.a
      const PixelBox box = coveredPixels(setup, quad, frame, in.subpixelBits, in.maxPointSize);
      covered[n] = box;
      gpu::TileSplat& t = splats[n];
      t.columns = box.empty() ? 0u : std::uint32_t(box.x0) | (std::uint32_t(box.x1) << 16);
      t.centerX = setup.center.x;
      t.centerY = setup.center.y;
      t.radius = setup.radius;
      t.colorAlpha = glm::vec4(glm::vec3(s.colorAlpha), alpha);
      t.invDet = setup.invDet;
      t.unused0 = t.unused1 = t.unused2 = 0;
      if (in.ellipsoids) {
        gpu::TileShape& e = shapes[n];
        e.t01 = glm::vec4(setup.t0, setup.t1);
        e.t2Extra = glm::vec4(setup.t2, setup.depthOverFocal, setup.lambdaC);
        e.awc = glm::vec4(setup.awc, 0.0f);
        e.ar = glm::vec4(setup.ar, 0.0f);
        e.ad = glm::vec4(setup.ad, 0.0f);
      }
    }
  };
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = unsigned(std::clamp<std::size_t>(in.count / 20000, 1, threads));
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work, in.count * t / threads, in.count * (t + 1) / threads);
  work(0, in.count / threads);
  for (auto& t : pool) t.join();
}

void binSplats(const std::vector<PixelBox>& covered, std::uint32_t width, std::uint32_t height,
               std::uint32_t binWidth, std::uint32_t tileWidth, std::uint32_t tileHeight, TileBins& bins,
               const std::function<std::uint32_t*(std::size_t)>& listStorage, unsigned threads) {
  // Record slots: a stable counting sort by the tile of the first covered pixel.
  const std::uint32_t tilesX = (width + tileWidth - 1) / tileWidth, tilesY = (height + tileHeight - 1) / tileHeight;
  {
    std::vector<std::uint32_t> start(std::size_t(tilesX) * tilesY + 1, 0);
    for (const PixelBox& b : covered)
      if (!b.empty()) ++start[std::size_t(std::uint32_t(b.y0) / tileHeight) * tilesX + std::uint32_t(b.x0) / tileWidth];
    std::uint32_t total = 0;
    for (std::uint32_t& s : start) total += std::exchange(s, total);
    bins.records = total;
    bins.slot.resize(covered.size());
    for (std::size_t n = 0; n < covered.size(); ++n) {
      const PixelBox& b = covered[n];
      bins.slot[n] = b.empty() ? kNoSlot
                               : start[std::size_t(std::uint32_t(b.y0) / tileHeight) * tilesX + std::uint32_t(b.x0) / tileWidth]++;
    }
  }
  bins.binWidth = binWidth;
  bins.binsX = (width + binWidth - 1) / binWidth;
  bins.rows = height;
  const std::size_t count = std::size_t(bins.binsX) * bins.rows;
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = unsigned(std::clamp<std::size_t>(covered.size() / 20000, 1, std::min<std::size_t>(threads, height)));
  // Each thread bins its own band of rows, visiting every splat in draw order: the bands' bins
  // are disjoint, so the result does not depend on the number of threads.
  auto band = [&](unsigned t) {
    return std::pair<std::int32_t, std::int32_t>(std::int32_t(std::size_t(height) * t / threads),
                                                 std::int32_t(std::size_t(height) * (t + 1) / threads) - 1);
  };
  auto parallel = [&](auto&& work) {
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work, t);
    work(0u);
    for (auto& th : pool) th.join();
  };
  // Counting sort by bin, stable: count, prefix sum, then place in draw order.
  std::vector<std::uint32_t> next(count, 0);
  parallel([&](unsigned t) {
    const auto [r0, r1] = band(t);
    for (const PixelBox& b : covered) {
      if (b.empty() || b.y1 < r0 || b.y0 > r1) continue;
      const std::uint32_t bx0 = std::uint32_t(b.x0) / binWidth, bx1 = std::uint32_t(b.x1) / binWidth;
      for (std::int32_t y = std::max(b.y0, r0); y <= std::min(b.y1, r1); ++y) {
        std::uint32_t* row = &next[std::size_t(y) * bins.binsX];
        for (std::uint32_t bx = bx0; bx <= bx1; ++bx) ++row[bx];
      }
    }
  });
  bins.ranges.resize(2 * count);
  std::uint64_t total = 0;
  bins.pixelEvaluations = 0;
  bins.longestList = 0;
  for (std::size_t t = 0; t < count; ++t) {
    const std::uint32_t n = next[t];
    bins.ranges[2 * t] = std::uint32_t(total);
    bins.ranges[2 * t + 1] = n;
    const std::uint32_t bx = std::uint32_t(t % bins.binsX);
    bins.pixelEvaluations += std::uint64_t(std::min(binWidth, width - bx * binWidth)) * n;
    bins.longestList = std::max(bins.longestList, n);
    next[t] = std::uint32_t(total);
    total += n;
  }
  bins.entries = total;
  std::uint32_t* list = nullptr;
  if (listStorage) {
    bins.list.clear();
    list = listStorage(total);
  } else {
    bins.list.resize(total);
    list = bins.list.data();
  }
  parallel([&](unsigned t) {
    const auto [r0, r1] = band(t);
    for (std::size_t n = 0; n < covered.size(); ++n) {
      const PixelBox& b = covered[n];
      if (b.empty() || b.y1 < r0 || b.y0 > r1) continue;
      const std::uint32_t bx0 = std::uint32_t(b.x0) / binWidth, bx1 = std::uint32_t(b.x1) / binWidth;
      const std::uint32_t slot = bins.slot[n];
      for (std::int32_t y = std::max(b.y0, r0); y <= std::min(b.y1, r1); ++y) {
        std::uint32_t* row = &next[std::size_t(y) * bins.binsX];
        for (std::uint32_t bx = bx0; bx <= bx1; ++bx) list[row[bx]++] = slot;
      }
    }
  });
}

}  // namespace psplat

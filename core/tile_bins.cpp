#include "core/tile_bins.h"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <string>

#include "core/parallel.h"
#include "core/primitive.h"
#include "core/raster_rules.h"
#include "model/error.h"

namespace psplat {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

}  // namespace

PixelBox coveredPixels(const f32::SplatSetup& setup, bool quad, const f32::SplatFrame& frame, int bits,
                       float maxPointSize) {
  PixelBox box;
  if (!(std::isfinite(setup.center.x) && std::isfinite(setup.center.y) && std::isfinite(setup.cover))) return box;
  const SpriteCoverage c = spriteCoverage(setup, quad, frame.width, frame.height, bits, maxPointSize);
  // The covered range, clipped to the image.
  auto clipped = [&](std::int64_t lo, std::int64_t hi, float size, std::int32_t& first, std::int32_t& last) {
    std::int64_t a, b;
    coveredRange(lo, hi, bits, a, b);
    first = std::int32_t(std::clamp<std::int64_t>(a, 0, std::int64_t(size)));
    last = std::int32_t(std::clamp<std::int64_t>(b, -1, std::int64_t(size) - 1));
  };
  clipped(c.loX, c.hiX, frame.width, box.x0, box.x1);
  clipped(c.loY, c.hiY, frame.height, box.y0, box.y1);
  return box;
}

void TileBinner::run(const TileInputs& in, const BinLayout& layout, const TileStorage& storage, TileBins& bins,
                     unsigned threads) {
  const auto start = Clock::now();
  const std::size_t n = in.entries->size();
  const Scene& scene = *in.scene;
  const std::vector<DrawOrderEntry>& entries = *in.entries;
  const f32::SplatFrame frame = splatFrame32(in.params);
  const std::uint32_t binW = layout.binWidth, binH = layout.binHeight;
  const std::uint32_t binsX = layout.binsX(), binsY = layout.binsY();
  const std::uint32_t tilesX = (layout.width + layout.tileWidth - 1) / layout.tileWidth;
  const std::uint32_t tilesY = (layout.height + layout.tileHeight - 1) / layout.tileHeight;
  const std::size_t tileCount = std::size_t(tilesX) * tilesY, binCount = std::size_t(binsX) * binsY;
  const int columnBits = std::countr_zero(binW), rowBits = std::countr_zero(binH);
  // No division per splat: bin sides are powers of two (shifts), and tiles come from a table per
  // column and per row.
  tileOfColumn_.resize(layout.width);
  tileOfRow_.resize(layout.height);
  for (std::uint32_t x = 0; x < layout.width; ++x) tileOfColumn_[x] = x / layout.tileWidth;
  for (std::uint32_t y = 0; y < layout.height; ++y) tileOfRow_[y] = y / layout.tileHeight * tilesX;
  const std::uint32_t* tileOfColumn = tileOfColumn_.data();
  const std::uint32_t* tileOfRow = tileOfRow_.data();

  threads = partsFor(n, 20000, int(threads));
  covered_.resize(n);
  records_.resize(n);
  const std::size_t shapeTexels = !in.ellipsoids                                      ? 0
                                  : in.mapping == std::uint32_t(FootprintMode::Plane) ? PSPLAT_SHAPE_TEXELS_PLANE
                                                                                      : PSPLAT_SHAPE_TEXELS_WHITENED;
  shapes_.resize(n * shapeTexels);
  tileCounts_.assign(tileCount * threads, 0);
  binCounts_.assign(binCount * threads, 0);

  // 1. Each chunk: set up its splats as splat.vert does, find their pixels, count per tile and bin.
  parallelFor(threads, [&](unsigned t) {
    const auto [begin, end] = partOf(n, t, threads);
    std::uint32_t* tiles = &tileCounts_[tileCount * t];
    std::uint32_t* binCounts = &binCounts_[binCount * t];
    // The draw order visits the scene at random, and the gather waits for memory: fetch ahead,
    // both cache lines a splat can straddle.
    constexpr std::size_t kAhead = 24;
    for (std::size_t i = begin; i < end; ++i) {
      if (i + kAhead < end) {
        const std::uint32_t ahead = entries[i + kAhead].index;
        const char* splat = reinterpret_cast<const char*>(&scene.splats[ahead]);
        __builtin_prefetch(splat);
        __builtin_prefetch(splat + sizeof(Splat) - 1);
        if (in.ellipsoids) {
          const char* shape = reinterpret_cast<const char*>(&scene.shapes[ahead]);
          __builtin_prefetch(shape);
          __builtin_prefetch(shape + sizeof(SplatShape) - 1);
        }
      }
      const DrawOrderEntry& entry = entries[i];
      gpu::GpuSplat s = gpuSplat(scene, entry.index, in.view);
      if (entry.atK) s.colorAlpha = glm::vec4(in.kColour, 1.0f);
      const glm::vec3 rel(s.relPosition);
      f32::SplatSetup setup;
      if (in.ellipsoids) {
        const gpu::GpuShape g = gpuShape(scene, entry.index);
        setup = f32::setupEllipsoid(rel, glm::vec3(g.axis[0]), glm::vec3(g.axis[1]), glm::vec3(g.axis[2]),
                                    glm::vec3(g.axis[0].w, g.axis[1].w, g.axis[2].w), frame, in.aa, in.mapping);
        glm::vec4* e = &shapes_[i * shapeTexels];  // compute_shared.h's shape texels
        if (in.mapping == std::uint32_t(FootprintMode::Plane)) {
          e[0] = glm::vec4(setup.t1, setup.t2);
        } else {
          e[0] = glm::vec4(setup.depthOverFocal, setup.lambdaC, 0.0f, 0.0f);
          e[1] = glm::vec4(setup.awc, 0.0f);
          e[2] = glm::vec4(setup.ar, 0.0f);
          e[3] = glm::vec4(setup.ad, 0.0f);
        }
      } else {
        setup = f32::setupSphere(rel, s.relPosition.w, frame, in.aa, in.mapping);
      }
      const float alpha = s.colorAlpha.a * setup.alphaScale;  // splat.vert's outColor.a
      const PixelBox box =
          coveredPixels(setup, entry.path == DrawPath::Quad, frame, in.subpixelBits, in.maxPointSize);
      covered_[i] = box;
      const glm::vec2 shape = in.ellipsoids ? setup.t0 : glm::vec2(setup.radius, 0.0f);
      records_[i] = {setup.center.x, setup.center.y, shape.x, shape.y, glm::vec4(glm::vec3(s.colorAlpha), alpha)};
      if (box.empty()) continue;
      ++tiles[tileOfRow[box.y0] + tileOfColumn[box.x0]];
      const std::uint32_t bx0 = std::uint32_t(box.x0) >> columnBits, bx1 = std::uint32_t(box.x1) >> columnBits;
      const std::uint32_t by1 = std::uint32_t(box.y1) >> rowBits;
      for (std::uint32_t by = std::uint32_t(box.y0) >> rowBits; by <= by1; ++by) {
        std::uint32_t* row = binCounts + std::size_t(by) * binsX;
        for (std::uint32_t bx = bx0; bx <= bx1; ++bx) ++row[bx];
      }
    }
  });
  bins.setupMs = msSince(start);
  const auto binStart = Clock::now();

  // 2. Prefix sums over tiles and bins, chunk by chunk: where each chunk writes.
  std::uint32_t records = 0;
  for (std::size_t tile = 0; tile < tileCount; ++tile)
    for (unsigned t = 0; t < threads; ++t) records += std::exchange(tileCounts_[tileCount * t + tile], records);
  if (records > PSPLAT_LIST_SLOT_MASK + 1u)
    throw Error("the compute backend draws at most " + std::to_string(PSPLAT_LIST_SLOT_MASK + 1u) +
                " splats that cover pixels in one frame, and this frame has " + std::to_string(records) +
                "; draw it with the raster backend (RenderSettings::backend = Backend::Raster)");
  bins.layout = layout;
  bins.records = records;
  bins.ranges.resize(2 * binCount);
  bins.pixelEvaluations = 0;
  bins.longestList = 0;
  std::uint64_t total = 0;
  for (std::size_t b = 0; b < binCount; ++b) {
    const std::uint64_t first = total;
    for (unsigned t = 0; t < threads; ++t) total += std::exchange(binCounts_[binCount * t + b], std::uint32_t(total));
    const std::uint32_t count = std::uint32_t(total - first);
    bins.ranges[2 * b] = std::uint32_t(first);
    bins.ranges[2 * b + 1] = count;
    const std::uint32_t bx = std::uint32_t(b % binsX), by = std::uint32_t(b / binsX);  // once per bin
    const std::uint64_t pixels = std::uint64_t(std::min(binW, layout.width - bx * binW)) *
                                 std::min(binH, layout.height - by * binH);
    bins.pixelEvaluations += pixels * count;
    bins.longestList = std::max(bins.longestList, count);
  }
  if (total > 0xffffffffu)
    throw Error("the compute backend's bin lists would hold " + std::to_string(total) +
                " entries in one frame, more than 2^32; draw it with the raster backend "
                "(RenderSettings::backend = Backend::Raster)");
  bins.entries = total;
  gpu::TileSplat* outRecords = storage.records(records);
  glm::vec4* outShapes = shapeTexels ? storage.shapes(records * shapeTexels) : nullptr;
  std::uint32_t* list = storage.list(total * layout.listWords());

  // 3. Each chunk writes its records and list entries where the prefix sums put them.
  parallelFor(threads, [&](unsigned t) {
    const auto [begin, end] = partOf(n, t, threads);
    std::uint32_t* tiles = &tileCounts_[tileCount * t];
    std::uint32_t* next = &binCounts_[binCount * t];
    const std::uint32_t words = layout.listWords();
    for (std::size_t i = begin; i < end; ++i) {
      const PixelBox b = covered_[i];
      if (b.empty()) continue;
      const std::uint32_t slot = tiles[tileOfRow[b.y0] + tileOfColumn[b.x0]]++;
      outRecords[slot] = records_[i];
      for (std::size_t k = 0; k < shapeTexels; ++k) outShapes[slot * shapeTexels + k] = shapes_[i * shapeTexels + k];
      const std::uint32_t x0 = std::uint32_t(b.x0), x1 = std::uint32_t(b.x1);
      const std::uint32_t y0 = std::uint32_t(b.y0), y1 = std::uint32_t(b.y1);
      const std::uint32_t bx0 = x0 >> columnBits, bx1 = x1 >> columnBits, by0 = y0 >> rowBits, by1 = y1 >> rowBits;
      for (std::uint32_t by = by0; by <= by1; ++by) {
        // The rows of this bin the splat covers, then per bin its columns.
        const std::uint32_t r0 = by == by0 ? y0 & (binH - 1) : 0, r1 = by == by1 ? y1 & (binH - 1) : binH - 1;
        const std::uint32_t rows = (r0 | (r1 << rowBits)) << (2 * columnBits);
        std::uint32_t* row = next + std::size_t(by) * binsX;
        for (std::uint32_t bx = bx0; bx <= bx1; ++bx) {
          const std::uint32_t c0 = bx == bx0 ? x0 & (binW - 1) : 0, c1 = bx == bx1 ? x1 & (binW - 1) : binW - 1;
          writeListEntry(list, row[bx]++, slot, rows | c0 | (c1 << columnBits), words);
        }
      }
    }
  });
  bins.binMs = msSince(binStart);
}

}  // namespace psplat

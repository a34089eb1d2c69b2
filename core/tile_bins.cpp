#include "core/tile_bins.h"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstring>
#include <string>

#include "core/layers.h"
#include "core/parallel.h"
#include "core/primitive.h"
#include "core/radix_sort.h"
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

namespace {

// Flags of a BinEntry's slot, above the record's slot (at most PSPLAT_LIST_SLOT_BITS bits).
constexpr std::uint32_t kBinEntryQuad = 1u << 31, kBinEntryAtK = 1u << 30;
constexpr std::uint32_t kBinEntrySlot = PSPLAT_LIST_SLOT_MASK;

struct EntryKey {
  std::uint64_t operator()(const BinEntry& e) const { return (std::uint64_t(e.keyHigh) << 32) | e.keyLow; }
};

// One splat as splat.vert sets it up.
struct SetUp {
  gpu::TileSplat record;
  f32::SplatSetup setup;
};

void setUp(const TileInputs& in, const f32::SplatFrame& frame, std::size_t i, bool atK, SetUp& out) {
  const Scene& scene = *in.scene;
  gpu::GpuSplat s = gpuSplat(scene, i, in.frame->view);
  const glm::vec3 rel(s.relPosition);
  if (in.frame->viewColour)  // splat.vert's view-dependent colour, then the line at k over it
    s.colorAlpha = glm::vec4(viewColour32(scene, i, rel, in.frame->shDegree), s.colorAlpha.a);
  if (atK) s.colorAlpha = glm::vec4(in.kColour, 1.0f);
  f32::SplatSetup& setup = out.setup;
  if (in.ellipsoids) {
    const gpu::GpuShape g = gpuShape(scene, i);
    setup = f32::setupEllipsoid(rel, glm::vec3(g.axis[0]), glm::vec3(g.axis[1]), glm::vec3(g.axis[2]),
                                glm::vec3(g.axis[0].w, g.axis[1].w, g.axis[2].w), frame, in.aa, in.mapping);
  } else {
    setup = f32::setupSphere(rel, s.relPosition.w, frame, in.aa, in.mapping);
  }
  const float alpha = s.colorAlpha.a * setup.alphaScale;  // splat.vert's outColor.a
  const glm::vec2 shape = in.ellipsoids ? setup.t0 : glm::vec2(setup.radius, 0.0f);
  out.record = {setup.center.x, setup.center.y, shape.x, shape.y, glm::vec4(glm::vec3(s.colorAlpha), alpha)};
}

// compute_shared.h's shape texels of an ellipsoid.
void writeShape(const f32::SplatSetup& setup, std::uint32_t mapping, glm::vec4* e) {
  if (mapping == std::uint32_t(FootprintMode::Plane)) {
    e[0] = glm::vec4(setup.t1, setup.t2);
  } else {
    e[0] = glm::vec4(setup.depthOverFocal, setup.lambdaC, 0.0f, 0.0f);
    e[1] = glm::vec4(setup.awc, 0.0f);
    e[2] = glm::vec4(setup.ar, 0.0f);
    e[3] = glm::vec4(setup.ad, 0.0f);
  }
}

// compute_shared.h's TileLayer of splat i (core/layers.h, rounded once to float32).
gpu::TileLayer tileLayer(const TileInputs& in, std::size_t i) {
  const View& view = in.frame->view;
  const glm::vec3 n(layerNormal(*in.scene, i, view.eye));
  return {float(layerDepth(view, in.scene->splats[i].position)), n.x, n.y, n.z, std::uint32_t(i), 0, 0, 0};
}

}  // namespace

void TileBinner::run(const TileInputs& in, const BinLayout& layout, const TileStorage& storage, TileBins& bins,
                     unsigned threads) {
  const auto start = Clock::now();
  const std::size_t n = in.scene->splats.size();
  const f32::SplatFrame frame = splatFrame32(in.params);
  if (layout.width > 0xffffu || layout.height > 0xffffu)
    throw Error("the compute backend draws images of at most 65535 pixels a side, not " +
                std::to_string(layout.width) + "x" + std::to_string(layout.height) +
                "; draw it with the raster backend (RenderSettings::backend = Backend::Raster)");
  if (n >= kBinEntryAtK)
    throw Error("the compute backend draws scenes of fewer than 2^30 splats, and this one has " + std::to_string(n) +
                "; split it, or draw it with the raster backend (RenderSettings::backend = Backend::Raster)");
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
  const std::size_t shapeTexels = !in.ellipsoids                                      ? 0
                                  : in.mapping == std::uint32_t(FootprintMode::Plane) ? PSPLAT_SHAPE_TEXELS_PLANE
                                                                                      : PSPLAT_SHAPE_TEXELS_WHITENED;

  // 1. In input order, one chunk per thread: classify, set up, cover, count per tile and per
  // bin; each splat with pixels gets its sort entry, holding its index for now.
  const unsigned parts = partsFor(n, 20000, int(threads));
  tileCounts_.assign(tileCount * parts, 0);
  binCounts_.assign(binCount * parts, 0);
  chunkEntries_.assign(parts, 0);
  std::vector<std::size_t> drawn(parts, 0), points(parts, 0);
  BinEntry* entries = entries_.reserve(n);
  // An ellipsoid's set-up costs far more arithmetic than a sphere's: ellipsoids keep theirs
  // from step 1 (32 bytes and their shape texels a splat), spheres compute it again in step 2.
  gpu::TileSplat* keptRecords = shapeTexels ? keptRecords_.reserve(n) : nullptr;
  glm::vec4* keptShapes = shapeTexels ? keptShapes_.reserve(n * shapeTexels) : nullptr;
  parallelFor(parts, [&](unsigned t) {
    const auto [begin, end] = partOf(n, t, parts);
    std::uint32_t* tiles = &tileCounts_[tileCount * t];
    std::uint32_t* binCounts = &binCounts_[binCount * t];
    BinEntry* out = entries + begin;
    DrawOrderEntry entry;
    SetUp s;
    std::size_t kept = begin;  // ellipsoids: where the chunk keeps its set-up for step 2
    std::size_t chunkDrawn = 0, chunkPoints = 0;  // counted here: the threads' counters share a cache line
    for (std::size_t i = begin; i < end; ++i) {
      if (!classifySplat(*in.frame, *in.scene, i, double(in.maxPointSize), in.showK, entry)) continue;
      ++chunkDrawn;
      chunkPoints += entry.path == DrawPath::Point;
      setUp(in, frame, i, entry.atK, s);
      const PixelBox box = coveredPixels(s.setup, entry.path == DrawPath::Quad, frame, in.subpixelBits, in.maxPointSize);
      if (box.empty()) continue;
      ++tiles[tileOfRow[box.y0] + tileOfColumn[box.x0]];
      const std::uint32_t bx0 = std::uint32_t(box.x0) >> columnBits, bx1 = std::uint32_t(box.x1) >> columnBits;
      const std::uint32_t by1 = std::uint32_t(box.y1) >> rowBits;
      for (std::uint32_t by = std::uint32_t(box.y0) >> rowBits; by <= by1; ++by) {
        std::uint32_t* row = binCounts + std::size_t(by) * binsX;
        for (std::uint32_t bx = bx0; bx <= bx1; ++bx) ++row[bx];
      }
      if (shapeTexels) {
        keptRecords[kept] = s.record;
        writeShape(s.setup, in.mapping, &keptShapes[kept * shapeTexels]);
        ++kept;
      }
      const std::uint64_t key = backToFrontKey(entry.depth);
      *out++ = {std::uint32_t(key), std::uint32_t(key >> 32),
                std::uint32_t(i) | (entry.path == DrawPath::Quad ? kBinEntryQuad : 0u) | (entry.atK ? kBinEntryAtK : 0u),
                std::uint16_t(box.x0), std::uint16_t(box.y0), std::uint16_t(box.x1), std::uint16_t(box.y1)};
    }
    chunkEntries_[t] = std::uint32_t(out - (entries + begin));
    drawn[t] = chunkDrawn;
    points[t] = chunkPoints;
  });
  bins.drawn = bins.pointPath = 0;
  std::size_t m = 0;
  for (unsigned t = 0; t < parts; ++t) {
    bins.drawn += drawn[t];
    bins.pointPath += points[t];
    const BinEntry* part = entries + partOf(n, t, parts).begin;
    if (part != entries + m) std::memmove(static_cast<void*>(entries + m), part, chunkEntries_[t] * sizeof(BinEntry));
    m += chunkEntries_[t];
  }
  bins.quadPath = bins.drawn - bins.pointPath;

  // Where everything goes: each chunk's records by tile (prefix sums over (tile, chunk)), and
  // each bin's list, bin after bin.
  std::uint64_t records = 0;
  for (std::size_t tile = 0; tile < tileCount; ++tile)
    for (unsigned t = 0; t < parts; ++t)
      records += std::exchange(tileCounts_[tileCount * t + tile], std::uint32_t(std::min<std::uint64_t>(records, ~0u)));
  bins.layout = layout;
  bins.records = std::uint32_t(std::min<std::uint64_t>(records, ~0u));
  bins.ranges.resize(2 * binCount);
  bins.pixelEvaluations = 0;
  bins.longestList = 0;
  std::uint64_t total = 0;
  for (std::size_t b = 0; b < binCount; ++b) {
    std::uint64_t count = 0;
    for (unsigned t = 0; t < parts; ++t) count += binCounts_[binCount * t + b];
    bins.ranges[2 * b] = std::uint32_t(total);
    bins.ranges[2 * b + 1] = std::uint32_t(count);
    const std::uint32_t bx = std::uint32_t(b % binsX), by = std::uint32_t(b / binsX);  // once per bin
    const std::uint64_t pixels = std::uint64_t(std::min(binW, layout.width - bx * binW)) *
                                 std::min(binH, layout.height - by * binH);
    bins.pixelEvaluations += pixels * count;
    bins.longestList = std::uint32_t(std::max<std::uint64_t>(bins.longestList, count));
    total += count;
  }
  bins.entries = total;
  // The storage may refuse the frame here (TileStorage), before anything is written.
  gpu::TileSplat* outRecords = storage.records(m);
  glm::vec4* outShapes = shapeTexels ? storage.shapes(m * shapeTexels) : nullptr;
  std::uint32_t* list = storage.list(total * layout.listWords());
  gpu::TileLayer* outLayers = in.layers ? storage.layers(m) : nullptr;

  // 2. Each chunk writes each record straight to its place, by tile.
  parallelFor(parts, [&](unsigned t) {
    std::uint32_t* next = &tileCounts_[tileCount * t];
    std::size_t begin = 0;
    for (unsigned u = 0; u < t; ++u) begin += chunkEntries_[u];
    const std::size_t end = begin + chunkEntries_[t];
    const std::size_t kept = partOf(n, t, parts).begin - begin;
    SetUp s;
    for (std::size_t e = begin; e < end; ++e) {
      BinEntry& entry = entries[e];
      const std::uint32_t slot = next[tileOfRow[entry.y0] + tileOfColumn[entry.x0]]++;
      if (outLayers) outLayers[slot] = tileLayer(in, entry.slot & ~(kBinEntryQuad | kBinEntryAtK));
      if (shapeTexels) {
        outRecords[slot] = keptRecords[kept + e];
        std::memcpy(&outShapes[slot * shapeTexels], &keptShapes[(kept + e) * shapeTexels], shapeTexels * sizeof(glm::vec4));
      } else {
        setUp(in, frame, entry.slot & ~(kBinEntryQuad | kBinEntryAtK), entry.slot & kBinEntryAtK, s);
        outRecords[slot] = s.record;
      }
      entry.slot = slot | (entry.slot & (kBinEntryQuad | kBinEntryAtK));
    }
  });
  bins.setupMs = msSince(start);
  const auto orderStart = Clock::now();

  // 3. The draw order: back to front (under walks it backwards), or the points first (xray);
  // the splats at k last.
  BinEntry* work = scratch_.reserve(n);
  if (in.composite == Composite::Over || in.composite == Composite::Under) {
    radixSortByKey(entries, work, m, EntryKey{}, int(threads));
  } else {
    stablePartition(entries, work, m, [](const BinEntry& e) { return !(e.slot & kBinEntryQuad); });
    std::swap(entries_, scratch_);
    std::swap(entries, work);
  }
  if (in.showK) {
    stablePartition(entries, work, m, [](const BinEntry& e) { return !(e.slot & kBinEntryAtK); });
    std::swap(entries_, scratch_);
    std::swap(entries, work);
  }
  const bool backwards = in.composite == Composite::Under;
  bins.orderMs = msSince(orderStart);
  const auto binStart = Clock::now();

  // 4. The lists, in draw order: each thread walks every entry and writes those in its own
  // band of bin rows (bands of about equal entries), from the start of each bin's range, so
  // that no counting per chunk of the draw order is needed and every list keeps the draw order.
  const unsigned bands = std::min<unsigned>(partsFor(total, 100000, int(threads)), binsY);
  std::vector<std::uint32_t> bandRow(bands + 1, binsY);
  {
    // Bins lie row after row: the entries before row y start at row y's first bin's range.
    unsigned band = 1;
    bandRow[0] = 0;
    for (std::uint32_t by = 0; by < binsY && band < bands; ++by) {
      const std::uint64_t upTo = by + 1 < binsY ? bins.ranges[2 * std::size_t(by + 1) * binsX] : total;
      while (band < bands && upTo * bands >= total * band) bandRow[band++] = by + 1;
    }
  }
  const std::uint32_t words = layout.listWords();
  parallelFor(bands, [&](unsigned band) {
    const std::uint32_t rowLo = bandRow[band], rowHi = bandRow[band + 1];
    if (rowLo >= rowHi) return;
    std::uint32_t* next = &binCounts_[std::size_t(rowLo) * binsX];  // this band's bins: their next entry
    for (std::uint32_t by = rowLo; by < rowHi; ++by)
      for (std::uint32_t bx = 0; bx < binsX; ++bx) {
        const std::size_t b = std::size_t(by) * binsX + bx;
        binCounts_[b] = bins.ranges[2 * b];
      }
    for (std::size_t i = 0; i < m; ++i) {
      const BinEntry& e = backwards ? entries[m - 1 - i] : entries[i];
      const std::uint32_t y0 = e.y0, y1 = e.y1;
      const std::uint32_t by0 = y0 >> rowBits, by1 = y1 >> rowBits;
      if (by1 < rowLo || by0 >= rowHi) continue;
      const std::uint32_t slot = e.slot & kBinEntrySlot;
      const std::uint32_t x0 = e.x0, x1 = e.x1;
      const std::uint32_t bx0 = x0 >> columnBits, bx1 = x1 >> columnBits;
      for (std::uint32_t by = std::max(by0, rowLo); by <= std::min(by1, rowHi - 1); ++by) {
        // The rows of this bin the splat covers, then per bin its columns.
        const std::uint32_t r0 = by == by0 ? y0 & (binH - 1) : 0, r1 = by == by1 ? y1 & (binH - 1) : binH - 1;
        const std::uint32_t rows = (r0 | (r1 << rowBits)) << (2 * columnBits);
        std::uint32_t* row = next + std::size_t(by - rowLo) * binsX;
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

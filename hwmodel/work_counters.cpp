#include "hwmodel/work_counters.h"

#include <algorithm>

#include "core/footprint.h"
#include "model/error.h"

namespace psplat::hw {
namespace {

struct Rect {
  std::int64_t x0 = 0, x1 = -1, y0 = 0, y1 = -1;
  bool empty() const { return x0 > x1 || y0 > y1; }
  std::uint64_t area() const { return empty() ? 0 : std::uint64_t(x1 - x0 + 1) * std::uint64_t(y1 - y0 + 1); }
};

Rect intersect(const Rect& a, const Rect& b) {
  return {std::max(a.x0, b.x0), std::min(a.x1, b.x1), std::max(a.y0, b.y0), std::min(a.y1, b.y1)};
}

// The pixels the rasteriser's coverage holds, inside the image (empty when culled or outside).
Rect coveredPixels(const VertexOutput& v, int subpixelBits, std::int64_t width, std::int64_t height) {
  Rect r;
  coveredRange(v.loX, v.hiX, subpixelBits, r.x0, r.x1);
  coveredRange(v.loY, v.hiY, subpixelBits, r.y0, r.y1);
  return intersect(r, {0, width - 1, 0, height - 1});
}

int bytesOf(const NumberFormat& f) { return (f.bits() + 7) / 8; }

void fillHistogram(TileStatistics& t, int bins) {
  std::uint64_t total = 0;
  for (std::uint64_t n : t.fragments) total += n, t.max = std::max(t.max, n);
  t.mean = t.fragments.empty() ? 0.0 : double(total) / double(t.fragments.size());
  // Equal-width bins from 0 to max, the last one closed.
  const std::uint64_t width = std::max<std::uint64_t>(1, (t.max + std::uint64_t(bins)) / std::uint64_t(bins));
  const std::uint64_t count = std::max<std::uint64_t>(1, (t.max + width) / width);
  t.edges.resize(count + 1);
  for (std::uint64_t i = 0; i <= count; ++i) t.edges[i] = i * width;
  t.histogram.assign(count, 0);
  for (std::uint64_t n : t.fragments) ++t.histogram[std::min<std::uint64_t>(n / width, count - 1)];
}

}  // namespace

WorkCounters countWork(const DrawList& list, const SplatUnitConfig& config, const WorkCounterOptions& options,
                       const CountInputs& inputs) {
  if (options.tileSize < 1 || options.tileSize > 4096)
    throw Error("the counters' tile size is " + std::to_string(options.tileSize) + " pixels; it must be 1 to 4096");
  const std::uint32_t binW = options.binWidth, binH = PSPLAT_BIN_PIXELS / std::max<std::uint32_t>(binW, 1);
  if (options.compute && binW != 8 && binW != 4 && binW != 2)
    throw Error("the counters' bin width is " + std::to_string(binW) + "; the compute backend's bins are 8, 4 or 2 wide");
  const std::int64_t width = list.frame.view.width, height = list.frame.view.height;
  const std::int64_t ts = options.tileSize;
  WorkCounters c;
  c.compute = options.compute;
  c.sortKeyBits = options.sortKeyBits;
  c.sortPasses = (options.sortKeyBits + options.radixDigitBits - 1) / options.radixDigitBits;
  TileStatistics& t = c.perTile;
  t.tileSize = options.tileSize;
  t.tilesX = std::uint32_t((width + ts - 1) / ts), t.tilesY = std::uint32_t((height + ts - 1) / ts);
  t.fragments.assign(std::size_t(t.tilesX) * t.tilesY, 0);

  const FrameConstants frame = frameConstants(list, config.lutEntries);
  const bool ellipsoids = frame.ellipsoids;
  for (const DrawItem& item : list.items) {
    ++c.splatsSetUp;
    const Rect covered = coveredPixels(shadeVertex(item, frame, config), config.subpixelBits, width, height);
    if (covered.empty()) continue;
    // The compute backend's fragments: every pixel of every bin the coverage touches.
    Rect work = covered;
    if (options.compute) {
      work = intersect({covered.x0 / binW * binW, covered.x1 / binW * binW + binW - 1, covered.y0 / binH * binH,
                        covered.y1 / binH * binH + binH - 1},
                       {0, width - 1, 0, height - 1});
      c.binEntries += std::uint64_t(covered.x1 / binW - covered.x0 / binW + 1) * std::uint64_t(covered.y1 / binH - covered.y0 / binH + 1);
    }
    c.fragmentsGenerated += work.area();
    for (std::int64_t ty = covered.y0 / ts; ty <= covered.y1 / ts; ++ty)
      for (std::int64_t tx = covered.x0 / ts; tx <= covered.x1 / ts; ++tx) {
        ++c.tilePairs;
        t.fragments[std::size_t(ty) * t.tilesX + std::size_t(tx)] +=
            intersect(work, {tx * ts, tx * ts + ts - 1, ty * ts, ty * ts + ts - 1}).area();
      }
  }
  c.fragmentsKilledEt = inputs.killedEt;
  c.fragmentsShaded = c.fragmentsGenerated - std::min(inputs.killedEt, c.fragmentsGenerated);
  c.fragmentsBlended = inputs.fragmentsBlended;
  fillHistogram(t, std::max(1, options.histogramBins));

  const RecordBytes& b = options.bytes;
  c.bytes.vertex = c.splatsSetUp * std::uint64_t(b.splat + (ellipsoids ? b.shape : 0));
  c.bytes.sort = c.splatsSetUp * std::uint64_t(c.sortPasses) * std::uint64_t((c.sortKeyBits + 7) / 8 + b.sortIndex);
  const std::uint64_t entries = options.compute ? c.binEntries : c.tilePairs;
  c.bytes.binning = entries * std::uint64_t(b.tileEntry);
  c.bytes.fragment = entries * std::uint64_t(b.setupRecord) + c.fragmentsShaded * 2u * std::uint64_t(bytesOf(config.tableFormat));
  // The blend unit reads the stored pixel; the compute backend accumulates in registers.
  std::uint64_t pixelBytes = 0;
  for (const NumberFormat& f : config.formats) pixelBytes += std::uint64_t(bytesOf(f));
  c.bytes.blend = options.compute ? 0 : c.fragmentsBlended * pixelBytes;
  return c;
}

void traceFragments(const DrawList& list, KernelType kernel, const SplatUnitConfig& config, int tileSize,
                    const std::function<void(std::uint32_t, std::uint32_t, const std::vector<TraceFragment>&)>& tile) {
  if (tileSize < 1 || tileSize > 4096)
    throw Error("the trace's tile size is " + std::to_string(tileSize) + " pixels; it must be 1 to 4096");
  const std::int64_t width = list.frame.view.width, height = list.frame.view.height, ts = tileSize;
  const std::uint32_t tilesX = std::uint32_t((width + ts - 1) / ts), tilesY = std::uint32_t((height + ts - 1) / ts);
  const FrameConstants frame = frameConstants(list, config.lutEntries);
  const std::vector<float> table = modelTable(footprintTable(kernel, config.lutEntries), config);
  std::vector<VertexOutput> vertices(list.items.size());
  std::vector<Rect> covered(list.items.size());
  std::vector<std::vector<std::uint32_t>> lists(std::size_t(tilesX) * tilesY);
  for (std::size_t n = 0; n < list.items.size(); ++n) {
    vertices[n] = shadeVertex(list.items[n], frame, config);
    const Rect r = covered[n] = coveredPixels(vertices[n], config.subpixelBits, width, height);
    if (r.empty()) continue;
    for (std::int64_t ty = r.y0 / ts; ty <= r.y1 / ts; ++ty)
      for (std::int64_t tx = r.x0 / ts; tx <= r.x1 / ts; ++tx) lists[std::size_t(ty) * tilesX + tx].push_back(std::uint32_t(n));
  }
  std::vector<TraceFragment> fragments;
  for (std::uint32_t ty = 0; ty < tilesY; ++ty)
    for (std::uint32_t tx = 0; tx < tilesX; ++tx) {
      const std::vector<std::uint32_t>& splats = lists[std::size_t(ty) * tilesX + tx];
      if (splats.empty()) continue;
      fragments.clear();
      for (std::uint32_t n : splats) {
        const Rect r = intersect(covered[n], {tx * ts, tx * ts + ts - 1, ty * ts, ty * ts + ts - 1});
        for (std::int64_t y = r.y0; y <= r.y1; ++y)
          for (std::int64_t x = r.x0; x <= r.x1; ++x) {
            const float alpha = shadeFragment(vertices[n], float(x) + 0.5f, float(y) + 0.5f, frame, table);
            fragments.push_back({std::uint32_t(x), std::uint32_t(y), n, list.items[n].index, alpha < 0.0f ? -1.0f : alpha});
          }
      }
      tile(tx, ty, fragments);
    }
}

// Energies: M. Horowitz, "Computing's energy problem (and what we can do about it)", ISSCC 2014,
// 45 nm: fp32 multiply 3.7 pJ, fp32 add 0.9 pJ, int32 add 0.1 pJ, an 8 KB SRAM read of 64 bits
// 10 pJ, a DRAM read of 64 bits 1.3 to 2.6 nJ. Times: one unit per stage issuing one operation
// per cycle at 1 GHz, and 100 GB/s of memory bandwidth; stages are not overlapped.
CostTable defaultCostTable() {
  CostTable t;
  t.setup = {1.0, 22 * 3.7 + 10 * 0.9};         // projection, radius, attenuation: ~22 multiplies (a divide as 10), 10 adds
  t.sortKey = {1.0, 0.1 + 10.0};                // per key and pass: a digit's count in an 8 KB SRAM
  t.alphaEval = {1.0, 10 * 3.7 + 4 * 0.9 + 10.0};  // u = |p - c| / R (sqrt as 5 multiplies), the table's lerp, two entries read
  t.blend = {1.0, 4 * (3.7 + 0.9)};             // four channels: a multiply and an add each
  t.compare = {1.0, 0.1};                       // a coverage or termination test
  t.byteFetched = {0.01, 1300.0 / 8.0};         // DRAM, the low end of 1.3-2.6 nJ per 64 bits
  t.source = "psplat default: Horowitz ISSCC 2014 (45 nm) energies, 1 GHz single-issue units, 100 GB/s";
  return t;
}

CostEstimate estimateCost(const WorkCounters& c, const CostTable& t) {
  CostEstimate e;
  e.setups = c.splatsSetUp;
  e.sortKeys = c.splatsSetUp * std::uint64_t(c.sortPasses);
  e.alphaEvals = c.fragmentsShaded;
  e.blends = c.fragmentsBlended;
  e.compares = c.fragmentsGenerated;
  e.bytes = c.bytes.total();
  const auto add = [&](std::uint64_t n, const OperationCost& op) {
    e.timeNs += double(n) * op.ns;
    e.energyPj += double(n) * op.pj;
  };
  add(e.setups, t.setup);
  add(e.sortKeys, t.sortKey);
  add(e.alphaEvals, t.alphaEval);
  add(e.blends, t.blend);
  add(e.compares, t.compare);
  add(e.bytes, t.byteFetched);
  return e;
}

}  // namespace psplat::hw

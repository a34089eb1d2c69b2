// The model's stages under the stage knobs (hwmodel/stage_model.h).
#include "hwmodel/stage_model.h"

#include <algorithm>
#include <cmath>

#include "core/footprint.h"

namespace psplat::hw {
namespace {

float stored(float v, const NumberFormat& format) {
  if (!std::isfinite(v)) return v;
  const double m = format.decode(format.encode(std::abs(double(v)), Rounding{}));
  return float(v < 0.0f ? -m : m);
}

}  // namespace

void storeSetup(f32::SplatSetup& s, const NumberFormat& f, bool ellipsoid) {
  for (float* v : {&s.depth, &s.center.x, &s.center.y, &s.k, &s.radius, &s.cover}) *v = stored(*v, f);
  if (!ellipsoid) return;
  for (float* v : {&s.t0.x, &s.t0.y, &s.t1.x, &s.t1.y,
                   &s.t2.x, &s.t2.y, &s.invDet, &s.awc.x, &s.awc.y, &s.awc.z, &s.ar.x, &s.ar.y, &s.ar.z, &s.ad.x,
                   &s.ad.y, &s.ad.z, &s.depthOverFocal, &s.lambdaC})
    *v = stored(*v, f);
}

void modelAlphaStage(const DrawList& list, KernelType kernel, const SplatUnitConfig& config, FrameConstants& frame,
                     std::vector<float>& table) {
  const AlphaEval& e = config.knobs.alphaEval;
  const int entries = e.mode == AlphaEvalMode::Table && e.count ? e.count : config.lutEntries;
  frame = frameConstants(list, entries);
  frame.alphaEval = e;
  frame.kernel = kernel;
  if (e.mode == AlphaEvalMode::Table) {
    table = modelTable(footprintTable(kernel, entries), config);
  } else if (e.mode == AlphaEvalMode::Pwl) {
    std::vector<double> knots(std::size_t(e.count) + 1);
    for (std::size_t j = 0; j < knots.size(); ++j) knots[j] = footprintValue(kernel, std::sqrt(double(j) / e.count));
    table = modelTable(knots, config);
  } else {
    table.clear();
  }
}

float evaluateFootprint(const FrameConstants& frame, const std::vector<float>& table, float u) {
  if (frame.alphaEval.mode == AlphaEvalMode::Exact) return float(footprintValue(frame.kernel, double(u)));
  const float t = u * u;
  const f32::TablePosition at = f32::tablePosition(t, std::uint32_t(table.size()));
  return f32::interpolateTable(table[at.index], table[at.index + 1], at.fraction);
}

std::vector<std::uint32_t> depthKeyOrder(const DrawList& list, const std::vector<std::uint32_t>& positions, int bits) {
  if (bits == kExactSortKeyBits || list.composite == Composite::Xray || positions.empty()) return positions;
  double lo = INFINITY, hi = -INFINITY;
  for (std::uint32_t n : positions) {
    lo = std::min(lo, list.items[n].projected.depth);
    hi = std::max(hi, list.items[n].projected.depth);
  }
  const double levels = std::ldexp(1.0, bits), scale = hi > lo ? levels / (hi - lo) : 0.0;
  struct Keyed {
    std::uint64_t key;
    std::uint32_t index, position;
  };
  std::vector<Keyed> keyed;
  keyed.reserve(positions.size());
  for (std::uint32_t n : positions) {  // far first, as over draws
    const double q = std::min(std::floor((list.items[n].projected.depth - lo) * scale), levels - 1.0);
    const std::uint64_t key = std::uint64_t(std::max(q, 0.0));
    keyed.push_back({std::uint64_t(levels - 1.0) - key, list.items[n].index, n});
  }
  std::sort(keyed.begin(), keyed.end(),
            [](const Keyed& a, const Keyed& b) { return a.key != b.key ? a.key < b.key : a.index < b.index; });
  std::vector<std::uint32_t> out(keyed.size());
  for (std::size_t i = 0; i < keyed.size(); ++i) out[i] = keyed[i].position;
  // Under draws exactly over's order reversed, as the engine does (core/draw_order.cpp), so that
  // splats of equal depth come in the same order as the 64-bit key's.
  if (list.composite == Composite::Under) std::reverse(out.begin(), out.end());
  return out;
}

std::vector<std::vector<std::uint32_t>> modelTileOrders(const DrawList& list, const StageKnobs& knobs,
                                                        const std::vector<std::vector<std::uint32_t>>& tiles) {
  std::vector<std::vector<std::uint32_t>> out;
  if (!knobs.resorts() || list.composite == Composite::Xray) return out;
  out.resize(tiles.size());
  if (knobs.sortScope == SortScope::Tile) {
    for (std::size_t t = 0; t < tiles.size(); ++t) out[t] = depthKeyOrder(list, tiles[t], knobs.sortKeyBits);
    return out;
  }
  std::vector<std::uint32_t> all(list.items.size());
  for (std::uint32_t n = 0; n < all.size(); ++n) all[n] = n;
  const std::vector<std::uint32_t> order = depthKeyOrder(list, all, knobs.sortKeyBits);
  std::vector<std::uint32_t> rank(order.size());
  for (std::uint32_t i = 0; i < order.size(); ++i) rank[order[i]] = i;
  for (std::size_t t = 0; t < tiles.size(); ++t) {
    out[t] = tiles[t];
    std::sort(out[t].begin(), out[t].end(), [&](std::uint32_t a, std::uint32_t b) { return rank[a] < rank[b]; });
  }
  return out;
}

}  // namespace psplat::hw

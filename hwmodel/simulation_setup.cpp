// The splat unit's frame, set up once for every accumulation format: the footprint tables, the
// vertex stage's output and coverage for every splat, the binning into tiles, what the colours
// say about the channels, and the result's counts.
#include <algorithm>
#include <cmath>

#include "core/footprint.h"
#include "hwmodel/simulation.h"
#include "hwmodel/stage_model.h"

namespace psplat::hw::sim {
namespace {

struct TileBox {
  std::int64_t x0, y0, x1, y1;  // pixel range, inclusive
};

}  // namespace

Preparation prepare(const DrawList& list, KernelType kernel, const SplatUnitConfig& config) {
  Preparation p;
  p.width = std::uint32_t(list.frame.view.width);
  p.height = std::uint32_t(list.frame.view.height);
  const std::uint32_t width = p.width, height = p.height;

  // Only the scene kernel's table, in double for the reference and rounded for the model.
  p.tableD = footprintTable(kernel, config.lutEntries);
  // Vertex stage and binning into tiles.
  if (config.knobs.alphaEval == AlphaEval{}) {
    p.tableF = modelTable(p.tableD, config);
    p.frame = frameConstants(list, config.lutEntries);
  } else {
    modelAlphaStage(list, kernel, config, p.frame, p.tableF);
  }
  p.inlineShading = config.specialised && !p.frame.ellipsoids && p.frame.mapping == PSPLAT_FOOTPRINT_PLANE &&
                    p.frame.alphaEval.mode == AlphaEvalMode::Table && p.tableF.size() >= 2;
  if (config.model) {
    p.draws.resize(list.items.size());
    if (!p.inlineShading) p.vertices.resize(list.items.size());
  }
  const int ts = p.ts = config.tileSize;
  p.tilesX = (width + ts - 1) / ts;
  p.tilesY = (height + ts - 1) / ts;
  p.tiles.resize(std::size_t(p.tilesX) * p.tilesY);
  auto clamped = [](std::int64_t v, std::uint32_t size) { return std::int32_t(std::clamp<std::int64_t>(v, -1, size)); };
  for (std::size_t n = 0; n < list.items.size(); ++n) {
    const DrawItem& item = list.items[n];
    TileBox box{std::int64_t(width), std::int64_t(height), -1, -1};
    if (config.model) {
      const VertexOutput v = shadeVertex(item, p.frame, config);
      std::int64_t x0, x1, y0, y1;
      coveredRange(v.loX, v.hiX, config.subpixelBits, x0, x1);
      coveredRange(v.loY, v.hiY, config.subpixelBits, y0, y1);
      p.draws[n] = {v.colorAlpha, v.setup.center, v.setup.radius, clamped(x0, width), clamped(x1, width),
                    clamped(y0, height), clamped(y1, height)};
      if (!p.inlineShading) p.vertices[n] = v;
      box.x0 = std::min(box.x0, x0), box.x1 = std::max(box.x1, x1);
      box.y0 = std::min(box.y0, y0), box.y1 = std::max(box.y1, y1);
    }
    if (config.reference) {
      const glm::dvec2 c = item.projected.centerPx;
      const double r = item.projected.coverPx;
      box.x0 = std::min(box.x0, std::int64_t(std::floor(c.x - r - 0.5))), box.x1 = std::max(box.x1, std::int64_t(std::ceil(c.x + r)));
      box.y0 = std::min(box.y0, std::int64_t(std::floor(c.y - r - 0.5))), box.y1 = std::max(box.y1, std::int64_t(std::ceil(c.y + r)));
    }
    box.x0 = std::max<std::int64_t>(box.x0, 0), box.y0 = std::max<std::int64_t>(box.y0, 0);
    box.x1 = std::min<std::int64_t>(box.x1, width - 1), box.y1 = std::min<std::int64_t>(box.y1, height - 1);
    for (std::int64_t ty = box.y0 / ts; box.y0 <= box.y1 && ty <= box.y1 / ts; ++ty)
      for (std::int64_t tx = box.x0 / ts; box.x0 <= box.x1 && tx <= box.x1 / ts; ++tx)
        p.tiles[std::size_t(ty) * p.tilesX + tx].push_back(std::uint32_t(n));
  }
  for (std::uint32_t t = 0; t < p.tiles.size(); ++t)
    if (!p.tiles[t].empty()) p.work.push_back(t);
  if (config.model) p.modelTiles = modelTileOrders(list, config.knobs, p.tiles);
  return p;
}


TileRect tileRect(const Preparation& p, std::uint32_t tile) {
  const std::int64_t tx0 = std::int64_t(tile % p.tilesX) * p.ts, ty0 = std::int64_t(tile / p.tilesX) * p.ts;
  return {tx0, ty0, std::min<std::int64_t>(tx0 + p.ts, p.width) - 1, std::min<std::int64_t>(ty0 + p.ts, p.height) - 1};
}


namespace {

void addColor(ColorFacts& facts, const glm::vec4& v) {
  for (int c = 0; c < 3; ++c) facts.one[c] = facts.one[c] && v[c] == 1.0f;
  for (int c = 1; c < 3; ++c)
    for (int e = 0; e < c; ++e) facts.same[c][e] = facts.same[c][e] && v[c] == v[e];
}

}  // namespace

// The splats' colours as uploaded (the vertex stage passes them on unchanged).
ColorFacts colorFacts(const DrawList& list, const Preparation& p) {
  ColorFacts facts;
  for (int c = 1; c < 3; ++c)
    for (int e = 0; e < c; ++e) facts.same[c][e] = true;
  if (!p.draws.empty())
    for (const SplatDraw& d : p.draws) addColor(facts, d.colorAlpha);
  else
    for (const DrawItem& it : list.items) addColor(facts, it.splatF.colorAlpha);
  return facts;
}

// Which colour channels are computed and which are copies (not with stochastic rounding, whose
// draws differ by channel). A colour channel is a copy of alpha when every splat's colour there
// is exactly 1 and the operator premultiplies and blends colour and alpha alike (all but
// over-straight): its source c*a is then a, bit for bit. A colour channel is a copy of an
// earlier one when every splat gives both the same value.
kernels::ChannelPlan channelPlan(const ColorFacts& facts, BlendOperator op, const SplatUnitConfig& config) {
  int copyOf[4] = {0, 1, 2, 3};
  if (config.rounding.mode != RoundingMode::Stochastic) {
    if (op != BlendOperator::OverStraight)
      for (int c = 0; c < 3; ++c)
        if (config.formats[c] == config.formats[3] && facts.one[c]) copyOf[c] = 3;
    for (int c = 1; c < 3; ++c)
      for (int e = 0; e < c && copyOf[c] == c; ++e)
        if (copyOf[e] == e && config.formats[c] == config.formats[e] && facts.same[c][e]) copyOf[c] = e;
  }
  return kernels::ChannelPlan::from(copyOf);
}


// The most fragments the tiles' coverage boxes could hold (discarded ones included).
std::size_t fragmentBound(const Preparation& p) {
  std::size_t bound = 0;
  for (std::uint32_t tile : p.work) {
    const TileRect t = tileRect(p, tile);
    for (std::uint32_t n : p.modelSplats(tile)) {
      const SplatDraw& b = p.draws[n];
      const std::int64_t w = std::min<std::int64_t>(b.x1, t.x1) - std::max<std::int64_t>(b.x0, t.x0) + 1;
      const std::int64_t h = std::min<std::int64_t>(b.y1, t.y1) - std::max<std::int64_t>(b.y0, t.y0) + 1;
      if (w > 0 && h > 0) bound += std::size_t(w * h);
    }
  }
  return bound;
}

SimulationResult emptyResult(const DrawList& list, const Preparation& p) {
  SimulationResult result;
  result.width = p.width;
  result.height = p.height;
  result.k = list.frame.k;
  result.splatsDrawn = list.items.size();
  result.tilesTotal = p.tiles.size();
  result.tilesTouched = p.work.size();
  return result;
}


}  // namespace psplat::hw::sim

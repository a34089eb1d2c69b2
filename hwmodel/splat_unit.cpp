#include "hwmodel/splat_unit.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <map>
#include <string>

#include "core/footprint.h"
#include "core/parallel.h"
#include "hwmodel/blend_kernels.h"
#include "hwmodel/error_metrics.h"

namespace psplat::hw {
namespace {

struct TileBox {
  std::int64_t x0, y0, x1, y1;  // pixel range, inclusive
};

// What the fragment stage and the blend need of a splat: its colour and alpha, its centre and
// radius (for the inlined sphere shader), and the pixels [x0, x1] x [y0, y1] its coverage
// reaches, clamped to [-1, size] (which keeps its intersection with the image; empty when
// x0 > x1 or y0 > y1).
struct SplatDraw {
  glm::vec4 colorAlpha{0.0f};
  glm::vec2 center{0.0f};
  float radius = 0.0f;
  std::int32_t x0 = 0, x1 = -1, y0 = 0, y1 = -1;
};

// Everything of a simulation that does not depend on the accumulation formats: the tables, the
// vertex stage, the coverage and the binning into tiles.
struct Preparation {
  std::uint32_t width = 0, height = 0;
  int ts = 32;
  std::uint32_t tilesX = 0, tilesY = 0;
  FrameConstants frame;
  std::vector<double> tableD;
  std::vector<float> tableF;
  bool inlineShading = false;          // spheres in the plane mapping: SpherePlaneShader
  std::vector<SplatDraw> draws;        // model only
  std::vector<VertexOutput> vertices;  // model only, for shadeFragment (not with inlineShading)
  std::vector<std::vector<std::uint32_t>> tiles;
  std::vector<std::uint32_t> work;  // the touched tiles
};

Preparation prepare(const DrawList& list, KernelType kernel, const SplatUnitConfig& config) {
  Preparation p;
  p.width = std::uint32_t(list.frame.view.width);
  p.height = std::uint32_t(list.frame.view.height);
  const std::uint32_t width = p.width, height = p.height;

  // Only the scene kernel's table, in double for the reference and rounded for the model.
  p.tableD = footprintTable(kernel, config.lutEntries);
  p.tableF.resize(p.tableD.size());
  for (std::size_t i = 0; i < p.tableD.size(); ++i)
    p.tableF[i] = float(config.tableFormat.decode(config.tableFormat.encode(double(float(p.tableD[i])), config.rounding)));

  // Vertex stage and binning into tiles.
  p.frame = frameConstants(list, config.lutEntries);
  p.inlineShading = config.specialised && !p.frame.ellipsoids && p.frame.mapping == PSPLAT_FOOTPRINT_PLANE &&
                    p.tableF.size() >= 2;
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
  return p;
}

// What the splats' colours say about their channels: which are exactly 1 in every splat, and
// which pairs are equal in every splat.
struct ColorFacts {
  bool one[3] = {true, true, true};
  bool same[3][3] = {};  // same[c][e], e < c
};

void addColor(ColorFacts& facts, const glm::vec4& v) {
  for (int c = 0; c < 3; ++c) facts.one[c] = facts.one[c] && v[c] == 1.0f;
  for (int c = 1; c < 3; ++c)
    for (int e = 0; e < c; ++e) facts.same[c][e] = facts.same[c][e] && v[c] == v[e];
}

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

// Tiles drawn on threads that take them one by one (tiles own disjoint pixels, so nothing is
// locked), with progress counted over `passes` runs. `draw(tile)` returns the fragments it
// blended.
class TilePool {
 public:
  TilePool(const Preparation& p, const SplatUnitConfig& config, int passes)
      : p_(p), config_(config), total_(p.work.size() * std::size_t(passes)) {}

  template <class Draw>
  std::size_t run(Draw&& draw) {
    std::atomic<std::size_t> fragments{0};
    std::function<void(std::size_t)> progress;
    const std::size_t before = done_;
    if (config_.progress) progress = [&](std::size_t done) { config_.progress(before + done, total_); };
    parallelForEach(
        p_.work.size(), threadCount(config_.threads), [&](std::size_t w, unsigned) { fragments += draw(p_.work[w]); },
        progress);
    done_ += p_.work.size();
    return fragments;
  }

 private:
  const Preparation& p_;
  const SplatUnitConfig& config_;
  std::size_t total_, done_ = 0;
};

// The fragment stage (shadeFragment) for any mapping and shape. bind(n) gives splat n's shader.
struct GeneralShader {
  const FrameConstants& frame;
  const std::vector<float>& table;
  const std::vector<VertexOutput>& vertices;
  struct Bound {
    const GeneralShader& shader;
    const VertexOutput& v;
    float operator()(float x, float y) const { return shadeFragment(v, x, y, shader.frame, shader.table); }
  };
  Bound bind(std::uint32_t n) const { return {*this, vertices[n]}; }
};

// shadeFragment for spheres in the plane mapping, inlined: the same splat_math.glsl function
// with the mapping known at compile time, from the splat's centre and radius alone.
struct SpherePlaneShader {
  const FrameConstants& frame;
  const float* table;
  std::uint32_t entries;
  const std::vector<SplatDraw>& draws;
  struct Bound {
    const SpherePlaneShader& shader;
    f32::SplatSetup setup;
    float alpha;
    float operator()(float x, float y) const {
      const float u = f32::sphereCoordinate(setup, glm::vec2(x, y), shader.frame.math, PSPLAT_FOOTPRINT_PLANE);
      if (!(u < 1.0f)) return -1.0f;
      const f32::TablePosition at = f32::tablePosition(u, shader.entries);
      return alpha * f32::interpolateTable(shader.table[at.index], shader.table[at.index + 1], at.fraction);
    }
  };
  Bound bind(std::uint32_t n) const {
    Bound b{*this, f32::emptySetup(), draws[n].colorAlpha.a};
    b.setup.center = draws[n].center;
    b.setup.radius = draws[n].radius;
    return b;
  }
};

// The tile's pixel range.
struct TileRect {
  std::int64_t x0, y0, x1, y1;
};
TileRect tileRect(const Preparation& p, std::uint32_t tile) {
  const std::int64_t tx0 = std::int64_t(tile % p.tilesX) * p.ts, ty0 = std::int64_t(tile / p.tilesX) * p.ts;
  return {tx0, ty0, std::min<std::int64_t>(tx0 + p.ts, p.width) - 1, std::min<std::int64_t>(ty0 + p.ts, p.height) - 1};
}

// Shade the fragments of splat `n` in the tile, row by row: `out(pixel, alpha)` for each one not
// discarded, in the order the rasterizer emits them. A row is shaded whole before its fragments
// are handed on, so the per-pixel arithmetic of one row has no other work between it.
template <class Shader, class Out>
[[gnu::always_inline]] inline void shadeSplat(const Preparation& p, const TileRect& t, std::uint32_t n, const Shader& shader,
                                              float* row, Out&& out) {
  const SplatDraw& b = p.draws[n];
  const std::int64_t x0 = std::max<std::int64_t>(b.x0, t.x0), x1 = std::min<std::int64_t>(b.x1, t.x1);
  const std::int64_t y0 = std::max<std::int64_t>(b.y0, t.y0), y1 = std::min<std::int64_t>(b.y1, t.y1);
  if (x0 > x1 || y0 > y1) return;
  const auto shade = shader.bind(n);
  const int count = int(x1 - x0 + 1);
  for (std::int64_t y = y0; y <= y1; ++y) {
    const float py = float(y) + 0.5f;
    for (int i = 0; i < count; ++i) row[i] = shade(float(x0 + i) + 0.5f, py);
    const std::size_t line = std::size_t(y) * p.width + std::size_t(x0);
    for (int i = 0; i < count; ++i)
      if (!(row[i] < 0.0f)) out(line + std::size_t(i), row[i]);
  }
}

template <class Shader, class Blender>
std::size_t drawModelTile(const Preparation& p, std::uint32_t tile, const Shader& shade, const Blender& blend,
                          std::uint32_t* codes, std::atomic<std::uint8_t>* changed) {
  const TileRect t = tileRect(p, tile);
  std::vector<float> row(std::size_t(p.ts));
  std::size_t fragments = 0;
  for (std::uint32_t n : p.tiles[tile]) {
    const glm::vec4 colorAlpha = p.draws[n].colorAlpha;
    bool modelChanged = false;
    shadeSplat(p, t, n, shade, row.data(), [&](std::size_t pixel, float alpha) {
      ++fragments;
      modelChanged |= blend(&codes[pixel * 4], colorAlpha, alpha, (std::uint64_t(pixel) << 32) | n);
    });
    if (modelChanged && !changed[n].load(std::memory_order_relaxed)) changed[n].store(1, std::memory_order_relaxed);
  }
  return fragments;
}

// Call `f(shader)` with the fragment stage for the frame: inlined for spheres in the plane
// mapping, shadeFragment otherwise.
template <class F>
std::size_t withShader(const Preparation& p, F&& f) {
  if (p.inlineShading) return f(SpherePlaneShader{p.frame, p.tableF.data(), std::uint32_t(p.tableF.size()), p.draws});
  return f(GeneralShader{p.frame, p.tableF, p.vertices});
}

// Call `f(blender)` with the blend kernel the policy, operator and formats call for (the general
// BlendUnit path when none is specialised).
template <class F>
std::size_t withBlender(const BlendUnit& unit, const kernels::ChannelPlan& plan, const SplatUnitConfig& config, F&& f) {
  using Op = BlendOperator;
  const NumberFormat& f0 = unit.formats()[0];
  if (config.specialised && unit.policy() == ArithmeticPolicy::Lavapipe && f0.family == FormatFamily::Unorm) {
    if (unit.op() == Op::OverPremultiplied && f0.unormBits == 8)
      return f(kernels::LavapipeUnormBlender<Op::OverPremultiplied, 8>(unit, plan));
    if (unit.op() == Op::OverPremultiplied && f0.unormBits == 16)
      return f(kernels::LavapipeUnormBlender<Op::OverPremultiplied, 16>(unit, plan));
    if (unit.op() == Op::Additive && f0.unormBits == 8) return f(kernels::LavapipeUnormBlender<Op::Additive, 8>(unit, plan));
    if (unit.op() == Op::Additive && f0.unormBits == 16)
      return f(kernels::LavapipeUnormBlender<Op::Additive, 16>(unit, plan));
  }
  if (config.specialised && unit.policy() == ArithmeticPolicy::Exact) {
    if (unit.op() == Op::OverPremultiplied) return f(kernels::ExactBlender<Op::OverPremultiplied>(unit, plan));
    if (unit.op() == Op::Additive) return f(kernels::ExactBlender<Op::Additive>(unit, plan));
    if (unit.op() == Op::OverStraight) return f(kernels::ExactBlender<Op::OverStraight>(unit, plan));
  }
  return f(kernels::GeneralBlender(unit, plan));
}

// The model's pass: every fragment of every touched tile, shaded and blended.
std::size_t drawModel(const Preparation& p, const BlendUnit& unit, const kernels::ChannelPlan& plan,
                      const SplatUnitConfig& config, TilePool& pool, std::uint32_t* codes,
                      std::atomic<std::uint8_t>* changed) {
  return withBlender(unit, plan, config, [&](const auto& blend) {
    return withShader(p, [&](const auto& shade) {
      return pool.run([&](std::uint32_t tile) { return drawModelTile(p, tile, shade, blend, codes, changed); });
    });
  });
}

// The model's fragments, shaded once for many formats: per tile, each fragment's pixel and
// alpha in draw order, and where each of the tile's splats ends.
struct Fragment {
  std::uint32_t pixel;
  float alpha;
};
struct TileFragments {
  std::vector<Fragment> fragments;
  std::vector<std::uint32_t> ends;  // per entry of the tile's splat list
};

// The most fragments the tiles' coverage boxes could hold (discarded ones included).
std::size_t fragmentBound(const Preparation& p) {
  std::size_t bound = 0;
  for (std::uint32_t tile : p.work) {
    const TileRect t = tileRect(p, tile);
    for (std::uint32_t n : p.tiles[tile]) {
      const SplatDraw& b = p.draws[n];
      const std::int64_t w = std::min<std::int64_t>(b.x1, t.x1) - std::max<std::int64_t>(b.x0, t.x0) + 1;
      const std::int64_t h = std::min<std::int64_t>(b.y1, t.y1) - std::max<std::int64_t>(b.y0, t.y0) + 1;
      if (w > 0 && h > 0) bound += std::size_t(w * h);
    }
  }
  return bound;
}

std::vector<TileFragments> shadeFragments(const Preparation& p, TilePool& pool) {
  std::vector<TileFragments> cache(p.tiles.size());
  withShader(p, [&](const auto& shade) {
    return pool.run([&](std::uint32_t tile) {
      const TileRect t = tileRect(p, tile);
      std::vector<float> row(std::size_t(p.ts));
      TileFragments& out = cache[tile];
      out.ends.reserve(p.tiles[tile].size());
      for (std::uint32_t n : p.tiles[tile]) {
        shadeSplat(p, t, n, shade, row.data(),
                   [&](std::size_t pixel, float alpha) { out.fragments.push_back({std::uint32_t(pixel), alpha}); });
        out.ends.push_back(std::uint32_t(out.fragments.size()));
      }
      out.fragments.shrink_to_fit();
      return std::size_t(0);
    });
  });
  return cache;
}

// The model's pass over shaded fragments.
std::size_t drawModelCached(const Preparation& p, const std::vector<TileFragments>& cache, const BlendUnit& unit,
                            const kernels::ChannelPlan& plan, const SplatUnitConfig& config, TilePool& pool,
                            std::uint32_t* codes, std::atomic<std::uint8_t>* changed) {
  return withBlender(unit, plan, config, [&](const auto& blend) {
    return pool.run([&](std::uint32_t tile) {
      const TileFragments& t = cache[tile];
      const std::vector<std::uint32_t>& splats = p.tiles[tile];
      std::uint32_t begin = 0;
      for (std::size_t j = 0; j < splats.size(); ++j) {
        const std::uint32_t n = splats[j], end = t.ends[j];
        if (begin == end) continue;
        const glm::vec4 colorAlpha = p.draws[n].colorAlpha;
        bool modelChanged = false;
        for (std::uint32_t i = begin; i < end; ++i) {
          const Fragment& f = t.fragments[i];
          modelChanged |= blend(&codes[std::size_t(f.pixel) * 4], colorAlpha, f.alpha, (std::uint64_t(f.pixel) << 32) | n);
        }
        begin = end;
        if (modelChanged && !changed[n].load(std::memory_order_relaxed)) changed[n].store(1, std::memory_order_relaxed);
      }
      return t.fragments.size();
    });
  });
}

// The float64 reference's pass.
std::size_t drawReference(const Preparation& p, const DrawList& list, BlendOperator op, TilePool& pool, double* image,
                          std::atomic<std::uint8_t>* changed) {
  const bool premultiplied = takesPremultiplied(op);
  const std::uint32_t width = p.width;
  return pool.run([&](std::uint32_t tile) {
    const int ts = p.ts;
    const std::int64_t tx0 = std::int64_t(tile % p.tilesX) * ts, ty0 = std::int64_t(tile / p.tilesX) * ts;
    const std::int64_t tx1 = std::min<std::int64_t>(tx0 + ts, p.width) - 1, ty1 = std::min<std::int64_t>(ty0 + ts, p.height) - 1;
    std::size_t fragments = 0;
    for (std::uint32_t n : p.tiles[tile]) {
      const DrawItem& item = list.items[n];
      bool referenceChanged = false;
      const glm::dvec2 c = item.projected.centerPx;
      const double r = item.projected.coverPx;
      const double a0 = item.alpha * item.projected.alphaScale;
      const std::int64_t x0 = std::max<std::int64_t>(tx0, std::int64_t(std::floor(c.x - r - 0.5)));
      const std::int64_t x1 = std::min<std::int64_t>(tx1, std::int64_t(std::ceil(c.x + r)));
      const std::int64_t y0 = std::max<std::int64_t>(ty0, std::int64_t(std::floor(c.y - r - 0.5)));
      const std::int64_t y1 = std::min<std::int64_t>(ty1, std::int64_t(std::ceil(c.y + r)));
      for (std::int64_t y = y0; y <= y1; ++y)
        for (std::int64_t x = x0; x <= x1; ++x) {
          const glm::dvec2 coordinate = footprintCoordinate64(list.frame, item.projected.setup, {x + 0.5, y + 0.5});
          if (!(coordinate.x < 1.0)) continue;
          ++fragments;
          const double alpha = a0 * sampleTable(p.tableD, coordinate.x) * coordinate.y;
          double* d = &image[(std::size_t(y) * width + std::size_t(x)) * 4];
          const double before[4] = {d[0], d[1], d[2], d[3]};
          const double da = d[3];
          for (int ch = 0; ch < 4; ++ch) {
            const double s = ch == 3 ? alpha : item.color[ch] * (premultiplied ? alpha : 1.0);
            switch (op) {
              case BlendOperator::OverPremultiplied: d[ch] = s + d[ch] * (1.0 - alpha); break;
              case BlendOperator::OverStraight: d[ch] = (ch == 3 ? s : s * alpha) + d[ch] * (1.0 - alpha); break;
              case BlendOperator::Under: d[ch] = s * (1.0 - da) + d[ch]; break;
              case BlendOperator::Additive: d[ch] = s + d[ch]; break;
            }
          }
          // A change within double rounding noise (white over opaque white) is no contribution.
          for (int ch = 0; ch < 4; ++ch) referenceChanged |= std::abs(d[ch] - before[ch]) > 0x1p-40 * std::abs(before[ch]);
        }
      if (referenceChanged && !changed[n].load(std::memory_order_relaxed)) changed[n].store(1, std::memory_order_relaxed);
    }
    return fragments;
  });
}

using Flags = std::vector<std::atomic<std::uint8_t>>;

// The model's half of a simulation into `result`, given the reference's (when it ran).
void runModel(const Preparation& p, const DrawList& list, const ColorFacts& facts, const BlendUnit& unit,
              const SplatUnitConfig& config, TilePool& pool, const Flags* referenceChanged,
              const std::vector<TileFragments>* cache, SimulationResult& result) {
  const kernels::ChannelPlan plan = channelPlan(facts, unit.op(), config);
  result.channelsComputed = plan.count;
  result.codes.assign(std::size_t(p.width) * p.height * 4, 0);
  Flags modelChanged(list.items.size());
  if (config.model && cache)
    result.modelFragments = drawModelCached(p, *cache, unit, plan, config, pool, result.codes.data(), modelChanged.data());
  else if (config.model)
    result.modelFragments = drawModel(p, unit, plan, config, pool, result.codes.data(), modelChanged.data());
  result.model.resize(result.codes.size());
  for (std::size_t i = 0; i < result.codes.size(); ++i) result.model[i] = config.formats[i % 4].decode(result.codes[i]);
  if (config.model && referenceChanged)
    for (std::size_t n = 0; n < list.items.size(); ++n)
      if ((*referenceChanged)[n].load() && !modelChanged[n].load()) {
        result.vanished.push_back(list.items[n].index);
        result.vanishedDepthOverK.push_back(list.items[n].projected.depth / list.frame.k);
      }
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

}  // namespace

SimulationResult simulate(const DrawList& list, KernelType kernel, BlendOperator op, const SplatUnitConfig& config) {
  const BlendUnit blend(op, config.policy, config.formats, config.rounding, config.roundingGiven);
  const Preparation p = prepare(list, kernel, config);
  SimulationResult result = emptyResult(list, p);
  TilePool pool(p, config, int(config.model) + int(config.reference));
  result.reference.assign(std::size_t(p.width) * p.height * 4, 0.0);
  Flags referenceChanged(list.items.size());
  if (config.reference)
    result.referenceFragments = drawReference(p, list, op, pool, result.reference.data(), referenceChanged.data());
  runModel(p, list, colorFacts(list, p), blend, config, pool, config.reference ? &referenceChanged : nullptr, nullptr,
           result);
  return result;
}

struct PreparedSimulation::State {
  const DrawList& list;
  BlendOperator op;
  SplatUnitConfig config;
  Preparation p;
  std::vector<double> reference;
  Flags referenceChanged;
  std::size_t referenceFragments = 0;
  std::vector<TileFragments> fragments;  // empty: shaded again for each format
  ColorFacts facts;
  SimulationResult scratch;  // measure()'s buffers
  // measure()'s earlier runs that a minifloat with more exponent bits can reuse, by the formats
  // with the minifloats' exponent bits left out (reuseKey).
  struct Earlier {
    ChannelFormats formats;
    std::vector<std::uint32_t> codes;
    std::vector<std::uint8_t> normal;                 // per pixel: every blend there normalOnly
    std::vector<std::vector<std::uint64_t>> changed;  // per tile, a bit per fragment: its codes changed
    std::size_t bytes() const {
      std::size_t b = codes.size() * sizeof(std::uint32_t) + normal.size();
      for (const auto& c : changed) b += c.size() * sizeof(std::uint64_t);
      return b;
    }
  };
  std::map<std::string, Earlier> earlier;  // at most config.fragmentCacheBytes together
  std::size_t earlierBytes = 0;
  Earlier spare;  // the buffers of the run an Earlier replaced, for the next run
};

PreparedSimulation::PreparedSimulation(const DrawList& list, KernelType kernel, BlendOperator op,
                                       const SplatUnitConfig& base)
    : state_(new State{list, op, base, prepare(list, kernel, base), {}, Flags(list.items.size()), 0, {}, {}, {}}) {
  State& s = *state_;
  s.facts = colorFacts(list, s.p);
  SplatUnitConfig quiet = base;
  quiet.progress = nullptr;
  s.reference.assign(std::size_t(s.p.width) * s.p.height * 4, 0.0);
  if (base.reference) {
    TilePool pool(s.p, quiet, 1);
    s.referenceFragments = drawReference(s.p, list, op, pool, s.reference.data(), s.referenceChanged.data());
  }
  if (base.model && fragmentBound(s.p) * sizeof(Fragment) <= base.fragmentCacheBytes) {
    TilePool pool(s.p, quiet, 1);
    s.fragments = shadeFragments(s.p, pool);
  }
}

PreparedSimulation::~PreparedSimulation() = default;

SimulationResult PreparedSimulation::run(const ChannelFormats& formats) const {
  const State& s = *state_;
  SplatUnitConfig config = s.config;
  config.formats = formats;
  const BlendUnit blend(s.op, config.policy, config.formats, config.rounding, config.roundingGiven);
  SimulationResult result = emptyResult(s.list, s.p);
  result.reference = s.reference;
  result.referenceFragments = s.referenceFragments;
  TilePool pool(s.p, config, 1);
  runModel(s.p, s.list, s.facts, blend, config, pool, config.reference ? &s.referenceChanged : nullptr,
           s.fragments.empty() ? nullptr : &s.fragments, result);
  return result;
}

namespace {

// The formats with each minifloat's exponent bits left out: runs with equal keys differ only
// in the minifloats' exponent bits.
std::string reuseKey(const ChannelFormats& formats) {
  std::string key;
  for (const NumberFormat& f : formats) {
    NumberFormat g = f;
    if (g.family == FormatFamily::Minifloat) g.exponentBits = 8;
    key += g.name() + (f.family == FormatFamily::Minifloat ? "~" : "") + "/";
  }
  return key;
}

// The code of a normal (or zero) value of `from` in `to`, a minifloat with the same mantissa
// and at least as many exponent bits.
std::uint32_t widen(std::uint32_t code, const NumberFormat& from, const NumberFormat& to) {
  if (from == to || code == 0) return code;
  const int biasFrom = (1 << (from.exponentBits - 1)) - 1, biasTo = (1 << (to.exponentBits - 1)) - 1;
  return code + (std::uint32_t(biasTo - biasFrom) << from.mantissaBits);
}

}  // namespace

// With the exact policy rounding to nearest even, measure() also notes per pixel whether every
// blend there was normalOnly (blend_kernels.h): every minifloat value it produced was zero or a
// normal number of its format, rounded without overflow. A later format that differs only in
// having more exponent bits on those minifloats (e5m6 after e4m6, say) has at least that normal
// range and the same mantissa, so at such a pixel it rounds every exact value to the same value,
// step by step from the same start (zero): the pixel's values, and whether each fragment changed
// its code, are the earlier run's. Only the other pixels are blended again; the codes of the
// reused ones are the earlier codes with the exponent rebiased.
ErrorMetrics PreparedSimulation::measure(const ChannelFormats& formats) {
  State& s = *state_;
  SplatUnitConfig config = s.config;
  config.formats = formats;
  const BlendUnit blend(s.op, config.policy, config.formats, config.rounding, config.roundingGiven);
  SimulationResult& result = s.scratch;
  result.vanished.clear();
  result.vanishedDepthOverK.clear();
  TilePool pool(s.p, config, 1);
  const bool anyMinifloat = std::any_of(formats.begin(), formats.end(),
                                        [](const NumberFormat& f) { return f.family == FormatFamily::Minifloat; });
  const bool tracked = anyMinifloat && config.model && !s.fragments.empty() && config.policy == ArithmeticPolicy::Exact &&
                       config.rounding.mode == RoundingMode::NearestEven &&
                       (s.op == BlendOperator::OverPremultiplied || s.op == BlendOperator::Additive ||
                        s.op == BlendOperator::OverStraight);
  if (!tracked) {
    runModel(s.p, s.list, s.facts, blend, config, pool, config.reference ? &s.referenceChanged : nullptr,
             s.fragments.empty() ? nullptr : &s.fragments, result);
    return measureError(result.model, s.reference, result.vanished.size());
  }

  // An earlier run this one can reuse: equal formats but for more exponent bits here.
  const std::string key = reuseKey(formats);
  const State::Earlier* before = nullptr;
  if (const auto it = s.earlier.find(key); it != s.earlier.end()) {
    bool wider = true;
    for (int c = 0; c < 4; ++c) wider = wider && it->second.formats[c].exponentBits <= formats[c].exponentBits;
    if (wider) before = &it->second;
  }
  State::Earlier now = std::move(s.spare);  // its buffers' capacity, not their contents
  now.formats = formats;
  const std::size_t pixels = std::size_t(s.p.width) * s.p.height;
  now.codes.assign(pixels * 4, 0);
  now.normal.assign(pixels, 1);
  now.changed.resize(s.fragments.size());
  Flags modelChanged(s.list.items.size());
  const kernels::ChannelPlan plan = channelPlan(s.facts, s.op, config);
  auto draw = [&](const auto& kernel) {
    return pool.run([&](std::uint32_t tile) {
      const TileFragments& t = s.fragments[tile];
      const std::vector<std::uint32_t>& splats = s.p.tiles[tile];
      std::vector<std::uint64_t>& changed = now.changed[tile];
      changed.assign((t.fragments.size() + 63) / 64, 0);
      const std::uint64_t* earlierChanged = before ? before->changed[tile].data() : nullptr;
      std::uint64_t word = 0;  // the bits of fragments 64 (i / 64) to i
      std::uint32_t begin = 0;
      for (std::size_t j = 0; j < splats.size(); ++j) {
        const std::uint32_t n = splats[j], end = t.ends[j];
        if (begin == end) continue;
        const glm::vec4 colorAlpha = s.p.draws[n].colorAlpha;
        bool splatChanged = false;
        for (std::uint32_t i = begin; i < end; ++i) {
          const Fragment& f = t.fragments[i];
          bool fragmentChanged;
          if (before && before->normal[f.pixel]) {
            fragmentChanged = (earlierChanged[i / 64] >> (i % 64)) & 1;
          } else {
            bool normalOnly;
            fragmentChanged = kernel.blendTracked(&now.codes[std::size_t(f.pixel) * 4], colorAlpha, f.alpha,
                                                  (std::uint64_t(f.pixel) << 32) | n, normalOnly);
            if (!normalOnly) now.normal[f.pixel] = 0;
          }
          word |= std::uint64_t(fragmentChanged) << (i % 64);
          if (i % 64 == 63) changed[i / 64] = word, word = 0;
          splatChanged |= fragmentChanged;
        }
        begin = end;
        if (splatChanged && !modelChanged[n].load(std::memory_order_relaxed))
          modelChanged[n].store(1, std::memory_order_relaxed);
      }
      if (t.fragments.size() % 64) changed[t.fragments.size() / 64] = word;
      return t.fragments.size();
    });
  };
  using Op = BlendOperator;
  if (s.op == Op::OverPremultiplied) result.modelFragments = draw(kernels::ExactBlender<Op::OverPremultiplied>(blend, plan));
  else if (s.op == Op::Additive) result.modelFragments = draw(kernels::ExactBlender<Op::Additive>(blend, plan));
  else result.modelFragments = draw(kernels::ExactBlender<Op::OverStraight>(blend, plan));
  if (before)
    for (std::size_t pixel = 0; pixel < pixels; ++pixel) {
      if (!before->normal[pixel]) continue;
      for (int c = 0; c < 4; ++c)
        now.codes[pixel * 4 + c] = widen(before->codes[pixel * 4 + c], before->formats[c], formats[c]);
    }

  result.channelsComputed = plan.count;
  result.model.resize(now.codes.size());
  for (std::size_t i = 0; i < now.codes.size(); ++i) result.model[i] = formats[i % 4].decode(now.codes[i]);
  std::size_t vanished = 0;
  if (config.reference)
    for (std::size_t n = 0; n < s.list.items.size(); ++n)
      vanished += s.referenceChanged[n].load() && !modelChanged[n].load();
  const ErrorMetrics error = measureError(result.model, s.reference, vanished);
  // Keep this run for a wider format, within the memory allowed (it replaces the earlier run
  // of its key, whose buffers the next run takes over).
  const auto kept = s.earlier.find(key);
  const std::size_t replaced = kept != s.earlier.end() ? kept->second.bytes() : 0;
  if (s.earlierBytes - replaced + now.bytes() <= config.fragmentCacheBytes) {
    s.earlierBytes = s.earlierBytes - replaced + now.bytes();
    std::swap(s.earlier[key], now);
  }
  s.spare = std::move(now);
  return error;
}

}  // namespace psplat::hw

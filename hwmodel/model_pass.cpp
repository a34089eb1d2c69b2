// The model's pass: the fragment stage (the general shadeFragment, or the sphere-in-the-plane
// shader inlined) and the blend loop over every touched tile, with the kernel the policy,
// operator and formats call for; and the same pass split in two, the fragments shaded once and
// blended for each format.
#include <algorithm>
#include <cmath>

#include "hwmodel/blend_kernels.h"
#include "hwmodel/simulation.h"

namespace psplat::hw::sim {
namespace {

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
  for (std::uint32_t n : p.modelSplats(tile)) {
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
    if (unit.op() == Op::Under) return f(kernels::ExactBlender<Op::Under>(unit, plan));
  }
  return f(kernels::GeneralBlender(unit, plan));
}

// Call `f(blender)` with `inner`, behind early termination's test and the merge when `et` is
// given (et_state.h).
template <class Blender, class F>
std::size_t withGate(const Blender& inner, EtState* et, MergeState* merge, const BlendUnit& unit, F&& f) {
  if (!et) return f(inner);
  return f(EtGate<Blender>(inner, *et, merge, unit.formats()[3]));
}

}  // namespace

TileStop::TileStop(const Preparation& p, const SplatUnitConfig& config)
    : p_(p), formats_(config.formats), reference_(config.merge.enabled() ? nullptr : config.stopReference),
      bound_(config.stopAboveLsb8) {}

// The tile's largest error as ErrorMetrics::maxErrorLsb8 reads it (a NaN is the largest).
void TileStop::check(std::uint32_t tile, const std::uint32_t* codes) {
  if (!reference_) return;
  const TileRect t = tileRect(p_, tile);
  const double* reference = reference_->data();
  double worst = 0.0;
  for (std::int64_t y = t.y0; y <= t.y1; ++y)
    for (std::int64_t x = t.x0; x <= t.x1; ++x)
      for (int c = 0; c < 4; ++c) {
        const std::size_t i = (std::size_t(y) * p_.width + std::size_t(x)) * 4 + std::size_t(c);
        const double d = std::abs(formats_[c].decode(codes[i]) - reference[i]) * 255.0;
        worst = std::isnan(d) ? INFINITY : std::max(worst, d);
      }
  double seen = worst_.load(std::memory_order_relaxed);
  while (worst > seen && !worst_.compare_exchange_weak(seen, worst, std::memory_order_relaxed)) {
  }
  if (!(worst <= bound_)) stopped_.store(true, std::memory_order_relaxed);
}

// The model's pass: every fragment of every touched tile, shaded and blended.
std::size_t drawModel(const Preparation& p, const BlendUnit& unit, const kernels::ChannelPlan& plan,
                      const SplatUnitConfig& config, TilePool& pool, std::uint32_t* codes,
                      std::atomic<std::uint8_t>* changed, EtState* et, MergeState* merge, TileStop* stop) {
  return withBlender(unit, plan, config, [&](const auto& kernel) {
    return withGate(kernel, et, merge, unit, [&](const auto& blend) {
    return withShader(p, [&](const auto& shade) {
      return pool.run([&](std::uint32_t tile) -> std::size_t {
        if (stop && stop->stopped()) return 0;
        const std::size_t fragments = drawModelTile(p, tile, shade, blend, codes, changed);
        if (stop) stop->check(tile, codes);
        return fragments;
      });
    });
    });
  });
}

std::vector<TileFragments> shadeFragments(const Preparation& p, TilePool& pool) {
  std::vector<TileFragments> cache(p.tiles.size());
  withShader(p, [&](const auto& shade) {
    return pool.run([&](std::uint32_t tile) {
      const TileRect t = tileRect(p, tile);
      std::vector<float> row(std::size_t(p.ts));
      TileFragments& out = cache[tile];
      out.ends.reserve(p.modelSplats(tile).size());
      for (std::uint32_t n : p.modelSplats(tile)) {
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
                            std::uint32_t* codes, std::atomic<std::uint8_t>* changed, EtState* et,
                            MergeState* merge, TileStop* stop) {
  return withBlender(unit, plan, config, [&](const auto& kernel) {
    return withGate(kernel, et, merge, unit, [&](const auto& blend) {
    return pool.run([&](std::uint32_t tile) -> std::size_t {
      if (stop && stop->stopped()) return 0;
      const TileFragments& t = cache[tile];
      const std::vector<std::uint32_t>& splats = p.modelSplats(tile);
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
      if (stop) stop->check(tile, codes);
      return t.fragments.size();
    });
    });
  });
}

}  // namespace psplat::hw::sim

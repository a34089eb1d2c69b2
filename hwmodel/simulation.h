// What the splat unit's simulation (splat_unit.cpp) shares between its parts, not part of its
// interface: the frame set up once for every format (simulation_setup.cpp: the tables, the vertex
// stage's coverage, the binning into tiles, the colour channels' plan), the threads that draw the
// tiles, the model's pass (model_pass.cpp: the fragment stage and the blend loop), the float64
// reference's pass (reference_pass.cpp), and PreparedSimulation's state, whose measure() reuses
// earlier formats' runs (format_reuse.cpp).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/parallel.h"
#include "hwmodel/blend_plan.h"
#include "hwmodel/et_state.h"
#include "hwmodel/splat_unit.h"

namespace psplat::hw::sim {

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
  // The model's order of each tile's splats where the sort knobs change it (stage_model.h);
  // empty: tiles' (the reference always draws tiles').
  std::vector<std::vector<std::uint32_t>> modelTiles;
  const std::vector<std::uint32_t>& modelSplats(std::uint32_t tile) const {
    return modelTiles.empty() ? tiles[tile] : modelTiles[tile];
  }
};

Preparation prepare(const DrawList& list, KernelType kernel, const SplatUnitConfig& config);

// The tile's pixel range.
struct TileRect {
  std::int64_t x0, y0, x1, y1;
};
TileRect tileRect(const Preparation& p, std::uint32_t tile);

// What the splats' colours say about their channels: which are exactly 1 in every splat, and
// which pairs are equal in every splat.
struct ColorFacts {
  bool one[3] = {true, true, true};
  bool same[3][3] = {};  // same[c][e], e < c
};

// The splats' colours as uploaded (the vertex stage passes them on unchanged).
ColorFacts colorFacts(const DrawList& list, const Preparation& p);

// Which colour channels are computed and which are copies (not with stochastic rounding, whose
// draws differ by channel). A colour channel is a copy of alpha when every splat's colour there
// is exactly 1 and the operator premultiplies and blends colour and alpha alike (all but
// over-straight): its source c*a is then a, bit for bit. A colour channel is a copy of an
// earlier one when every splat gives both the same value.
kernels::ChannelPlan channelPlan(const ColorFacts& facts, BlendOperator op, const SplatUnitConfig& config);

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
std::size_t fragmentBound(const Preparation& p);

// Every touched tile's fragments, shaded once (model only).
std::vector<TileFragments> shadeFragments(const Preparation& p, TilePool& pool);

using Flags = std::vector<std::atomic<std::uint8_t>>;

// SplatUnitConfig::stopReference for one pass: each tile's pixels, once drawn, against the
// reference; past the bound, tiles not yet begun are skipped.
class TileStop {
 public:
  TileStop(const Preparation& p, const SplatUnitConfig& config);
  bool enabled() const { return reference_ != nullptr; }
  bool stopped() const { return stopped_.load(std::memory_order_relaxed); }
  // The largest error of the tiles checked, in steps of an 8-bit output: once stopped, a lower
  // bound of the whole image's, past the bound.
  double worstLsb8() const { return worst_.load(std::memory_order_relaxed); }
  void check(std::uint32_t tile, const std::uint32_t* codes);

 private:
  const Preparation& p_;
  const ChannelFormats& formats_;
  const std::vector<double>* reference_;
  double bound_;  // in steps of an 8-bit output
  std::atomic<bool> stopped_{false};
  std::atomic<double> worst_{0.0};
};

// The model's pass: every fragment of every touched tile, shaded and blended into `codes`;
// changed[n] is set when splat n changed a code. Returns the fragments blended. With `et`, every
// fragment passes early termination's test and `merge` (when given) first (et_state.h).
std::size_t drawModel(const Preparation& p, const BlendUnit& unit, const kernels::ChannelPlan& plan,
                      const SplatUnitConfig& config, TilePool& pool, std::uint32_t* codes,
                      std::atomic<std::uint8_t>* changed, EtState* et = nullptr, MergeState* merge = nullptr,
                      TileStop* stop = nullptr);
// The same over fragments shadeFragments shaded.
std::size_t drawModelCached(const Preparation& p, const std::vector<TileFragments>& cache, const BlendUnit& unit,
                            const kernels::ChannelPlan& plan, const SplatUnitConfig& config, TilePool& pool,
                            std::uint32_t* codes, std::atomic<std::uint8_t>* changed, EtState* et = nullptr,
                            MergeState* merge = nullptr, TileStop* stop = nullptr);

// The float64 reference's pass.
std::size_t drawReference(const Preparation& p, const DrawList& list, BlendOperator op, TilePool& pool, double* image,
                          std::atomic<std::uint8_t>* changed);

// The model's half of a simulation into `result`, given the reference's (when it ran).
void runModel(const Preparation& p, const DrawList& list, const ColorFacts& facts, const BlendUnit& unit,
              const SplatUnitConfig& config, TilePool& pool, const Flags* referenceChanged,
              const std::vector<TileFragments>* cache, SimulationResult& result);

// The result before either pass: the sizes, k and the counts of splats and tiles.
SimulationResult emptyResult(const DrawList& list, const Preparation& p);

}  // namespace psplat::hw::sim

namespace psplat::hw {

struct PreparedSimulation::State {
  const DrawList& list;
  BlendOperator op;
  SplatUnitConfig config;
  sim::Preparation p;
  std::vector<double> reference;
  sim::Flags referenceChanged;
  std::size_t referenceFragments = 0;
  std::vector<sim::TileFragments> fragments;  // empty: shaded again for each format
  sim::ColorFacts facts;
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

}  // namespace psplat::hw

// The splat unit: lavapipe's coverage rules, agreement with the float64 reference, independence
// from tiling and threads, and the far-field splats an 8-bit buffer loses.
#include <gtest/gtest.h>

#include <cstring>
#include <set>
#include <tuple>

#include "hwmodel/error_metrics.h"
#include "hwmodel/splat_unit.h"
#include "scenes/generators.h"
#include "tests/common/random_scenes.h"
#include "tests/common/small_checkerboard.h"

namespace psplat::hw {
namespace {

ChannelFormats all(const NumberFormat& f) { return {f, f, f, f}; }

using Range = std::pair<std::int64_t, std::int64_t>;

// The pixels [first, last] a point of `size` pixels centred at `centre` covers on one axis.
std::pair<std::int64_t, std::int64_t> pointPixels(double centre, double size) {
  const std::int64_t c = snapToSubpixel(float(centre), 8), s = snapToSubpixel(float(size), 8);
  std::int64_t first, last;
  coveredRange(2 * c - s, 2 * c + s, 8, first, last);
  return {first, last};
}

TEST(Coverage, FollowsTheTopLeftRuleOnTheSnappedCentre) {
  // A pixel is covered when c - S/2 <= i + 0.5 < c + S/2.
  EXPECT_EQ(pointPixels(10.5, 2.0), Range(9, 10));   // centres 9.5, 10.5
  EXPECT_EQ(pointPixels(10.0, 2.0), Range(9, 10));   // edges 9 (in) and 11 (out)
  EXPECT_EQ(pointPixels(10.0, 1.0), Range(9, 9));    // 9.5 on the left edge: in
  EXPECT_EQ(pointPixels(10.5, 1.0), Range(10, 10));  // one fragment
  EXPECT_EQ(pointPixels(10.5, 3.0), Range(9, 11));
  // Snapping: 10.0 + 1/1024 snaps to 10.0, so pixel 9 stays covered by a size-1 point.
  EXPECT_EQ(pointPixels(10.0 + 1.0 / 1024, 1.0), Range(9, 9));
  EXPECT_EQ(pointPixels(10.0 + 1.0 / 256, 1.0), Range(10, 10));
  // A centre exactly half a unit off the grid rounds up (away from zero), as lavapipe does:
  // 353.923828125 snaps to 353.92578125, moving the right edge of a 5.15625 px point from
  // 356.5 (pixel 356 out) to 356.50390625 (in). Nearest-even would leave pixel 356 out.
  EXPECT_EQ(pointPixels(353.923828125, 5.15625), Range(351, 356));
}

Scene smallScene(Composite composite) {
  Scene scene = test::smallCheckerboard();
  scene.composite = composite;
  return scene;
}

SimulationResult run(const Scene& scene, const SplatUnitConfig& config, bool showK = false) {
  const DrawList list = prepareDrawList(scene, showK, config.maxPointSize);
  return simulate(list, scene.kernel.type, blendOperatorFor(scene.composite), config);
}

TEST(SplatUnit, Binary32ModelStaysWithinFloat32RoundingOfTheReference) {
  // Snapping the sprite's square to 1/256 px can drop or add a pixel whose centre lies within
  // 1/512 px of the footprint's edge, where a radius-2 Gaussian footprint is still ~2e-5 of its
  // peak; float32 geometry and table entries add ~1e-6. Bound: 3e-5 of the largest value.
  for (Composite composite : {Composite::Over, Composite::Xray}) {
    SplatUnitConfig config;
    config.formats = all(binary32Format());
    const SimulationResult r = run(smallScene(composite), config);
    const ErrorMetrics e = measureError(r);
    const double peak = *std::max_element(r.reference.begin(), r.reference.end());
    EXPECT_LT(e.maxAbsError, 3e-5 * std::max(1.0, peak)) << toString(composite) << " peak " << peak;
    EXPECT_GT(r.modelFragments, 10000u);
    EXPECT_EQ(e.vanishedSplats, 0u);
  }
}

TEST(SplatUnit, TilesAndThreadsDoNotChangeASingleBit) {
  SplatUnitConfig one;
  one.formats = all(parseNumberFormat("e5m6", "test"));
  one.rounding = {RoundingMode::Stochastic, 11};
  one.threads = 1;
  one.tileSize = 64;
  SplatUnitConfig many = one;
  many.threads = 3;
  many.tileSize = 7;
  const Scene scene = smallScene(Composite::Over);
  EXPECT_EQ(run(scene, one).codes, run(scene, many).codes);
}

TEST(SplatUnit, ComputesOnlyTheChannelsTheSplatsDistinguish) {
  // Red (1,0,0) and white (1,1,1): blue always equals green, and red, 1 in every splat, equals
  // alpha (its source 1 * a is a); both are copied, not computed.
  SplatUnitConfig config;
  const SimulationResult r = run(smallScene(Composite::Over), config);
  EXPECT_EQ(r.channelsComputed, 2);
  for (std::size_t p = 0; p < r.codes.size(); p += 4) {
    ASSERT_EQ(r.codes[p + 1], r.codes[p + 2]);
    ASSERT_EQ(r.codes[p + 0], r.codes[p + 3]);
  }
  // over-straight blends colour with Sa and alpha with 1: red is no copy of alpha there.
  const DrawList list = prepareDrawList(smallScene(Composite::Over), false, config.maxPointSize);
  EXPECT_EQ(simulate(list, KernelType::Gaussian, BlendOperator::OverStraight, config).channelsComputed, 3);
  // Stochastic rounding draws differently per channel: every channel is computed.
  config.rounding = {RoundingMode::Stochastic, 3};
  EXPECT_EQ(run(smallScene(Composite::Over), config).channelsComputed, 4);
}

// 64 x 48 pixels, focal length 24 px, every splat at depth 24: one world unit is one pixel.
// Splats of radius 1.5 px centred at (8, 8), (40, 24), (56, 40) and (32, 16), one behind the
// camera and one far right of the image.
Scene fourSplats() {
  Scene scene;
  scene.image = {64, 48};
  scene.camera.eye = {0, 0, 0};
  scene.camera.target = {0, 0, 1};
  scene.camera.up = {0, -1, 0};  // image +y is world +y
  scene.camera.fovYDeg = 90.0;
  scene.spacing = 1.0;
  scene.aa = AAMode::None;
  scene.kernel = {KernelType::Gaussian, 1.5};
  for (const glm::dvec2 px : {glm::dvec2(8, 8), glm::dvec2(40, 24), glm::dvec2(56, 40), glm::dvec2(32, 16),
                              glm::dvec2(200, 24)}) {
    Splat s;
    s.position = {px.x - 32.0, px.y - 24.0, 24.0};
    scene.splats.push_back(s);
  }
  Splat behind;
  behind.position = {0.0, 0.0, -5.0};
  scene.splats.push_back(behind);
  return scene;
}

// The tiles of side `tile` holding a pixel that `values` (4 per pixel) gives a non-zero alpha.
std::size_t tilesWithAlpha(const std::vector<double>& values, std::uint32_t width, int tile) {
  std::set<std::pair<std::size_t, std::size_t>> tiles;
  for (std::size_t p = 0; p < values.size() / 4; ++p)
    if (values[p * 4 + 3] > 0.0) tiles.insert({p % width / tile, p / width / tile});
  return tiles.size();
}

TEST(SplatUnit, DrawsExactlyTheTilesItsSplatsCover) {
  // Tiles of 16: (8, 8) lies in tile (0, 0), (40, 24) in (2, 1), (56, 40) in (3, 2), and
  // (32, 16) on the corner of (1, 0), (2, 0), (1, 1) and (2, 1): 6 of the 4 x 3 tiles. Tiles
  // of 8: each centre is on the corner of four, and (32, 16) and (40, 24) share tile (4, 2):
  // 15 of the 8 x 6. The image itself must agree: those tiles, and no others, hold alpha.
  const Scene scene = fourSplats();
  for (const auto& [tile, total, touched] : {std::tuple<int, std::size_t, std::size_t>{16, 12, 6}, {8, 48, 15}}) {
    SplatUnitConfig config;
    config.tileSize = tile;
    const SimulationResult r = run(scene, config);
    EXPECT_EQ(r.splatsDrawn, 4u) << tile;  // the two outside the view are culled
    EXPECT_EQ(r.tilesTotal, total) << tile;
    EXPECT_EQ(r.tilesTouched, touched) << tile;
    EXPECT_EQ(tilesWithAlpha(r.reference, r.width, tile), touched) << tile;
    EXPECT_EQ(tilesWithAlpha(r.model, r.width, tile), touched) << tile;
  }
}

// Every field of two results, bit for bit.
void expectIdentical(const SimulationResult& a, const SimulationResult& b, const std::string& what) {
  EXPECT_EQ(a.width, b.width) << what;
  EXPECT_EQ(a.height, b.height) << what;
  EXPECT_TRUE(a.codes == b.codes) << what;
  EXPECT_EQ(a.model.size(), b.model.size()) << what;
  EXPECT_EQ(0, std::memcmp(a.model.data(), b.model.data(), a.model.size() * sizeof(double))) << what;
  EXPECT_EQ(a.reference.size(), b.reference.size()) << what;
  EXPECT_EQ(0, std::memcmp(a.reference.data(), b.reference.data(), a.reference.size() * sizeof(double))) << what;
  EXPECT_EQ(a.splatsDrawn, b.splatsDrawn) << what;
  EXPECT_EQ(a.modelFragments, b.modelFragments) << what;
  EXPECT_EQ(a.referenceFragments, b.referenceFragments) << what;
  EXPECT_EQ(a.tilesTouched, b.tilesTouched) << what;
  EXPECT_EQ(a.tilesTotal, b.tilesTotal) << what;
  EXPECT_EQ(a.channelsComputed, b.channelsComputed) << what;
  EXPECT_EQ(a.vanished, b.vanished) << what;
  EXPECT_EQ(a.vanishedDepthOverK, b.vanishedDepthOverK) << what;
  EXPECT_EQ(a.k, b.k) << what;
}

struct KernelCase {
  ArithmeticPolicy policy;
  const char* color;
  const char* alpha;
  Rounding rounding;
};

// The specialised kernels and the inlined sphere shader against the general path
// (config.specialised = false: every fragment through shadeFragment and BlendUnit::blend), whole
// images bit for bit: the small checkerboard and random spheres and ellipsoids, both compositing
// modes, every footprint mapping, every policy with formats it serves.
TEST(SplatUnit, SpecialisedKernelsGiveTheGeneralPathsImagesBitForBit) {
  const KernelCase cases[] = {
      {ArithmeticPolicy::Lavapipe, "unorm8", "unorm8", {}},
      {ArithmeticPolicy::Lavapipe, "unorm16", "unorm16", {}},
      {ArithmeticPolicy::Lavapipe, "fp16", "fp16", {}},
      {ArithmeticPolicy::Exact, "unorm8", "unorm8", {}},
      {ArithmeticPolicy::Exact, "unorm13", "unorm13", {}},
      {ArithmeticPolicy::Exact, "unorm24", "unorm24", {RoundingMode::TowardZero, 0}},
      {ArithmeticPolicy::Exact, "e5m6-sat", "e5m6-sat", {}},
      {ArithmeticPolicy::Exact, "e4m12-sat", "e4m12-sat", {RoundingMode::NearestAway, 0}},
      {ArithmeticPolicy::Exact, "bf16-sat", "bf16-sat", {}},
      {ArithmeticPolicy::Exact, "e4m3", "e4m3", {}},
      {ArithmeticPolicy::Exact, "fp16", "fp16", {RoundingMode::Stochastic, 9}},
      {ArithmeticPolicy::Exact, "unorm8", "e5m6-sat", {}},
      {ArithmeticPolicy::Exact, "unorm10", "unorm10", {RoundingMode::Stochastic, 4}},
      {ArithmeticPolicy::RoundEach, "unorm12", "unorm12", {}},
  };
  std::vector<std::pair<std::string, Scene>> scenes;
  for (Composite composite : {Composite::Over, Composite::Xray}) {
    Scene board = smallScene(composite);
    scenes.emplace_back("checkerboard " + std::string(toString(composite)), board);
    Scene spheres = test::randomSplats({.seed = 5, .count = 300});
    spheres.composite = composite;
    scenes.emplace_back("spheres " + std::string(toString(composite)), spheres);
  }
  for (FootprintMode mapping : {FootprintMode::Plane, FootprintMode::Ray, FootprintMode::Exact}) {
    Scene ellipsoids = test::randomSplats({.seed = 6, .count = 200, .ellipsoids = true});
    ellipsoids.footprint = mapping;
    ellipsoids.aa = AAMode::Ewa;
    scenes.emplace_back("ellipsoids " + std::string(toString(mapping)), ellipsoids);
    Scene spheres = test::randomSplats({.seed = 7, .count = 200});
    spheres.footprint = mapping;
    scenes.emplace_back("spheres " + std::string(toString(mapping)), spheres);
  }
  for (const auto& [name, scene] : scenes) {
    const DrawList list = prepareDrawList(scene, false, 255.0);
    for (const KernelCase& c : cases) {
      SplatUnitConfig config;
      const NumberFormat fc = parseNumberFormat(c.color, "test"), fa = parseNumberFormat(c.alpha, "test");
      config.formats = {fc, fc, fc, fa};
      config.policy = c.policy;
      config.rounding = c.rounding;
      SplatUnitConfig general = config;
      general.specialised = false;
      for (BlendOperator op : {blendOperatorFor(scene.composite), BlendOperator::OverStraight, BlendOperator::Under}) {
        if (c.policy == ArithmeticPolicy::Lavapipe && op != blendOperatorFor(scene.composite)) continue;
        const std::string what = name + ", " + toString(c.policy) + " " + c.color + "/" + c.alpha + " " +
                                 toString(c.rounding) + ", " + toString(op);
        expectIdentical(simulate(list, scene.kernel.type, op, config), simulate(list, scene.kernel.type, op, general), what);
      }
    }
  }
}

TEST(SplatUnit, APreparedSimulationGivesWhatSimulateGivesForEachFormat) {
  for (const Scene& scene : {smallScene(Composite::Over), test::randomSplats({.seed = 8, .count = 300})}) {
    const DrawList list = prepareDrawList(scene, false, 255.0);
    SplatUnitConfig base;
    base.threads = 2;
    SplatUnitConfig uncached = base;
    uncached.fragmentCacheBytes = 0;  // shaded again for each format
    PreparedSimulation prepared(list, scene.kernel.type, blendOperatorFor(scene.composite), base);
    const PreparedSimulation again(list, scene.kernel.type, blendOperatorFor(scene.composite), uncached);
    for (const char* name : {"unorm4", "unorm8", "unorm16", "e5m6-sat", "fp16-sat", "bf16-sat", "fp32"}) {
      const NumberFormat f = parseNumberFormat(name, "test");
      SplatUnitConfig config = base;
      config.formats = all(f);
      const SimulationResult expected = simulate(list, scene.kernel.type, blendOperatorFor(scene.composite), config);
      expectIdentical(prepared.run(all(f)), expected, scene.name + " " + name);
      expectIdentical(again.run(all(f)), expected, scene.name + " " + name + " uncached");
      const ErrorMetrics a = prepared.measure(all(f)), b = measureError(expected);
      EXPECT_EQ(0, std::memcmp(&a.maxAbsError, &b.maxAbsError, sizeof(double))) << name;
      EXPECT_EQ(0, std::memcmp(&a.rmsError, &b.rmsError, sizeof(double))) << name;
      EXPECT_EQ(a.vanishedSplats, b.vanishedSplats) << name;
    }
  }
}

// measure() reuses the pixels where an earlier minifloat with fewer exponent bits stayed in its
// normal range; every number must be what a whole simulation gives, whether it reuses most
// pixels (the checkerboard: e6 after e5), some (e5 after e4) or few (faint splats far beyond k).
TEST(SplatUnit, MeasureReusesPixelsOfNarrowerMinifloatsWithoutChangingANumber) {
  Scene faint = smallScene(Composite::Over);
  faint.camera.eye = {30.0, 60.0, -400.0};
  Scene xray = smallScene(Composite::Xray);
  Scene withColour = test::randomSplats({.seed = 21, .count = 300});
  for (const Scene* scene : {&faint, &xray, &withColour}) {
    const DrawList list = prepareDrawList(*scene, false, 255.0);
    const BlendOperator op = blendOperatorFor(scene->composite);
    for (bool keepColor : {false, true}) {
      SplatUnitConfig base;
      PreparedSimulation prepared(list, scene->kernel.type, op, base);
      for (int mantissa : {3, 7})
        for (int exponent : {2, 3, 4, 5, 6, 8}) {
          const NumberFormat f = minifloatFormat(exponent, mantissa, true, true);
          const ChannelFormats formats = keepColor ? ChannelFormats{unormFormat(8), unormFormat(8), unormFormat(8), f} : all(f);
          SplatUnitConfig config = base;
          config.formats = formats;
          const ErrorMetrics a = prepared.measure(formats), b = measureError(simulate(list, scene->kernel.type, op, config));
          const std::string what = scene->name + " " + f.name() + (keepColor ? " (colour unorm8)" : "");
          EXPECT_EQ(0, std::memcmp(&a.maxAbsError, &b.maxAbsError, sizeof(double))) << what;
          EXPECT_EQ(0, std::memcmp(&a.rmsError, &b.rmsError, sizeof(double))) << what;
          EXPECT_EQ(a.vanishedSplats, b.vanishedSplats) << what;
        }
    }
  }
}

TEST(SplatUnit, ExactRoundingBeatsLavapipesPerProductRoundingInUnorm8) {
  SplatUnitConfig exact, lavapipe;
  lavapipe.policy = ArithmeticPolicy::Lavapipe;
  const Scene scene = smallScene(Composite::Over);
  const SimulationResult a = run(scene, exact), b = run(scene, lavapipe);
  EXPECT_NE(a.codes, b.codes);
  // Each blend rounds once (exact) or three times (lavapipe: the source and both products).
  // Errors of earlier layers decay only as (1 - a), so both drift by steps over many thin
  // layers; rounding once drifts less.
  EXPECT_LT(measureError(a).rmsError, measureError(b).rmsError);
}

// Splats all at d = 25k: beyond k the primitive keeps its screen size and its alpha falls as
// (k/d)^2 = 1/625, under the half step 1/510 of an 8-bit channel.
Scene farField() {
  Scene scene;
  scene.image = {64, 64};
  scene.camera.eye = {0, 0, 0};
  scene.camera.target = {0, 0, 1};
  scene.spacing = 1.0;
  scene.kernel = {KernelType::Gaussian, 2.0};
  const double f = 32.0 / std::tan(M_PI / 6.0), k = f;
  for (int i = 0; i < 20; ++i) {
    Splat s;
    const double d = 25.0 * k;
    s.position = {(i % 5 - 2) * 8.0 * d / f, (i / 5 - 2) * 8.0 * d / f, d};
    scene.splats.push_back(s);
  }
  return scene;
}

TEST(SplatUnit, Unorm8LosesSplatsAt25KAndUnorm10FirstKeepsThem) {
  std::size_t vanished[17] = {};
  for (int bits = 8; bits <= 16; ++bits) {
    SplatUnitConfig config;
    config.formats = all(unormFormat(bits));
    vanished[bits] = run(farField(), config).vanished.size();
  }
  EXPECT_EQ(vanished[8], 20u);
  // Each centre sits on a pixel corner, 0.71 px from the nearest pixel centre (u = 0.35), where
  // the footprint is 0.58: alpha 0.00093, 0.47 of a 9-bit step, 0.95 of a 10-bit step.
  EXPECT_EQ(vanished[9], 20u);
  for (int bits = 10; bits <= 16; ++bits) EXPECT_EQ(vanished[bits], 0u) << bits;
}

}  // namespace
}  // namespace psplat::hw

namespace psplat::hw {
namespace {

// A pass-or-fail trial (SplatUnitConfig::stopReference) stops at the first tile past its bound
// and says so, and one within its bound is the whole simulation, bit for bit; so too
// PreparedSimulation::measure with a bound, front to back (the cached fragments' pass).
TEST(SplatUnit, ATrialStopsAtTheFirstTilePastItsBoundAndOneWithinItDrawsEveryTile) {
  const Scene scene = smallScene(Composite::Over);
  const DrawList list = prepareDrawList(scene, false, 255.0);
  for (BlendOperator op : {BlendOperator::OverPremultiplied, BlendOperator::Under}) {
    SplatUnitConfig config;
    config.formats = all(unormFormat(5));
    config.threads = 1;  // tiles in order: the first one past the bound is the last drawn
    const SimulationResult whole = simulate(list, scene.kernel.type, op, config);
    const double error = measureError(whole).maxErrorLsb8();
    ASSERT_GT(error, 1.0) << toString(op);
    ASSERT_GT(whole.tilesTouched, 2u);

    SplatUnitConfig trial = config;
    trial.reference = false;
    trial.stopReference = &whole.reference;
    trial.stopAboveLsb8 = 1e-6;
    const SimulationResult stopped = simulate(list, scene.kernel.type, op, trial);
    EXPECT_TRUE(stopped.stopped) << toString(op);
    EXPECT_LT(stopped.modelFragments, whole.modelFragments) << toString(op);
    EXPECT_GT(stopped.stoppedAtLsb8, 1e-6) << toString(op);  // the tiles drawn: a lower bound
    EXPECT_LE(stopped.stoppedAtLsb8, error) << toString(op);

    trial.stopAboveLsb8 = error;  // the whole image's largest error is within its own bound
    const SimulationResult within = simulate(list, scene.kernel.type, op, trial);
    EXPECT_FALSE(within.stopped) << toString(op);
    EXPECT_EQ(within.codes, whole.codes) << toString(op);

    PreparedSimulation prepared(list, scene.kernel.type, op, config);
    const ErrorMetrics all5 = prepared.measure(config.formats);
    EXPECT_FALSE(all5.partial);
    const ErrorMetrics early = prepared.measure(config.formats, 1e-6);
    EXPECT_TRUE(early.partial) << toString(op);
    EXPECT_GT(early.maxErrorLsb8(), 1e-6) << toString(op);
    EXPECT_LE(early.maxErrorLsb8(), error) << toString(op);
    const ErrorMetrics bounded = prepared.measure(config.formats, error);
    EXPECT_FALSE(bounded.partial) << toString(op);
    EXPECT_EQ(0, std::memcmp(&bounded.maxAbsError, &all5.maxAbsError, sizeof(double))) << toString(op);
  }
}

}  // namespace
}  // namespace psplat::hw

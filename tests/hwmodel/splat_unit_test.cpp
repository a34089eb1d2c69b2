// The splat unit: lavapipe's coverage rules, agreement with the float64 reference, independence
// from tiling and threads, and the far-field splats an 8-bit buffer loses.
#include <gtest/gtest.h>

#include <set>
#include <tuple>

#include "hwmodel/error_metrics.h"
#include "hwmodel/splat_unit.h"
#include "scenes/generators.h"
#include "test_scenes.h"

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
  // Red (1,0,0) and white (1,1,1): blue always equals green and is copied, not computed.
  SplatUnitConfig config;
  const SimulationResult r = run(smallScene(Composite::Over), config);
  EXPECT_EQ(r.channelsComputed, 3);
  for (std::size_t p = 0; p < r.codes.size(); p += 4) ASSERT_EQ(r.codes[p + 1], r.codes[p + 2]);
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

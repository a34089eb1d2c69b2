// The reference's layers (core/layers.h) against closed forms: one opaque splat's depth, id and
// normal; two splats on one ray, whose expected depth and winning id follow from their alphas,
// ties included; X-ray's unweighted mean; nothing drawn.
#include <gtest/gtest.h>

#include "core/layers.h"
#include "tests/common/axis_scenes.h"
#include "reference/ground_truth.h"

namespace psplat::ref {
namespace {

Scene axisScene(std::vector<Splat> splats) { return test::axisScene(std::move(splats)); }

Splat at(double z, float alpha, glm::vec3 normal = glm::vec3(0.0f)) { return test::axisSplat(z, alpha, normal); }

GroundTruth layersOf(const Scene& scene, int samples = 1) {
  GroundTruthOptions options;
  options.samples = samples;
  options.convergence = false;
  options.layers = true;
  return renderGroundTruth(scene, options);
}

constexpr std::size_t kCentre = 2 * 5 + 2;

TEST(ReferenceLayers, OneOpaqueSplatGivesItsDepthIdAndNormal) {
  Scene scene = axisScene({at(10.0, 1.0f, {0, 0, 1})});
  scene.splats[0].radius = 6.0f;  // 1.5 px on screen
  const GroundTruth g = layersOf(scene, 8);
  ASSERT_EQ(g.depth.size(), 25u);
  const double a = g.rgba[kCentre * 4 + 3];
  ASSERT_GT(a, 0.3);
  EXPECT_NEAR(g.depth[kCentre], 10.0, 1e-12);  // one splat: its depth wherever it is drawn
  EXPECT_EQ(g.id[kCentre], 0u);
  // Its normal, flipped to face the eye, times the pixel's alpha (blended like colour).
  EXPECT_NEAR(g.normal[kCentre * 3 + 2], -a, 1e-12);
  EXPECT_EQ(g.normal[kCentre * 3 + 0], 0.0);
  for (std::size_t p = 0; p < 25; ++p)
    if (g.rgba[p * 4 + 3] > 0.0) {
      EXPECT_NEAR(g.depth[p], 10.0, 1e-12) << p;
    }
}

TEST(ReferenceLayers, NothingDrawnIsZeroDepthAndNoSplat) {
  const Scene scene = axisScene({at(10.0, 1.0f)});
  const GroundTruth g = layersOf(scene, 1);
  EXPECT_EQ(g.rgba[0 * 4 + 3], 0.0);  // the corner: the splat's 1-unit radius at depth 10 misses it
  EXPECT_EQ(g.depth[0], 0.0);
  EXPECT_EQ(g.id[0], kNoSplat);
  EXPECT_EQ(g.normal[2], 0.0);
}

TEST(ReferenceLayers, TwoSplatsOnOneRayWeighDepthByAlphaTimesTransmittance) {
  // On the axis each splat's value is its alpha: the front one (index 1) a = 0.25 at depth 8,
  // the back one a = 1 at depth 12, behind transmittance 0.75.
  const GroundTruth g = layersOf(axisScene({at(12.0, 1.0f), at(8.0, 0.25f)}));
  EXPECT_NEAR(g.depth[kCentre], (8.0 * 0.25 + 12.0 * 0.75) / 1.0, 1e-12);
  EXPECT_EQ(g.id[kCentre], 0u);  // 0.75 > 0.25: the back splat shows most
  const GroundTruth front = layersOf(axisScene({at(12.0, 0.5f), at(8.0, 0.75f)}));
  EXPECT_NEAR(front.depth[kCentre], (8.0 * 0.75 + 12.0 * 0.125) / 0.875, 1e-12);
  EXPECT_EQ(front.id[kCentre], 1u);
  const GroundTruth tie = layersOf(axisScene({at(12.0, 1.0f), at(8.0, 0.5f)}));  // 0.5 and 0.5
  EXPECT_EQ(tie.id[kCentre], 1u);  // equal contributions: the nearer
}

TEST(ReferenceLayers, XrayDepthIsTheAlphaWeightedMean) {
  Scene scene = axisScene({at(12.0, 0.5f), at(8.0, 0.25f)});
  scene.composite = Composite::Xray;
  const GroundTruth g = layersOf(scene);
  EXPECT_NEAR(g.depth[kCentre], (12.0 * 0.5 + 8.0 * 0.25) / 0.75, 1e-12);
  EXPECT_EQ(g.id[kCentre], 0u);
}

}  // namespace
}  // namespace psplat::ref

// The compute backend's layers (core/layers.h): one opaque splat's depth, id and normal as closed
// forms; nothing drawn; colour bit for bit the same with layers on; random ellipsoids against
// the float64 reference's layers at the pixel centres (the raster backend's: raster_layers_test.cpp).
// Validation layer on.
#include <cmath>
#include <string>

#include "core/layers.h"
#include "tests/common/axis_scenes.h"
#include "engine_fixture.h"
#include "reference/ground_truth.h"
#include "tests/common/random_scenes.h"
#include "model/error.h"

using namespace psplat;
using namespace psplat::test;

namespace {

class ComputeLayers : public RenderTest {
 protected:
  RenderResult withLayers(const Scene& scene, Composite composite = Composite::Over) {
    RenderOptions options;
    options.format = TargetFormat::Rgba32f;
    options.backend = Backend::Compute;
    options.composite = composite;
    options.layers = true;
    return render(scene, options);
  }
};

// The axis scene (tests/common/axis_scenes.h) with a kernel of 6 and no anti-aliasing: every
// splat's alpha its own at every depth.
Scene layerScene(std::vector<Splat> splats) {
  Scene scene = test::axisScene(std::move(splats), 6.0);
  scene.aa = AAMode::None;
  return scene;
}

Splat at(double z, float alpha, glm::vec3 normal = glm::vec3(0.0f)) { return test::axisSplat(z, alpha, normal); }

constexpr std::size_t kCentre = 2 * 5 + 2;

TEST_F(ComputeLayers, OneOpaqueSplatGivesItsDepthIdAndNormal) {
  for (Composite composite : {Composite::Over, Composite::Under, Composite::Xray}) {
    const RenderResult r = withLayers(layerScene({at(10.0, 1.0f, {0, 0, 1})}), composite);
    ASSERT_EQ(r.layers.depth.size(), 25u);
    const float a = r.image.rgba[kCentre * 4 + 3];
    ASSERT_GT(a, 0.9f) << toString(composite);
    EXPECT_EQ(r.layers.depth[kCentre], 10.0f) << toString(composite);  // sum(10 a) / a, one rounding
    EXPECT_EQ(r.layers.id[kCentre], 0u);
    EXPECT_EQ(r.layers.normal[kCentre * 3 + 2], -a);  // facing the eye, times alpha
    EXPECT_EQ(r.layers.normal[kCentre * 3 + 0], 0.0f);
    for (std::size_t p = 0; p < 25; ++p)
      if (r.image.rgba[p * 4 + 3] > 0.0f) {
        EXPECT_NEAR(r.layers.depth[p], 10.0f, 1e-5f) << p;
        EXPECT_EQ(r.layers.id[p], 0u) << p;
      } else {
        EXPECT_EQ(r.layers.depth[p], 0.0f) << p;
        EXPECT_EQ(r.layers.id[p], kNoSplat) << p;
      }
  }
}

TEST_F(ComputeLayers, TwoSplatsOnOneRayWeighDepthAndChooseTheLargerContribution) {
  // On the axis each splat's alpha is its peak: the front one (index 1) 0.75 at depth 8, the
  // back one 0.5 at depth 12 behind transmittance 0.25. Under and over agree; a tie goes to the nearer.
  for (Composite composite : {Composite::Over, Composite::Under}) {
    const RenderResult r = withLayers(layerScene({at(12.0, 0.5f), at(8.0, 0.75f)}), composite);
    EXPECT_NEAR(r.layers.depth[kCentre], (8.0 * 0.75 + 12.0 * 0.125) / 0.875, 1e-5) << toString(composite);
    EXPECT_EQ(r.layers.id[kCentre], 1u) << toString(composite);
    const RenderResult back = withLayers(layerScene({at(12.0, 1.0f), at(8.0, 0.25f)}), composite);
    EXPECT_EQ(back.layers.id[kCentre], 0u) << toString(composite);
    const RenderResult tie = withLayers(layerScene({at(12.0, 1.0f), at(8.0, 0.5f)}), composite);
    EXPECT_EQ(tie.layers.id[kCentre], 1u) << toString(composite);
  }
}

TEST_F(ComputeLayers, ColourIsBitForBitTheSameWithLayers) {
  const Scene scene = withRandomShapes(randomSplats({.seed = 7, .count = 800, .image = {64, 48}}), 8);
  for (Composite composite : {Composite::Over, Composite::Under, Composite::Xray}) {
    RenderOptions options;
    options.format = TargetFormat::Rgba32f;
    options.backend = Backend::Compute;
    options.composite = composite;
    const RenderResult plain = render(scene, options);
    const RenderResult layered = withLayers(scene, composite);
    EXPECT_EQ(plain.image.raw, layered.image.raw) << toString(composite);
    EXPECT_TRUE(plain.layers.depth.empty());
  }
}

TEST_F(ComputeLayers, RandomEllipsoidsMatchTheReferenceAtPixelCentres) {
  // Footprints of at least 2 px, alphas 1 to 0.1, the exact mapping, no anti-aliasing, X-ray
  // (no order: the backends sort by centre depth, the reference each ray by closest approach,
  // which differ where ellipsoids interpenetrate): the backend's alpha differs from the
  // reference's line integral by its footprint table and float32 only.
  Scene scene = withRandomShapes(randomSplats({.seed = 3, .count = 300, .image = {48, 32}, .depth = {2.0, 60.0},
                                               .minFootprintPx = 2.0, .log10Alpha = {0.0, -1.0}}),
                                 4, {.thinFraction = 0.0});
  scene.aa = AAMode::None;
  scene.footprint = FootprintMode::Exact;
  scene.composite = Composite::Xray;
  const RenderResult r = withLayers(scene, Composite::Xray);
  ref::GroundTruthOptions options;
  options.samples = 1;  // the pixel centre's ray
  options.convergence = false;
  options.layers = true;
  const ref::GroundTruth g = ref::renderGroundTruth(scene, options);
  double depthError = 0.0, normalError = 0.0, alphaError = 0.0;
  std::size_t lit = 0, sameId = 0;
  for (std::size_t p = 0; p < std::size_t(48) * 32; ++p) {
    if (g.rgba[p * 4 + 3] < 0.05) continue;
    ++lit;
    alphaError = std::max(alphaError, std::abs(r.image.rgba[p * 4 + 3] - g.rgba[p * 4 + 3]));
    // The premultiplied depth Z A against the deepest splat's depth: a splat whose alpha differs
    // by d moves Z A by at most d times its depth.
    depthError = std::max(depthError, std::abs(r.layers.depth[p] * r.image.rgba[p * 4 + 3] - g.depth[p] * g.rgba[p * 4 + 3]) / 62.0);
    for (int c = 0; c < 3; ++c) normalError = std::max(normalError, std::abs(r.layers.normal[p * 3 + c] - g.normal[p * 3 + c]));
    sameId += r.layers.id[p] == g.id[p];
  }
  ASSERT_GT(lit, 500u);
  // The layers are as close to the reference as the backend's own alpha is (0.12 here, its
  // footprint table against the exact line integral, summed over a pixel's splats; measured
  // 0.0076 for Z A / 62 and 0.074 for N), and every id is the reference's.
  EXPECT_LT(alphaError, 0.15);
  EXPECT_LE(depthError, alphaError);
  EXPECT_LE(normalError, alphaError);
  EXPECT_GE(double(sameId), 0.99 * double(lit));
}

}  // namespace

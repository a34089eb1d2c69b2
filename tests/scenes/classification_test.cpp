#include "scenes/loaders/classification.h"

#include <gtest/gtest.h>

#include "model/ellipsoid.h"
#include "tests/common/test_files.h"

using namespace psplat;
using psplat::test::contains;

namespace {

// A 16^3 volume with spacing (1, 1, 2): 0 outside a ball of radius 5 voxels, 100 inside.
Volume ball() {
  Volume v;
  v.origin = "ball";
  v.size = {16, 16, 16};
  v.spacing = {1.0, 1.0, 2.0};
  v.samples.resize(v.count());
  for (std::size_t k = 0; k < 16; ++k)
    for (std::size_t j = 0; j < 16; ++j)
      for (std::size_t i = 0; i < 16; ++i) {
        const double x = double(i) - 7.5, y = double(j) - 7.5, z = double(k) - 7.5;
        v.samples[v.index(i, j, k)] = x * x + y * y + z * z < 25.0 ? 100.0f : 0.0f;
      }
  return v;
}

TransferFunction boundaryOnly() {
  TransferFunction tf;
  tf.opacity = {{0.0, 50.0}, {0.0f, 1.0f}};
  tf.color = {{0.0}, {glm::vec3(1.0f, 0.5f, 0.25f)}};
  tf.gradientOpacity = {{0.0, 10.0}, {0.0f, 1.0f}};
  tf.threshold = 0.1;
  return tf;
}

}  // namespace

TEST(Classification, KeepsTheBoundaryVoxelsWithOutwardNormalsAndAnisotropicPositions) {
  const Volume v = ball();
  Scene scene;
  classifyVolume(v, boundaryOnly(), Shading{}, scene);
  ASSERT_FALSE(scene.splats.empty());
  std::size_t interior = 0;
  for (const Splat& s : scene.splats) {
    // Positions use the spacing: z runs to 15 * 2.
    const glm::dvec3 index(s.position.x, s.position.y, s.position.z / 2.0);
    const glm::dvec3 fromCentre = index - glm::dvec3(7.5);
    interior += glm::length(fromCentre) < 3.5;
    // Outward: toward lower density, away from the centre (in world space).
    const glm::dvec3 worldFromCentre = s.position - glm::dvec3(7.5, 7.5, 15.0);
    EXPECT_GT(glm::dot(glm::dvec3(s.normal), worldFromCentre), 0.0);
    EXPECT_GT(s.alpha, 0.1f);
  }
  EXPECT_EQ(interior, 0u);  // uniform interior has no gradient, so t = 0 there
  // Anisotropic: each kernel an ellipsoid of two spacings along each axis, and the scene's
  // spacing the finest.
  EXPECT_DOUBLE_EQ(scene.spacing, 1.0);
  EXPECT_DOUBLE_EQ(scene.kernel.radius, 2.0);
  ASSERT_EQ(scene.shapes.size(), scene.splats.size());
  for (std::size_t i = 0; i < scene.shapes.size(); ++i) {
    const SplatShape& shape = scene.shapes[i];
    EXPECT_NEAR(shape.radii[0], 2.0, 1e-6);
    EXPECT_NEAR(shape.radii[1], 2.0, 1e-6);
    EXPECT_NEAR(shape.radii[2], 4.0, 1e-6);
    EXPECT_NEAR(std::abs(shape.axes[2].z), 1.0, 1e-6);  // the long axis is z, whose spacing is 2
    EXPECT_FLOAT_EQ(scene.splats[i].radius, 4.0f);
  }
}

TEST(Classification, IsotropicVolumesKeepSphericalKernels) {
  Volume v = ball();
  v.spacing = {0.5, 0.5, 0.5};
  Scene scene;
  classifyVolume(v, boundaryOnly(), Shading{}, scene);
  ASSERT_FALSE(scene.splats.empty());
  EXPECT_TRUE(scene.shapes.empty());
  for (const Splat& s : scene.splats) EXPECT_EQ(s.radius, 0.0f);  // the kernel's
  EXPECT_DOUBLE_EQ(scene.spacing, 0.5);
  EXPECT_DOUBLE_EQ(scene.kernel.radius, 1.0);
}

TEST(Classification, SkewedAxesGiveEllipsoidsEvenWithEqualSpacings) {
  Volume v = ball();
  v.spacing = {1.0, 1.0, 1.0};
  v.axes[1] = glm::normalize(glm::dvec3(1.0, 1.0, 0.0));  // 45 degrees from x
  Scene scene;
  classifyVolume(v, boundaryOnly(), Shading{}, scene);
  ASSERT_FALSE(scene.splats.empty());
  ASSERT_EQ(scene.shapes.size(), scene.splats.size());
  // The map's columns are the support's conjugate semi-axes: M M^T / 9 is the covariance.
  glm::dmat3 map(v.axes[0] * 2.0, v.axes[1] * 2.0, v.axes[2] * 2.0);
  const glm::dmat3 expected = map * glm::transpose(map) / 9.0;
  const glm::dmat3 got = gaussianCovariance(scene.shapes[0]);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) EXPECT_NEAR(got[c][r], expected[c][r], 1e-6);
  EXPECT_DOUBLE_EQ(scene.spacing, 1.0);
}

TEST(Classification, ShadesDiffuselyBeforeReconstruction) {
  Shading shading;
  shading.light = {0.0, 0.0, 1.0};
  shading.ambient = 0.2;
  shading.diffuse = 0.8;
  const glm::vec3 c = shading.shade(glm::vec3(1.0f, 0.5f, 0.0f), glm::vec3(0.0f, 0.6f, 0.8f));
  EXPECT_NEAR(c.x, 0.2 + 0.8 * 0.8, 1e-6);
  EXPECT_NEAR(c.y, 0.5 * (0.2 + 0.8 * 0.8), 1e-6);
}

TEST(Classification, MaxSplatsKeepsTheLargestT) {
  const Volume v = ball();
  Scene all, capped;
  classifyVolume(v, boundaryOnly(), Shading{}, all);
  TransferFunction tf = boundaryOnly();
  tf.maxSplats = 100;
  classifyVolume(v, tf, Shading{}, capped);
  ASSERT_GT(all.splats.size(), 100u);
  EXPECT_EQ(capped.splats.size(), 100u);
  EXPECT_EQ(capped.shapes.size(), 100u);  // anisotropic: one shape per kept splat
  ASSERT_EQ(capped.warnings.size(), 1u);
  EXPECT_TRUE(contains(capped.warnings[0], "kept the 100 with the largest t"));
  float minKept = 1.0f;
  for (const Splat& s : capped.splats) minKept = std::min(minKept, s.alpha);
  std::size_t larger = 0;
  for (const Splat& s : all.splats) larger += s.alpha > minKept;
  EXPECT_LE(larger, 100u);
}

TEST(Classification, EmptyAfterThresholdingWarnsAndYieldsNoSplats) {
  const Volume v = ball();
  TransferFunction tf = boundaryOnly();
  tf.threshold = 2.0;  // t never exceeds 1
  Scene scene;
  classifyVolume(v, tf, Shading{}, scene);
  EXPECT_TRUE(scene.splats.empty());
  ASSERT_EQ(scene.warnings.size(), 1u);
  EXPECT_TRUE(contains(scene.warnings[0], "ball: no voxel has t = F(gradient, density) above the threshold 2"));
}

TEST(Classification, DefaultTransferFunctionSeparatesBackgroundFromStructure) {
  const TransferFunction tf = defaultTransferFunction(ball());
  EXPECT_FLOAT_EQ(tf.opacity(0.0), 0.0f);     // background stays transparent
  EXPECT_GT(tf.opacity(100.0), 0.5f);         // the ball is opaque
  EXPECT_GT(tf.opacity.x.front(), 0.0);       // Otsu's threshold lies between the two classes
  EXPECT_LT(tf.opacity.x.front(), 100.0);
}

TEST(Classification, TransferFunctionFieldsAreCheckedWithTheirPath) {
  const nlohmann::json bad = {{"opacity", {{0, 0.0}, {0, 1.0}}}};
  const std::string message =
      test::errorOf([&] { parseTransferFunction(JsonFields(bad, "head.json", "source.transfer_function"), {}); });
  EXPECT_TRUE(contains(message, "head.json: field source.transfer_function.opacity[1]"));
  EXPECT_TRUE(contains(message, "must increase"));
}

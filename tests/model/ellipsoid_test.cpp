// The ellipsoid builders of model/ellipsoid.h: eigen-decomposition, covariances, scales with
// rotations, linear maps, and keeping Scene::shapes one per splat.
#include "model/ellipsoid.h"

#include <cmath>
#include <random>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "tests/common/random_scenes.h"
#include "tests/common/test_files.h"

using namespace psplat;
using psplat::test::largestDifference;
using psplat::test::contains;

namespace {

using psplat::test::randomRotation;

glm::dmat3 diagonal(const glm::dvec3& d) { return glm::dmat3(d.x, 0, 0, 0, d.y, 0, 0, 0, d.z); }

}  // namespace

TEST(Ellipsoid, SymmetricEigenRecoversRandomRotatedMatrices) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> logValue(-4.0, 4.0);
  for (int trial = 0; trial < 200; ++trial) {
    const glm::dmat3 r = randomRotation(rng);
    glm::dvec3 d(std::exp(logValue(rng)), std::exp(logValue(rng)), std::exp(logValue(rng)));
    if (trial % 10 == 0) d.y = d.x;  // a repeated eigenvalue now and then
    const glm::dmat3 m = r * diagonal(d) * glm::transpose(r);
    glm::dmat3 vectors;
    glm::dvec3 values;
    symmetricEigen(m, vectors, values);
    glm::dvec3 sorted = d;
    std::sort(&sorted[0], &sorted[0] + 3);
    const double scale = sorted[2];
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(values[i], sorted[i], 1e-12 * scale) << "trial " << trial << " eigenvalue " << i;
      // M v = lambda v, with unit, mutually orthogonal v.
      EXPECT_LT(glm::length(m * vectors[i] - values[i] * vectors[i]), 1e-12 * scale) << "trial " << trial;
      EXPECT_NEAR(glm::length(vectors[i]), 1.0, 1e-12);
      for (int j = i + 1; j < 3; ++j) EXPECT_NEAR(glm::dot(vectors[i], vectors[j]), 0.0, 1e-12);
    }
    EXPECT_LT(largestDifference(vectors * diagonal(values) * glm::transpose(vectors), m), 1e-12 * scale);
  }
}

TEST(Ellipsoid, SymmetricEigenHandlesHugeAndTinyMatrices) {
  // Squares of these entries overflow or underflow double; the decomposition must not.
  for (double magnitude : {1e-200, 1e200}) {
    const glm::dmat3 m = magnitude * glm::dmat3(2, 1, 0, 1, 2, 0, 0, 0, 5);  // eigenvalues 1, 3, 5
    glm::dmat3 vectors;
    glm::dvec3 values;
    symmetricEigen(m, vectors, values);
    EXPECT_NEAR(values[0] / magnitude, 1.0, 1e-12) << magnitude;
    EXPECT_NEAR(values[1] / magnitude, 3.0, 1e-12) << magnitude;
    EXPECT_NEAR(values[2] / magnitude, 5.0, 1e-12) << magnitude;
    EXPECT_NEAR(std::abs(vectors[2].z), 1.0, 1e-12) << magnitude;
  }
}

TEST(Ellipsoid, CovarianceRoundTripsThroughTheShape) {
  std::mt19937_64 rng(11);
  const glm::dmat3 r = randomRotation(rng);
  const glm::dmat3 s = r * diagonal({0.01, 0.04, 0.25}) * glm::transpose(r);
  std::string why;
  const std::optional<SplatShape> shape = shapeFromCovariance(s, &why);
  ASSERT_TRUE(shape) << why;
  EXPECT_LT(largestDifference(gaussianCovariance(*shape), s), 1e-7);
  EXPECT_NEAR(largestRadius(*shape), 3.0 * 0.5, 1e-6);  // 3 sigma along the widest axis
  EXPECT_NEAR(smallestRadius(*shape), 3.0 * 0.1, 1e-6);
}

TEST(Ellipsoid, BuildersRefuseWhatIsNoEllipsoid) {
  std::string why;
  EXPECT_FALSE(shapeFromCovariance(diagonal({1.0, -1.0, 1.0}), &why));
  EXPECT_TRUE(contains(why, "is not positive definite"));
  EXPECT_FALSE(shapeFromCovariance(diagonal({1.0, NAN, 1.0}), &why));
  EXPECT_TRUE(contains(why, "is not finite"));
  EXPECT_FALSE(shapeFromCovariance(diagonal({1e308, 1e308, 1e308}), &why));  // 9 S overflows
  EXPECT_TRUE(contains(why, "too large"));
  EXPECT_FALSE(shapeFromCovariance(diagonal({1e300, 1e300, 1e300}), &why));  // sigma beyond float
  EXPECT_TRUE(contains(why, "outside float range"));
  EXPECT_FALSE(shapeFromScaleRotation({1.0, 1.0, 1.0}, glm::dquat(0.0, 0.0, 0.0, 0.0), &why));
  EXPECT_TRUE(contains(why, "rotation quaternion is zero"));
  EXPECT_FALSE(shapeFromScaleRotation({1.0, INFINITY, 1.0}, glm::dquat(1.0, 0.0, 0.0, 0.0), &why));
  EXPECT_TRUE(contains(why, "scale 1"));
  EXPECT_FALSE(shapeFromLinearMap(glm::dmat3(1, 0, 0, 0, 1, 0, 0, 0, 0), &why));
  EXPECT_TRUE(contains(why, "is singular"));
}

TEST(Ellipsoid, QuaternionsOfAnyMagnitudeAreNormalised) {
  // A quarter turn about z, stored with huge components: its norm overflows a plain sum of squares.
  const double h = std::sqrt(0.5);
  for (double magnitude : {1e-6, 1.0, 1e200}) {
    std::string why;
    const std::optional<SplatShape> shape =
        shapeFromScaleRotation({0.1, 0.2, 0.3}, glm::dquat(h * magnitude, 0.0, 0.0, h * magnitude), &why);
    ASSERT_TRUE(shape) << magnitude << ": " << why;
    EXPECT_NEAR(shape->axes[0].y, 1.0, 1e-6) << magnitude;  // x turned onto y
    EXPECT_NEAR(shape->axes[1].x, -1.0, 1e-6) << magnitude;
  }
}

TEST(Ellipsoid, SpheresFillShapesForSplatsWithoutOne) {
  Scene scene;
  scene.kernel.radius = 3.0;
  scene.splats.resize(3);
  scene.splats[1].radius = 0.5f;
  addSphereShapes(scene, 2);
  ASSERT_EQ(scene.shapes.size(), 2u);
  EXPECT_FLOAT_EQ(scene.splats[0].radius, 3.0f);  // the kernel's, now its own
  EXPECT_EQ(scene.shapes[1].radii, glm::vec3(0.5f));
  completeShapes(scene);
  EXPECT_EQ(scene.shapes.size(), 3u);
  Scene none;
  none.splats.resize(2);
  completeShapes(none);  // no shapes: stays spherical
  EXPECT_TRUE(none.shapes.empty());
}

// The reference under an orthographic camera: every sub-sample's ray parallel to the view axis,
// from its own point of the eye's plane. Against closed forms: a sphere's pixel values are its
// footprint at the distance from the centre's shadow whatever its depth, its summed alpha is
// alpha F (r m)^2, and an ellipsoid's is alpha F times the area of its shadow over pi.
#include <gtest/gtest.h>

#include <cmath>

#include "core/footprint.h"
#include "reference/ground_truth.h"
#include "tests/common/one_splat.h"

namespace psplat::ref {
namespace {

constexpr double kM = 16.0;  // 64 rows over 4 world units: pixels a world unit

// test::oneSplatScene through an orthographic camera of kM pixels a world unit.
Scene orthoSplat(KernelType kernel, glm::dvec3 position, double radius) {
  Scene scene = test::oneSplatScene(kernel, position, radius);
  scene.camera.projection = Projection::Orthographic;
  scene.camera.orthoHeight = 64.0 / kM;
  return scene;
}

TEST(GroundTruthOrthographic, APixelCentreIsTheFootprintAtItsDistanceFromTheShadowAtAnyDepth) {
  for (double depth : {0.5, 7.0, 300.0}) {
    SCOPED_TRACE(testing::Message() << "depth " << depth);
    const glm::dvec3 c{0.3, -0.45, depth};
    const Scene scene = orthoSplat(KernelType::Cubic, c, 0.6);
    GroundTruthOptions options;
    options.samples = 1;
    options.convergence = false;
    const GroundTruth g = renderGroundTruth(scene, options);
    int lit = 0;
    for (std::uint32_t y = 0; y < 64; ++y)
      for (std::uint32_t x = 0; x < 64; ++x) {
        const glm::dvec2 q((x + 0.5 - 32.0) / kM, (y + 0.5 - 32.0) / kM);
        const double b = glm::length(q - glm::dvec2(c.x, c.y));
        const double expected = b < 0.6 ? double(0.6f) * footprintValue(KernelType::Cubic, b / 0.6) : 0.0;
        EXPECT_NEAR(g.rgba[(y * 64 + x) * 4 + 3], expected, 1e-12);
        lit += expected > 0.0;
      }
    EXPECT_GT(lit, 250);
  }
}

TEST(GroundTruthOrthographic, SummedAlphaIsAlphaFTimesTheShadowsArea) {
  GroundTruthOptions options;
  options.samples = 8;
  options.convergence = false;
  for (KernelType kernel : {KernelType::Gaussian, KernelType::Cubic}) {
    SCOPED_TRACE(toString(kernel));
    const Scene sphere = orthoSplat(kernel, {0.1, 0.2, 20.0}, 0.5);
    const GroundTruth g = renderGroundTruth(sphere, options);
    double sum = 0.0;
    for (std::size_t i = 3; i < g.rgba.size(); i += 4) sum += g.rgba[i];
    const double r = 0.5 * kM;  // 8 px
    EXPECT_NEAR(sum / (double(0.6f) * footprintEnergy(kernel) * r * r), 1.0, 2e-3);

    // An ellipsoid: its shadow along +z is the ellipse of the conic sum t_i t_i^T with
    // t_i = m s_i (a_i.x, a_i.y); pi sqrt(det) is its area, and the footprint is the same
    // function of the conic's u as a sphere's of its radius.
    Scene ellipsoid = sphere;
    const glm::vec3 a0 = glm::normalize(glm::vec3(1, 2, 2)), a1 = glm::normalize(glm::vec3(2, -1, 0));
    const glm::vec3 a2 = glm::cross(a0, a1);
    ellipsoid.shapes = {SplatShape{{a0, a1, a2}, {0.7f, 0.25f, 0.4f}}};
    const GroundTruth e = renderGroundTruth(ellipsoid, options);
    double esum = 0.0;
    for (std::size_t i = 3; i < e.rgba.size(); i += 4) esum += e.rgba[i];
    double sxx = 0.0, sxy = 0.0, syy = 0.0;
    const glm::vec3 axes[3] = {a0, a1, a2};
    for (int i = 0; i < 3; ++i) {
      const double tx = kM * ellipsoid.shapes[0].radii[i] * axes[i].x, ty = kM * ellipsoid.shapes[0].radii[i] * axes[i].y;
      sxx += tx * tx;
      sxy += tx * ty;
      syy += ty * ty;
    }
    EXPECT_NEAR(esum / (double(0.6f) * footprintEnergy(kernel) * std::sqrt(sxx * syy - sxy * sxy)), 1.0, 2e-3);
  }
}

}  // namespace
}  // namespace psplat::ref

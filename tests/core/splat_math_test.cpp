// core/splat_math.glsl in float32 (what the GPU and the hardware model compute) against the same
// definition in float64, where float32 is weakest: a thin Gaussian far from the eye.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/quaternion.hpp>

#include "core/primitive.h"
#include "model/ellipsoid.h"

namespace psplat {
namespace {

template <class Frame>
Frame frameFor(double focal, double width, double height) {
  Frame f;
  f.right = {1, 0, 0};
  f.down = {0, 1, 0};
  f.forward = {0, 0, 1};
  f.width = width;
  f.height = height;
  f.principal = {0.5 * width, 0.5 * height};  // the view axis through the image's centre
  f.focal = focal;
  f.k = focal;
  f.kernelRadius = 1.0;
  f.unitVariance = 1.0 / 9.0;
  f.filterVariance = 0.0;
  return f;
}

struct ThinGaussian {
  glm::dvec3 centre{180.0, -90.0, 2000.0};  // far, and off the axis
  SplatShape shape;
  ThinGaussian() {
    // 1e-3 thick, 5 long, tilted 45 degrees against the ray: whitened, the centre lies 1e6
    // units from the eye, so squared distances are 1e12 and float32 keeps none of the
    // difference that decides the footprint.
    const glm::dquat q = glm::angleAxis(M_PI / 4.0, glm::dvec3(0.0, 1.0, 0.0));
    shape = *shapeFromScaleRotation({1e-3, 5.0, 5.0}, q, nullptr);
  }
};

TEST(SplatMath, AThinGaussianFarAwayKeepsItsExactFootprintInFloat32) {
  const ThinGaussian g;
  const auto f32 = frameFor<f32::SplatFrame>(500.0, 256.0, 256.0);
  const auto f64 = frameFor<f64::SplatFrame>(500.0, 256.0, 256.0);
  const glm::vec3 relF(g.centre);
  const glm::dvec3 rel(relF);  // both from the same float32 position, as uploaded
  const SplatShape& s = g.shape;
  const auto v32 = f32::setupEllipsoid(relF, s.axes[0], s.axes[1], s.axes[2], s.radii, f32, PSPLAT_AA_NONE,
                                       PSPLAT_FOOTPRINT_EXACT);
  const auto v64 = f64::setupEllipsoid(rel, glm::dvec3(s.axes[0]), glm::dvec3(s.axes[1]), glm::dvec3(s.axes[2]),
                                       glm::dvec3(s.radii), f64, PSPLAT_AA_NONE, PSPLAT_FOOTPRINT_EXACT);
  double worst = 0.0, worstTextbook = 0.0;
  int inside = 0;
  for (int y = 0; y < 256; ++y)
    for (int x = 0; x < 256; ++x) {
      const glm::dvec2 p(x + 0.5, y + 0.5);
      const glm::dvec2 exact = f64::ellipsoidCoordinate(v64, p, f64, PSPLAT_FOOTPRINT_EXACT);
      if (exact.x >= 1.5) continue;
      inside += exact.x < 1.0;
      const glm::vec2 single = f32::ellipsoidCoordinate(v32, glm::vec2(p), f32, PSPLAT_FOOTPRINT_EXACT);
      worst = std::max({worst, std::abs(double(single.x) - exact.x), std::abs(double(single.y) - exact.y)});
      // The textbook form in float32: m^2 = |c_w|^2 - (c_w . w_w)^2 / |w_w|^2, whitened.
      const glm::vec3 w(float(p.x - 128.0), float(p.y - 128.0), 500.0f);
      glm::vec3 cw, ww;
      for (int i = 0; i < 3; ++i) {
        cw[i] = glm::dot(s.axes[i], relF) / s.radii[i];
        ww[i] = glm::dot(s.axes[i], w) / s.radii[i];
      }
      const float along = glm::dot(cw, ww);
      const float m2 = glm::dot(cw, cw) - along * along / glm::dot(ww, ww);
      worstTextbook = std::max(worstTextbook, std::abs(std::sqrt(std::max(m2, 0.0f)) - exact.x));
    }
  EXPECT_GT(inside, 20);  // the footprint covers pixels
  EXPECT_LT(worst, 1e-3);
  EXPECT_GT(worstTextbook, 0.1) << "the case must be one where the textbook form fails";
}

TEST(SplatMath, RayAndExactAgreeOnTheAxisAndPlaneEqualsTheRadiusThere) {
  // On the view axis the three mappings coincide to first order at the centre.
  const auto f = frameFor<f64::SplatFrame>(100.0, 200.0, 200.0);
  for (std::uint32_t mapping : {PSPLAT_FOOTPRINT_PLANE, PSPLAT_FOOTPRINT_RAY, PSPLAT_FOOTPRINT_EXACT}) {
    const auto v = f64::setupSphere({0.0, 0.0, 50.0}, 1.0, f, PSPLAT_AA_NONE, mapping);
    EXPECT_NEAR(v.radius, 2.0, 1e-12);
    const double u = f64::sphereCoordinate(v, {100.0 + 0.2, 100.0}, f, mapping);
    EXPECT_NEAR(u, 0.1, 1e-5) << mapping;
  }
}

}  // namespace
}  // namespace psplat

// View-dependent colour (core/spherical_harmonics.glsl through core/primitive.h): the basis
// against an independent closed form of the real spherical harmonics, the float32 path against
// the double one, and the colour a splat shows from opposite sides.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "core/primitive.h"
#include "core/splat_math.h"
#include "model/view_colour.h"

using namespace psplat;

namespace {

double factorial(int n) { return n <= 1 ? 1.0 : n * factorial(n - 1); }

// The real spherical harmonic Y_l^m at the unit direction d, with the Condon-Shortley phase
// (-1)^m, as 3D Gaussian splatting's basis carries it: from the associated Legendre functions of
// the C++ library (std::assoc_legendre, which leaves the phase out) in spherical coordinates.
double realSh(int l, int m, const glm::dvec3& d) {
  const double theta = std::acos(std::clamp(d.z, -1.0, 1.0)), phi = std::atan2(d.y, d.x);
  const int a = std::abs(m);
  const double k = std::sqrt((2 * l + 1) / (4.0 * M_PI) * factorial(l - a) / factorial(l + a));
  const double p = (a % 2 ? -1.0 : 1.0) * std::assoc_legendre(unsigned(l), unsigned(a), std::cos(theta));
  if (m == 0) return k * p;
  return std::sqrt(2.0) * k * p * (m > 0 ? std::cos(a * phi) : std::sin(a * phi));
}

std::vector<glm::dvec3> directions() {
  std::vector<glm::dvec3> out = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}};
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int i = 0; i < 40; ++i) out.push_back(glm::normalize(glm::dvec3(n(rng), n(rng), n(rng))));
  return out;
}

}  // namespace

TEST(SphericalHarmonics, BasisIsTheRealHarmonicsWithTheCondonShortleyPhase) {
  for (const glm::dvec3& d : directions()) {
    double basis[15];
    f64::shBasis(d, basis);
    for (int l = 1; l <= 3; ++l)
      for (int m = -l; m <= l; ++m) {
        const int i = l * l - 1 + (m + l);  // 3DGS's order: degree by degree, m from -l to l
        EXPECT_NEAR(basis[i], realSh(l, m, d), 1e-12) << "l " << l << " m " << m << " at " << d.x << ", " << d.y
                                                      << ", " << d.z;
      }
  }
}

TEST(SphericalHarmonics, Float32BasisFollowsTheDoubleOneToRounding) {
  for (const glm::dvec3& d : directions()) {
    float basis32[15];
    double basis64[15];
    f32::shBasis(glm::vec3(d), basis32);
    f64::shBasis(d, basis64);
    for (int i = 0; i < 15; ++i) EXPECT_NEAR(basis32[i], basis64[i], 4e-7) << i;
  }
}

TEST(SphericalHarmonics, ASplatShowsItsDegreeOneColourFromEachSideClampedAtZero) {
  Scene scene;
  Splat s;
  s.position = {2.0, 0.0, 0.0};
  s.color = {0.5f, 0.5f, 0.5f};
  scene.splats = {s};
  // Red rises towards +x (coefficient 2 of degree 1 multiplies -C1 x), blue falls.
  std::vector<float> sh(9, 0.0f);
  sh[3 * 2 + 0] = -0.8f;
  sh[3 * 2 + 2] = 1.5f;
  setSh(scene, 0, 1, sh);
  const double c1 = 0.4886025119029199;
  // Seen from the origin the direction is +x; from (4, 0, 0) it is -x.
  const glm::dvec3 fromOrigin = viewColour64(scene, 0, {0, 0, 0}, 1), fromBeyond = viewColour64(scene, 0, {4, 0, 0}, 1);
  EXPECT_NEAR(fromOrigin.r, 0.5 + 0.8 * c1, 1e-7);
  EXPECT_NEAR(fromOrigin.b, 0.0, 0.0);  // 0.5 - 1.5 c1 < 0: clamped
  EXPECT_NEAR(fromBeyond.r, 0.5 - 0.8 * c1, 1e-7);
  EXPECT_NEAR(fromBeyond.b, 0.5 + 1.5 * c1, 1e-7);
  EXPECT_DOUBLE_EQ(fromBeyond.g, 0.5);
  // Degree 0 drawn: the base colour from every side; float32 agrees with double to rounding.
  EXPECT_EQ(viewColour64(scene, 0, {4, 0, 0}, 0), glm::dvec3(0.5));
  const glm::vec3 f = viewColour32(scene, 0, glm::vec3(-2.0f, 0.0f, 0.0f), 1);
  EXPECT_NEAR(f.b, fromBeyond.b, 1e-6);
}

TEST(SphericalHarmonics, SetShWidensTheDegreeAndPadsSplatsWithout) {
  Scene scene;
  scene.splats.resize(3);
  setSh(scene, 1, 1, std::vector<float>(9, 1.0f));  // splat 1, degree 1
  EXPECT_EQ(scene.shDegree, 1u);
  ASSERT_EQ(scene.sh.size(), 2u * 9u);
  EXPECT_EQ(scene.sh[0], 0.0f);  // splat 0 gets zeros
  EXPECT_EQ(scene.sh[9], 1.0f);
  setSh(scene, 2, 2, std::vector<float>(24, 2.0f));  // splat 2, degree 2: everything widens
  EXPECT_EQ(scene.shDegree, 2u);
  ASSERT_EQ(scene.sh.size(), 3u * 24u);
  EXPECT_EQ(scene.sh[24 + 8], 1.0f);   // splat 1's degree 1 kept
  EXPECT_EQ(scene.sh[24 + 9], 0.0f);   // its degree 2 zeros
  EXPECT_EQ(scene.sh[48 + 23], 2.0f);
  scene.splats.resize(5);
  completeSh(scene);
  EXPECT_EQ(scene.sh.size(), 5u * 24u);
}

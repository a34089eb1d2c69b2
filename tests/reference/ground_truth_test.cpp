// The reference renderer against closed forms: the kernels' line integrals by two independent
// routes, one splat's pixel values and summed alpha, convergence in the sub-sample count, and
// compositing in depth order along each ray.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/quaternion.hpp>

#include "core/footprint.h"
#include "core/primitive.h"
#include "reference/ground_truth.h"
#include "tests/common/one_splat.h"
#include "reference/line_integral.h"
#include "model/ellipsoid.h"
#include "model/error.h"

namespace psplat::ref {
namespace {

TEST(LineIntegral, ClosedFormsMatchTheEnginesQuadratureAndClosedForm) {
  // core/footprint.cpp integrates the cubic by Gauss-Legendre; here it is in closed form.
  for (KernelType kernel : {KernelType::Gaussian, KernelType::Cubic})
    for (double u = 0.0; u < 1.0; u += 0.0137)
      EXPECT_NEAR(normalisedLineIntegral(kernel, u), footprintValue(kernel, u), 1e-12) << toString(kernel) << " u = " << u;
  EXPECT_EQ(normalisedLineIntegral(KernelType::Cubic, 1.0), 0.0);
  EXPECT_EQ(normalisedLineIntegral(KernelType::Gaussian, 0.0), 1.0);
}

Scene oneSplat(KernelType kernel, glm::dvec3 position, double radius) {
  return test::oneSplatScene(kernel, position, radius);
}

TEST(GroundTruth, OnePixelCentreSampleIsTheKernelsLineIntegralAlongThatRay) {
  const Scene scene = oneSplat(KernelType::Cubic, {1.3, -0.7, 12.0}, 3.0);
  GroundTruthOptions options;
  options.samples = 1;
  options.convergence = false;
  const GroundTruth g = renderGroundTruth(scene, options);
  const View view = makeView(scene.camera, scene.image);
  int lit = 0;
  for (std::uint32_t y = 0; y < 64; ++y)
    for (std::uint32_t x = 0; x < 64; ++x) {
      const glm::dvec3 w = glm::normalize(glm::dvec3(x + 0.5 - 32.0, y + 0.5 - 32.0, view.focalPx));
      const glm::dvec3 c = scene.splats[0].position;
      const double b = glm::length(c - glm::dot(c, w) * w);
      const double expected = double(0.6f) * footprintValue(KernelType::Cubic, b / 3.0);
      EXPECT_NEAR(g.rgba[(y * 64 + x) * 4 + 3], expected, 1e-12);
      EXPECT_NEAR(g.rgba[(y * 64 + x) * 4 + 1], 0.5 * expected, 1e-12);
      lit += expected > 0.0;
    }
  EXPECT_GT(lit, 100);
}

TEST(GroundTruth, OneSplatsSummedAlphaIsItsAnalyticEnergy) {
  // Far from the eye and on the axis, the footprint is alpha f(|p - c| / R) over the plane,
  // whose integral is alpha F R^2; the box filter integrates it over every pixel.
  for (KernelType kernel : {KernelType::Gaussian, KernelType::Cubic}) {
    // f = 320 px, R = 8 px: the kernel subtends 1/40 rad, so the perspective footprint is the
    // plane one to (1/40)^2.
    Scene scene = oneSplat(kernel, {0.11, 0.07, 400.0}, 10.0);
    scene.camera.fovYDeg = 2.0 * std::atan(32.0 / 320.0) * 180.0 / M_PI;
    GroundTruthOptions options;
    options.convergence = false;
    const GroundTruth g = renderGroundTruth(scene, options);
    double sum = 0.0;
    for (std::size_t i = 3; i < g.rgba.size(); i += 4) sum += g.rgba[i];
    const double analytic = double(0.6f) * footprintEnergy(kernel) * 8.0 * 8.0;
    EXPECT_NEAR(sum / analytic, 1.0, 2e-3) << toString(kernel);
  }
}

TEST(GroundTruth, SamplesConvergeAsTheirNumberGrows) {
  const Scene scene = oneSplat(KernelType::Gaussian, {0.37, 0.21, 30.0}, 0.9);  // R ~ 1 px: undersampled at N = 1
  double previous = INFINITY;
  for (int n : {2, 4, 8, 16}) {
    GroundTruthOptions options;
    options.samples = n;
    const GroundTruth g = renderGroundTruth(scene, options);
    EXPECT_LT(g.convergenceMax, previous) << "N = " << n;
    previous = g.convergenceMax;
  }
  EXPECT_LT(previous, 2e-3);
}

TEST(GroundTruth, OverCompositesAlongEachRayFrontToBack) {
  Scene scene = oneSplat(KernelType::Gaussian, {0.0, 0.0, 10.0}, 3.0);
  scene.composite = Composite::Over;
  scene.splats[0].color = {1.0f, 0.0f, 0.0f};
  scene.splats[0].alpha = 1.0f;
  Splat back = scene.splats[0];
  back.position.z = 20.0;
  back.color = {0.0f, 0.0f, 1.0f};
  scene.splats.insert(scene.splats.begin(), back);  // listed first: input order must not matter
  GroundTruthOptions options;
  options.samples = 1;
  options.convergence = false;
  const GroundTruth g = renderGroundTruth(scene, options);
  // Pixel (31, 31): its ray passes both centres at their distance from the ray.
  const View view = makeView(scene.camera, scene.image);
  const glm::dvec3 w = glm::normalize(glm::dvec3(31.5 - 32.0, 31.5 - 32.0, view.focalPx));
  auto value = [&](const Splat& s) {
    return normalisedLineIntegral(KernelType::Gaussian, glm::length(glm::cross(s.position, w)) / 3.0);
  };
  const double front = value(scene.splats[1]), behind = value(scene.splats[0]);
  const double* pixel = &g.rgba[(31 * 64 + 31) * 4];
  EXPECT_NEAR(pixel[0], front, 1e-12);
  EXPECT_NEAR(pixel[2], (1.0 - front) * behind, 1e-12);
  EXPECT_NEAR(pixel[3], front + (1.0 - front) * behind, 1e-12);
  EXPECT_GT(behind - (1.0 - front) * behind, 0.5) << "the order must show";
}

TEST(GroundTruth, AnEllipsoidIsItsGaussiansLineIntegral) {
  Scene scene = oneSplat(KernelType::Gaussian, {1.0, 0.5, 9.0}, 1.0);
  const SplatShape shape = *shapeFromScaleRotation({0.2, 0.5, 1.0}, glm::angleAxis(0.6, glm::normalize(glm::dvec3(1, 1, 0))), nullptr);
  scene.shapes = {shape};
  GroundTruthOptions options;
  options.samples = 1;
  options.convergence = false;
  const GroundTruth g = renderGroundTruth(scene, options);
  const glm::dmat3 inverse = glm::inverse(gaussianCovariance(shape));
  const glm::dvec3 c = scene.splats[0].position;
  auto integral = [&](const glm::dvec3& w) {  // textbook, fine in double this near
    const double ww = glm::dot(w, inverse * w), cw = glm::dot(c, inverse * w), cc = glm::dot(c, inverse * c);
    const double m2 = std::max(cc - cw * cw / ww, 0.0);
    return m2 >= 9.0 ? 0.0 : std::exp(-0.5 * m2) * std::erf(std::sqrt(0.5 * (9.0 - m2))) / std::sqrt(ww);
  };
  const double centre = integral(glm::normalize(c));
  const View view = makeView(scene.camera, scene.image);
  for (std::uint32_t y = 0; y < 64; ++y)
    for (std::uint32_t x = 0; x < 64; ++x) {
      const glm::dvec3 w = glm::normalize(glm::dvec3(x + 0.5 - 32.0, y + 0.5 - 32.0, view.focalPx));
      // The shape's axes are float32, orthonormal to 1e-7: the covariance built from them and the
      // reference's whitening agree to that.
      EXPECT_NEAR(g.rgba[(y * 64 + x) * 4 + 3], double(0.6f) * integral(w) / centre, 1e-6);
    }
}

TEST(GroundTruth, RefusesImpossibleOptions) {
  const Scene scene = oneSplat(KernelType::Gaussian, {0, 0, 5}, 1.0);
  GroundTruthOptions options;
  options.samples = 0;
  EXPECT_THROW(renderGroundTruth(scene, options), Error);
  options.samples = 4;
  options.filter = PixelFilter::Gaussian;
  options.gaussianSigmaPx = 0.0;
  EXPECT_THROW(renderGroundTruth(scene, options), Error);
}

TEST(GroundTruth, TheGaussianPixelFilterKeepsTheEnergy) {
  Scene scene = oneSplat(KernelType::Gaussian, {0.11, 0.07, 400.0}, 10.0);
  scene.camera.fovYDeg = 2.0 * std::atan(32.0 / 320.0) * 180.0 / M_PI;
  GroundTruthOptions box, gaussian;
  box.convergence = gaussian.convergence = false;
  gaussian.filter = PixelFilter::Gaussian;
  const GroundTruth a = renderGroundTruth(scene, box), b = renderGroundTruth(scene, gaussian);
  double sa = 0.0, sb = 0.0, peakA = 0.0, peakB = 0.0;
  for (std::size_t i = 3; i < a.rgba.size(); i += 4) sa += a.rgba[i], sb += b.rgba[i], peakA = std::max(peakA, a.rgba[i]), peakB = std::max(peakB, b.rgba[i]);
  EXPECT_NEAR(sb / sa, 1.0, 1e-3);
  EXPECT_LT(peakB, peakA);  // and blurs
}

TEST(GroundTruth, APrincipalOffsetOfWholePixelsMovesTheImageByThemExactly) {
  // Every sub-sample ray is taken about the principal point: 5 px right and 3 px up, pixel
  // (x + 5, y - 3) sees along exactly the ray pixel (x, y) saw (whole and quarter pixels are
  // exact in binary), so its value is the same to the bit.
  const Scene centred = oneSplat(KernelType::Cubic, {1.3, -0.7, 12.0}, 3.0);
  Scene moved = centred;
  moved.camera.principalOffset = {5.0, -3.0};
  GroundTruthOptions options;
  options.samples = 4;
  options.convergence = false;
  const GroundTruth a = renderGroundTruth(centred, options), b = renderGroundTruth(moved, options);
  double lit = 0.0, movedSum = 0.0;
  for (std::size_t i = 3; i < b.rgba.size(); i += 4) movedSum += b.rgba[i];
  for (std::uint32_t y = 3; y < 64; ++y)
    for (std::uint32_t x = 0; x + 5 < 64; ++x)
      for (int c = 0; c < 4; ++c) {
        const double before = a.rgba[(y * 64 + x) * 4 + c];
        EXPECT_EQ(b.rgba[((y - 3) * 64 + x + 5) * 4 + c], before) << x << ", " << y;
        if (c == 3) lit += before;
      }
  EXPECT_GT(lit, 10.0);
  EXPECT_EQ(lit, movedSum) << "the footprint must lie inside both images";
}

}  // namespace
}  // namespace psplat::ref

// The footprint mappings, ellipsoidal kernels and the EWA / Mip schemes, rendered on the device
// and compared with independent float64 evaluations of their definitions (docs/kernels.md):
// ray-plane intersections, distances to rays and the truncated Gaussian's line integral, none
// of which uses core/splat_math.glsl. Validation layer on.
#include <cmath>

#include <glm/gtc/quaternion.hpp>

#include "engine_fixture.h"
#include "model/ellipsoid.h"
#include "scenes/scene_loader.h"
#include "tests/common/random_scenes.h"
#include "tests/common/temp_folder.h"

namespace psplat::test {
namespace {

constexpr double kOffAxisDeg = 30.0;

// One splat 30 degrees off the axis, in the image's +x direction, 10 units from the eye, whose
// plane-mapped footprint is 8 px in radius (128 x 128 at 90 degrees: f = 64 px).
Scene offAxisScene(KernelType kernel) {
  Scene scene = axisScene(128, 128);
  const double phi = kOffAxisDeg * M_PI / 180.0, distance = 10.0;
  Splat s;
  s.position = {distance * std::sin(phi), 0.0, distance * std::cos(phi)};
  s.alpha = 0.8f;
  s.color = {1, 1, 1};
  scene.kernel = {kernel, 8.0 * s.position.z / 64.0};
  scene.splats = {s};
  return scene;
}

// The pixel's ray through its centre, a unit vector in world space (axisScene: right = +x,
// down = +y, forward = +z, f = height / 2).
glm::dvec3 pixelRay(const Scene& scene, double x, double y) {
  const double f = 0.5 * scene.image.height;
  return glm::normalize(glm::dvec3(x + 0.5 - 0.5 * scene.image.width, y + 0.5 - 0.5 * scene.image.height, f));
}

// Distance b from the kernel centre c at which `mapping` evaluates the footprint for ray w.
double mappedDistance(FootprintMode mapping, const glm::dvec3& c, const glm::dvec3& w) {
  switch (mapping) {
    case FootprintMode::Plane: {  // the plane through c parallel to the view plane (z = c.z)
      const glm::dvec3 q = w * (c.z / w.z);
      return glm::length(q - c);
    }
    case FootprintMode::Ray: {  // the plane through c perpendicular to the ray from the eye to c
      const glm::dvec3 n = glm::normalize(c);
      const double along = glm::dot(w, n);
      if (along <= 0.0) return INFINITY;
      const glm::dvec3 q = w * (glm::dot(c, n) / along);
      return glm::length(q - c);
    }
    case FootprintMode::Exact:  // the distance from c to the pixel's ray
      return glm::length(c - glm::dot(c, w) * w);
  }
  return INFINITY;
}

RenderOptions xray32(AAMode aa, FootprintMode mapping) {
  RenderOptions options;
  options.composite = Composite::Xray;
  options.format = TargetFormat::Rgba32f;
  options.aa = aa;
  options.footprint = mapping;
  return options;
}

class MappingTest : public RenderTest, public ::testing::WithParamInterface<std::tuple<FootprintMode, KernelType>> {};

TEST_P(MappingTest, EveryPixelOfAnOffAxisSplatMatchesTheMappingsDefinition) {
  const auto [mapping, kernel] = GetParam();
  const Scene scene = offAxisScene(kernel);
  const ImageData image = render(scene, xray32(AAMode::None, mapping)).image;
  const glm::dvec3 c = scene.splats[0].position;
  double worst = 0.0, total = 0.0, differsFromPlane = 0.0;
  for (std::uint32_t y = 0; y < image.height; ++y)
    for (std::uint32_t x = 0; x < image.width; ++x) {
      const glm::dvec3 w = pixelRay(scene, x, y);
      const double u = mappedDistance(mapping, c, w) / scene.kernel.radius;
      const double expected = u < 1.0 ? 0.8 * footprintValue(kernel, u) : 0.0;
      const double uPlane = mappedDistance(FootprintMode::Plane, c, w) / scene.kernel.radius;
      const double plane = uPlane < 1.0 ? 0.8 * footprintValue(kernel, uPlane) : 0.0;
      worst = std::max(worst, std::abs(pixel(image, x, y, 3) - expected));
      differsFromPlane = std::max(differsFromPlane, std::abs(expected - plane));
      total += expected;
    }
  EXPECT_LT(worst, 1e-3) << toString(mapping);
  EXPECT_GT(total, 20.0);  // the footprint is on the image (0.8 F R^2 = 35 for the Gaussian)
  if (mapping != FootprintMode::Plane) {
    EXPECT_GT(differsFromPlane, 0.05) << "at 30 degrees the mapping must differ visibly from plane";
  }
}

INSTANTIATE_TEST_SUITE_P(
    Mappings, MappingTest,
    ::testing::Combine(::testing::Values(FootprintMode::Plane, FootprintMode::Ray, FootprintMode::Exact),
                       ::testing::Values(KernelType::Gaussian, KernelType::Cubic)),
    [](const auto& info) {
      return std::string(toString(std::get<0>(info.param))) + "_" + toString(std::get<1>(info.param));
    });

// The spread of alpha along the image row through the centre, and across it: second moments.
struct Spread {
  double radial = 0.0, tangential = 0.0;
};
Spread spread(const ImageData& image) {
  double sum = 0.0, sx = 0.0, sy = 0.0;
  for (std::uint32_t y = 0; y < image.height; ++y)
    for (std::uint32_t x = 0; x < image.width; ++x) {
      const double a = pixel(image, x, y, 3);
      sum += a, sx += a * (x + 0.5), sy += a * (y + 0.5);
    }
  const double cx = sx / sum, cy = sy / sum;
  Spread s;
  for (std::uint32_t y = 0; y < image.height; ++y)
    for (std::uint32_t x = 0; x < image.width; ++x) {
      const double a = pixel(image, x, y, 3);
      s.radial += a * (x + 0.5 - cx) * (x + 0.5 - cx) / sum;
      s.tangential += a * (y + 0.5 - cy) * (y + 0.5 - cy) / sum;
    }
  s.radial = std::sqrt(s.radial), s.tangential = std::sqrt(s.tangential);
  return s;
}

TEST_F(RenderTest, OffAxisTheTrueFootprintIsStretchedRadiallyByOneOverCosPhi) {
  // The paper's Eq. 23-25: at 30 degrees a footprint turned to face its ray is 1/cos(30) =
  // 1.155 times as wide radially as one kept parallel to the view plane; across, the same.
  const Scene scene = offAxisScene(KernelType::Gaussian);
  const Spread plane = spread(render(scene, xray32(AAMode::None, FootprintMode::Plane)).image);
  const double expected = 1.0 / std::cos(kOffAxisDeg * M_PI / 180.0);
  for (FootprintMode mapping : {FootprintMode::Ray, FootprintMode::Exact}) {
    const Spread s = spread(render(scene, xray32(AAMode::None, mapping)).image);
    EXPECT_NEAR(s.radial / plane.radial, expected, 0.01 * expected) << toString(mapping);
    EXPECT_NEAR(s.tangential / plane.tangential, 1.0, 0.01) << toString(mapping);
  }
}

// 60 random splats (tests/common/random_scenes.h) in front of the camera whose footprints are at
// least 2.5 px in radius in standard splatting, so that point sampling measures their energy
// well, and stay inside the image (R <= 14.4 px, centres within 19 px of the middle), so that
// no scheme loses energy at the border: 96 x 96 at 90 degrees (f = 48, k = 48 with spacing 1),
// radii 0.3 to 1.8, depths from 6, alphas 0.2 to 0.8; ellipsoids no thinner than a fifth of
// their radius.
Scene wellSampledSplats(unsigned seed, bool ellipsoids) {
  Scene scene = test::randomSplats({.seed = seed, .count = 60, .image = {96, 96}, .fovYDeg = 90.0, .nearDepth = 0.01,
                                    .spacing = 1.0, .depth = {6.0, 1e9}, .minFootprintPx = 2.5, .offAxis = {0.4, 0.4},
                                    .log10Alpha = {std::log10(0.2), std::log10(4.0)}, .smallFraction = 1.0,
                                    .log10Radius = {std::log10(0.3), std::log10(6.0)}, .ellipsoids = ellipsoids,
                                    .shapes = {.thinFraction = 0.0, .axes = {0.2, 1.0}, .longest = 1.0}});
  scene.kernel.radius = 2.0;
  return scene;
}

class FilterEnergyTest : public RenderTest,
                         public ::testing::WithParamInterface<std::tuple<AAMode, FootprintMode, bool, KernelType>> {};

TEST_P(FilterEnergyTest, KeepsTheSummedAlphaOfStandardSplatting) {
  const auto [aa, mapping, ellipsoids, kernel] = GetParam();
  Scene scene = wellSampledSplats(7, ellipsoids);
  scene.kernel.type = kernel;
  const double none = channelSum(render(scene, xray32(AAMode::None, mapping)).image, 3);
  const double filtered = channelSum(render(scene, xray32(aa, mapping)).image, 3);
  EXPECT_GT(none, 10.0);
  EXPECT_NEAR(filtered / none, 1.0, 0.02) << toString(aa) << " " << toString(mapping);
}

INSTANTIATE_TEST_SUITE_P(
    Schemes, FilterEnergyTest,
    ::testing::Combine(::testing::Values(AAMode::Ewa, AAMode::Mip),
                       ::testing::Values(FootprintMode::Plane, FootprintMode::Ray, FootprintMode::Exact),
                       ::testing::Values(false, true), ::testing::Values(KernelType::Gaussian, KernelType::Cubic)),
    [](const auto& info) {
      return std::string(toString(std::get<0>(info.param))) + "_" + toString(std::get<1>(info.param)) +
             (std::get<2>(info.param) ? "_ellipsoid_" : "_sphere_") + toString(std::get<3>(info.param));
    });

TEST_F(RenderTest, EwaKeepsTheAnalyticEnergyOfASubPixelSplat) {
  // Standard splatting point-samples a 0.3 px footprint (it may hit no pixel centre at all);
  // EWA widens it to sqrt(0.3^2 + 1 / v_u) px and keeps alpha F R^2 of the unwidened splat.
  for (KernelType kernel : {KernelType::Gaussian, KernelType::Cubic})
    for (double x : {0.0, 0.013, 0.031}) {
      Scene scene = axisScene(64, 64);  // f = 32
      scene.kernel = {kernel, 0.3 * 20.0 / 32.0};
      Splat s;
      s.position = {x, 0.021, 20.0};
      s.alpha = 0.7f;
      scene.splats = {s};
      const double analytic = 0.7 * footprintEnergy(kernel) * 0.3 * 0.3;
      const double ewa = channelSum(render(scene, xray32(AAMode::Ewa, FootprintMode::Exact)).image, 3);
      EXPECT_NEAR(ewa / analytic, 1.0, 0.02) << toString(kernel) << " x = " << x;
    }
}

TEST_F(RenderTest, EwaAndMipActBeforeKWhereSwanDoesNot) {
  // A splat of 0.6 px radius well before k: swan draws it as none does; ewa and mip widen it.
  Scene scene = axisScene(64, 64);  // k = 32
  Splat s;
  s.position = {0.1, 0.05, 10.0};
  scene.kernel.radius = 0.2;  // R = 0.2 * 32 / 10 = 0.64 px; the splat takes the kernel's radius, so k_i = k
  scene.splats = {s};
  const ImageData none = render(scene, xray32(AAMode::None, FootprintMode::Plane)).image;
  const ImageData swan = render(scene, xray32(AAMode::Swan, FootprintMode::Plane)).image;
  EXPECT_EQ(none.raw, swan.raw);  // d = 10 < k = 32
  for (AAMode aa : {AAMode::Ewa, AAMode::Mip}) {
    const ImageData filtered = render(scene, xray32(aa, FootprintMode::Plane)).image;
    std::size_t lit = 0, litNone = 0;
    for (std::size_t i = 3; i < filtered.rgba.size(); i += 4) lit += filtered.rgba[i] > 0.0f, litNone += none.rgba[i] > 0.0f;
    EXPECT_GT(lit, litNone) << toString(aa);
  }
}

// The truncated 3D Gaussian's line integral along a ray from the eye (the origin) in direction
// w (unit), in closed form: with S the covariance, lambda = |S^-1/2 w| and m the smallest
// Mahalanobis distance along the ray, integral = exp(-m^2/2) sqrt(2 pi) erf(sqrt((9 - m^2)/2)) / lambda.
double gaussianLineIntegral(const glm::dmat3& covariance, const glm::dvec3& centre, const glm::dvec3& w) {
  const glm::dmat3 inverse = glm::inverse(covariance);
  const double ww = glm::dot(w, inverse * w), cw = glm::dot(centre, inverse * w), cc = glm::dot(centre, inverse * centre);
  const double m2 = std::max(cc - cw * cw / ww, 0.0);  // fine in double at these distances
  if (m2 >= 9.0) return 0.0;
  return std::exp(-0.5 * m2) * std::sqrt(2.0 * M_PI) * std::erf(std::sqrt(0.5 * (9.0 - m2))) / std::sqrt(ww);
}

TEST_F(RenderTest, AnEllipsoidalGaussianFromAGaussianSplattingPlyInExactModeIsItsClosedFormPerPixel) {
  // A 3D Gaussian splatting PLY (log scales, rotation w x y z, opacity logit, SH DC colour), as
  // such files are written, loaded by the PLY loader.
  const glm::dquat rotation = glm::angleAxis(0.7, glm::normalize(glm::dvec3(1.0, 2.0, -0.5)));
  const std::string path = tempPath("gaussian_splat.ply");  // the test's own folder, removed afterwards
  {
    std::FILE* f = std::fopen(path.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fprintf(f, "ply\nformat ascii 1.0\nelement vertex 1\n");
    for (const char* p : {"x", "y", "z", "f_dc_0", "f_dc_1", "f_dc_2", "opacity", "scale_0", "scale_1", "scale_2", "rot_0",
                          "rot_1", "rot_2", "rot_3"})
      std::fprintf(f, "property float %s\n", p);
    // opacity logit of 0.9; quaternion scaled by 2 (files need not normalise it)
    std::fprintf(f, "end_header\n3 -1.5 9 0.1 0.2 0.3 %.9g %.9g %.9g %.9g %.9g %.9g %.9g %.9g\n", std::log(0.9 / 0.1),
                 std::log(0.15), std::log(0.5), std::log(1.2), 2 * rotation.w, 2 * rotation.x, 2 * rotation.y, 2 * rotation.z);
    std::fclose(f);
  }
  Scene loaded = loadScene(path);
  ASSERT_EQ(loaded.shapes.size(), 1u);
  Scene scene = axisScene(128, 128);
  scene.splats = loaded.splats;
  scene.shapes = loaded.shapes;
  scene.spacing = loaded.spacing;
  scene.kernel = loaded.kernel;
  const Splat s = scene.splats[0];
  const SplatShape shape = scene.shapes[0];
  EXPECT_NEAR(s.alpha, 0.9f, 1e-6f);
  const ImageData image = render(scene, xray32(AAMode::None, FootprintMode::Exact)).image;
  // The closed form from the file's own numbers: S = R diag(sigma^2) R^T.
  const glm::dmat3 r = glm::mat3_cast(rotation);
  const glm::dmat3 covariance = r * glm::dmat3(0.15 * 0.15, 0, 0, 0, 0.5 * 0.5, 0, 0, 0, 1.2 * 1.2) * glm::transpose(r);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(gaussianCovariance(shape)[i][j], covariance[i][j], 1e-6);
  const glm::dvec3 c = s.position;
  const double centreIntegral = gaussianLineIntegral(covariance, c, glm::normalize(c));
  double worst = 0.0, total = 0.0;
  for (std::uint32_t y = 0; y < image.height; ++y)
    for (std::uint32_t x = 0; x < image.width; ++x) {
      const double expected = double(s.alpha) * gaussianLineIntegral(covariance, c, pixelRay(scene, x, y)) / centreIntegral;
      worst = std::max(worst, std::abs(pixel(image, x, y, 3) - expected));
      total += expected;
    }
  EXPECT_GT(total, 20.0);
  EXPECT_LT(worst, 1e-3);
}

TEST_F(RenderTest, ASphericalShapeRendersTheImageOfTheSphericalKernel) {
  // Every mapping defines the same footprint for a sphere and for a spherical ellipsoid; the
  // two are computed differently (a radius, a whitening), so they agree to float32 rounding.
  for (FootprintMode mapping : {FootprintMode::Plane, FootprintMode::Ray, FootprintMode::Exact})
    for (AAMode aa : {AAMode::None, AAMode::Swan, AAMode::Ewa}) {
      Scene spheres = wellSampledSplats(3, false);
      Scene shapes = spheres;
      for (const Splat& s : shapes.splats) shapes.shapes.push_back(sphereShape(s.radius));
      RenderOptions options = xray32(aa, mapping);
      options.composite = Composite::Over;
      const ImageData a = render(spheres, options).image, b = render(shapes, options).image;
      double worst = 0.0;
      for (std::size_t i = 0; i < a.rgba.size(); ++i) worst = std::max(worst, double(std::abs(a.rgba[i] - b.rgba[i])));
      EXPECT_LT(worst, 1e-4) << toString(mapping) << " " << toString(aa);
      EXPECT_GT(channelSum(a, 3), 10.0);
    }
}

TEST_F(RenderTest, SpheresDrawEveryEllipsoidAsItsBoundingSphere) {
  const Scene ellipsoids = wellSampledSplats(5, true);
  Scene bounding = ellipsoids;
  bounding.shapes.clear();  // each splat's radius is its largest semi-axis
  RenderOptions options = xray32(AAMode::Swan, FootprintMode::Plane);
  const ImageData asSpheres = [&] {
    RenderOptions o = options;
    o.spheres = true;
    return render(ellipsoids, o).image;
  }();
  EXPECT_EQ(asSpheres.raw, render(bounding, options).image.raw);
  EXPECT_NE(asSpheres.raw, render(ellipsoids, options).image.raw);
}

}  // namespace
}  // namespace psplat::test

// The model at the extremes the paper's primitive meets, each with its bound: faint alphas,
// depths far beyond k, many splats on one pixel, the near plane, a 170-degree view, world
// coordinates near 1e6, and non-finite input.
#include <gtest/gtest.h>
#include "model/scene_checks.h"

#include <cmath>

#include "hwmodel/error_metrics.h"
#include "hwmodel/splat_unit.h"
#include "scenes/generators.h"
#include "tests/common/small_checkerboard.h"
#include "model/error.h"

namespace psplat::hw {
namespace {

ChannelFormats all(const NumberFormat& f) { return {f, f, f, f}; }
ChannelFormats all(const char* name) { return all(parseNumberFormat(name, "test")); }

// A 64x64 view down +z from the origin: f = 32 / tan(30 deg) = 55.4 px, k = 55.4 (s = 1).
Scene emptyScene(Composite composite) {
  Scene scene;
  scene.image = {64, 64};
  scene.camera.eye = {0, 0, 0};
  scene.camera.target = {0, 0, 1};
  scene.camera.nearDepth = 0.1;
  scene.spacing = 1.0;
  scene.kernel = {KernelType::Gaussian, 2.0};
  scene.composite = composite;
  return scene;
}

Splat splatAt(double depth, float alpha, double offsetPx = 0.3) {
  Splat s;
  const double f = 32.0 / std::tan(M_PI / 6.0);
  s.position = {offsetPx * depth / f, -0.2 * depth / f, depth};
  s.alpha = alpha;
  return s;
}

SimulationResult run(const Scene& scene, const ChannelFormats& formats, ArithmeticPolicy policy = ArithmeticPolicy::Exact,
                     Rounding rounding = {}) {
  SplatUnitConfig config;
  config.formats = formats;
  config.policy = policy;
  config.rounding = rounding;
  const DrawList list = prepareDrawList(scene, false, config.maxPointSize);
  return simulate(list, scene.kernel.type, blendOperatorFor(scene.composite), config);
}

double peak(const std::vector<double>& image, int channel) {
  double m = 0.0;
  for (std::size_t i = channel; i < image.size(); i += 4) m = std::max(m, image[i]);
  return m;
}

TEST(Stability, AlphasFromOneDownTo1e9KeepTheirRelativePrecisionInBinary32) {
  // Bound: 1e-5 of the splat's alpha (float32 products, table entries and geometry).
  for (int e = 0; e <= 9; ++e) {
    Scene scene = emptyScene(Composite::Xray);
    const float alpha = float(std::pow(10.0, -e));
    scene.splats = {splatAt(20.0, alpha)};
    const SimulationResult r = run(scene, all(binary32Format()));
    EXPECT_LT(measureError(r).maxAbsError, 1e-5 * alpha) << "alpha " << alpha;
    EXPECT_GT(peak(r.model, 3), 0.5 * alpha);
    // unorm8 keeps a splat whose peak fragment reaches half a step, 1/510.
    const SimulationResult u8 = run(scene, all(unormFormat(8)));
    EXPECT_EQ(u8.vanished.size(), alpha * 0.9 < 1.0 / 510 ? 1u : 0u) << "alpha " << alpha;
  }
}

TEST(Stability, DepthsUpTo1e4KAttenuateExactlyAndShowWhichFormatKeepsThem) {
  // Beyond k the screen radius stays 2 px and the peak alpha is (k/d)^2 (Eq. 12), down to 1e-8.
  // Bound: 1e-5 of that alpha in binary32.
  const double k = 32.0 / std::tan(M_PI / 6.0);
  for (double ratio : {1.0, 10.0, 100.0, 1000.0, 10000.0}) {
    Scene scene = emptyScene(Composite::Over);
    scene.splats = {splatAt(ratio * k, 1.0f)};
    const SimulationResult r = run(scene, all(binary32Format()));
    const double expected = 1.0 / (ratio * ratio);
    EXPECT_LT(measureError(r).maxAbsError, 1e-5 * expected) << "d/k " << ratio;
    EXPECT_NEAR(peak(r.reference, 3) / expected, 0.8, 0.2);  // the nearest pixel samples f(u) in [0.6, 1]
    if (ratio == 10000.0) {
      // 1e-8: below fp16's smallest subnormal (6e-8) and unorm16's half step (7.6e-6);
      // bf16 has binary32's exponent range and keeps it.
      EXPECT_EQ(run(scene, all("unorm16")).vanished.size(), 1u);
      EXPECT_EQ(run(scene, all("fp16")).vanished.size(), 1u);
      EXPECT_EQ(run(scene, all("bf16")).vanished.size(), 0u);
    }
  }
}

Scene pileOnOnePixel(Composite composite, float alpha, int count) {
  Scene scene = emptyScene(composite);
  Splat s = splatAt(20.0, alpha, 0.0);
  s.position.y = 0.5 * 20.0 / (32.0 / std::tan(M_PI / 6.0));  // centre on pixel (31, 31)'s centre
  s.position.x = s.position.y;
  s.radius = 0.15f;  // 0.42 px: one fragment, at u = 0
  // Beyond its own k (k_i = f s_i, s_i in proportion to its radius) swan would widen it; this
  // test is about accumulation, so it draws the splats as they are.
  scene.aa = AAMode::None;
  scene.splats.assign(std::size_t(count), s);
  return scene;
}

TEST(Stability, AHundredThousandSplatsOnOnePixelAccumulateWithinTheRoundingBound) {
  // Additive, 1e5 x 1e-5 = 1. Each binary32 add rounds by at most half an ulp of a sum below 1,
  // 2^-24: bound 1e5 * 2^-24 = 6e-3.
  const Scene additive = pileOnOnePixel(Composite::Xray, 1e-5f, 100000);
  const SimulationResult r = run(additive, all(binary32Format()));
  const std::size_t centre = (31 * 64 + 31) * 4 + 3;  // world +x is image left, +y image up
  EXPECT_NEAR(r.reference[centre], 1.0, 1e-6);  // 1e5 * float(1e-5)
  EXPECT_EQ(r.modelFragments, 100000u);
  EXPECT_LT(std::abs(r.model[centre] - 1.0), 100000 * std::ldexp(1.0, -24));
  // unorm12 rounds every 1e-5 (0.04 of a step) to nothing; stochastic rounding keeps the sum in
  // expectation: Binomial(1e5, 0.041) codes, standard deviation 63 codes = 0.015; bound 5 sigma.
  EXPECT_EQ(run(additive, all("unorm12")).model[centre], 0.0);
  const double stochastic = run(additive, all("unorm12"), ArithmeticPolicy::Exact, {RoundingMode::Stochastic, 5}).model[centre];
  EXPECT_NEAR(stochastic, 1.0, 0.077);

  // Over, 1e5 x alpha 0.01 -> 1 - 0.99^1e5 = 1. A blend x + 0.01 (1 - x) stops moving once
  // 0.01 (1 - x) falls below the rounding step of fp16 on [0.5, 1): half an ulp (2^-12) for
  // nearest-even, a whole ulp (2^-11) for lavapipe's toward-zero store. So fp16 stalls 0.024
  // short of 1 with nearest-even and 0.049 short with lavapipe; binary32 gets within 1e-4.
  const Scene over = pileOnOnePixel(Composite::Over, 0.01f, 100000);
  const double lavapipe = run(over, all("fp16"), ArithmeticPolicy::Lavapipe).model[centre];
  const double nearest = run(over, all("fp16")).model[centre];
  EXPECT_NEAR(1.0 - lavapipe, std::ldexp(1.0, -11) / 0.01, 0.002);
  EXPECT_NEAR(1.0 - nearest, std::ldexp(1.0, -12) / 0.01, 0.001);
  EXPECT_LT(1.0 - run(over, all("fp32")).model[centre], 1e-4);
}

TEST(Stability, SplatsAtTheNearPlaneTakeTheQuadPathAndStayExact) {
  // 1e-6 beyond near = 0.1: a radius of 1.1e3 px, drawn as a quad over the whole image.
  Scene scene = emptyScene(Composite::Over);
  Splat s = splatAt(0.1 + 1e-6, 0.5f);
  Splat culled = splatAt(0.1, 0.5f);  // at the near plane: culled, as the engine does
  scene.splats = {s, culled};
  const DrawList list = prepareDrawList(scene, false, 255.0);
  ASSERT_EQ(list.items.size(), 1u);
  EXPECT_EQ(list.items[0].path, DrawPath::Quad);
  const SimulationResult r = run(scene, all(binary32Format()));
  EXPECT_EQ(r.modelFragments, 64u * 64u);
  EXPECT_LT(measureError(r).maxAbsError, 1e-6);  // u < 0.03 everywhere: the footprint is flat
}

TEST(Stability, A170DegreeFieldOfViewStaysWithinTheSnappingBound) {
  // f = 32 / tan(85 deg) = 2.8 px. Bound as for a normal view: 3e-5 (edge pixels under snapping).
  Scene scene = emptyScene(Composite::Over);
  scene.camera.fovYDeg = 170.0;
  scene.spacing = 0.1;  // k = 0.28
  for (int i = -10; i <= 10; ++i)
    for (int j = -10; j <= 10; ++j) {
      Splat s;
      s.position = {i * 1.0, j * 1.0, 0.3 + 0.05 * (i + j + 20)};
      s.alpha = 0.6f;
      s.radius = 0.4f;
      scene.splats.push_back(s);
    }
  const SimulationResult r = run(scene, all(binary32Format()));
  EXPECT_GT(r.splatsDrawn, 300u);
  EXPECT_LT(measureError(r).maxAbsError, 3e-5);
}

Scene checkerboardAt(glm::dvec3 origin) { return test::smallCheckerboard(origin); }

TEST(Stability, CoordinatesNear1e6CostNothingBecauseTheEyeIsSubtractedInDouble) {
  // The engine uploads float32(position - eye) formed in double: the far-from-origin scene
  // keeps the precision of the one at the origin (same 3e-5 bound), up to the double rounding
  // of the translated positions (1e-10).
  const SimulationResult near = run(checkerboardAt({0, 0, 0}), all(binary32Format()));
  const SimulationResult far = run(checkerboardAt({1e6, 1e6, 1e6}), all(binary32Format()));
  EXPECT_LT(measureError(near).maxAbsError, 3e-5);
  EXPECT_LT(measureError(far).maxAbsError, 3e-5);
  EXPECT_EQ(near.modelFragments, far.modelFragments);
}

TEST(Stability, NonFiniteInputIsRefusedWithASentence) {
  const std::pair<const char*, std::function<void(Scene&)>> cases[] = {
      {"position", [](Scene& s) { s.splats[0].position.x = NAN; }},
      {"color", [](Scene& s) { s.splats[0].color.g = INFINITY; }},
      {"alpha", [](Scene& s) { s.splats[0].alpha = NAN; }},
      {"radius", [](Scene& s) { s.splats[0].radius = INFINITY; }},
      {"camera.eye", [](Scene& s) { s.camera.eye.z = -INFINITY; }},
      {"camera principal point offset", [](Scene& s) { s.camera.principalOffset.y = NAN; }},
  };
  for (const auto& [field, spoil] : cases) {
    Scene scene = emptyScene(Composite::Over);
    scene.splats = {splatAt(20.0, 1.0f)};
    spoil(scene);
    try {
      validateScene(scene, "test.json");
      ADD_FAILURE() << field << " was accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace psplat::hw

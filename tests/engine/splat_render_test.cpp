// Rendered images against the paper's claims and the analytic footprint: energy, pixel values,
// compositing order, culling and the quad path. Every test runs with the validation layer on.
#include <cmath>

#include "core/draw_order.h"
#include "engine_fixture.h"
#include "tests/common/lavapipe.h"

namespace psplat::test {
namespace {

class EnergyTest : public RenderTest, public ::testing::WithParamInterface<KernelType> {};

// Section 4's claim, measured: beyond k, the widened and attenuated splat deposits the same
// energy as the unwidened one, and both deposit the footprint's analytic energy.
TEST_P(EnergyTest, BeyondKSwanKeepsTheEnergyOfStandardSplatting) {
  Scene scene = axisScene(64, 64);  // f = 32 px, k = 32
  scene.kernel = {GetParam(), 16.0};
  Splat s;
  s.position = {0.3, -0.2, 4 * 32.0};  // d = 4k: standard radius 16*32/128 = 4 px, swan 16 px
  s.alpha = 0.5f;
  s.color = {1, 1, 1};
  scene.splats = {s};
  RenderOptions options;
  options.composite = Composite::Xray;
  options.format = TargetFormat::Rgba32f;
  options.aa = AAMode::None;
  const double none = channelSum(render(scene, options).image, 3);
  options.aa = AAMode::Swan;
  const double swan = channelSum(render(scene, options).image, 3);

  const double analytic = 0.5 * footprintEnergy(GetParam()) * 4.0 * 4.0;  // alpha F R^2, R = 4 px
  EXPECT_NEAR(swan / none, 1.0, 0.02);
  EXPECT_NEAR(none / analytic, 1.0, 0.02);
  EXPECT_NEAR(swan / analytic, 1.0, 0.02);
}

TEST_P(EnergyTest, BeforeKSwanAndNoneDrawIdenticalImages) {
  Scene scene = axisScene(64, 64);  // k = 32
  scene.kernel = {GetParam(), 2.0};
  for (double d : {4.0, 10.0, 31.0}) {
    Splat s;
    s.position = {d * 0.1, d * -0.05, d};
    s.alpha = 0.7f;
    s.color = {0.2f, 0.5f, 0.9f};
    scene.splats.push_back(s);
  }
  RenderOptions options;
  options.format = TargetFormat::Rgba32f;
  options.aa = AAMode::None;
  const ImageData none = render(scene, options).image;
  options.aa = AAMode::Swan;
  const ImageData swan = render(scene, options).image;
  ASSERT_EQ(none.raw.size(), swan.raw.size());
  EXPECT_EQ(none.raw, swan.raw);
  EXPECT_GT(channelSum(none, 3), 1.0);
}

INSTANTIATE_TEST_SUITE_P(Kernels, EnergyTest, ::testing::Values(KernelType::Gaussian, KernelType::Cubic),
                         [](const auto& info) { return std::string(toString(info.param)); });

TEST_F(RenderTest, PixelsSampleTheFootprintAtTheirDistanceFromTheSubPixelCentre) {
  Scene scene = axisScene(32, 32);  // f = 16
  scene.kernel = {KernelType::Gaussian, 1.0};
  Splat s;
  s.position = {0.0, 0.0, 2.0};       // R = 1 * 16 / 2 = 8 px
  s.position.x = (16.37 - 16.0) * 2.0 / 16.0;  // centre at x = 16.37 px
  s.position.y = (15.81 - 16.0) * 2.0 / 16.0;  // centre at y = 15.81 px
  s.alpha = 1.0f;
  scene.splats = {s};
  RenderOptions options;
  options.format = TargetFormat::Rgba32f;
  const ImageData image = render(scene, options).image;
  for (auto [x, y] : {std::pair{16, 15}, {12, 15}, {20, 18}, {16, 9}, {10, 20}}) {
    const double u = std::hypot(x + 0.5 - 16.37, y + 0.5 - 15.81) / 8.0;
    EXPECT_NEAR(pixel(image, x, y, 3), footprintValue(KernelType::Gaussian, u), 2e-5) << x << "," << y;
  }
  EXPECT_EQ(pixel(image, 16, 2, 3), 0.0f);  // 13.3 px away: outside the footprint
}

TEST_F(RenderTest, ANearOpaqueSplatHidesAFarOneWhateverTheInputOrder) {
  Scene scene = axisScene(32, 32);
  scene.kernel = {KernelType::Gaussian, 1.0};
  Splat nearSplat, farSplat;
  // Both centred on pixel (16, 16)'s centre, where the near footprint's opacity is exactly 1.
  nearSplat.position = {0.5 * 2 / 16, 0.5 * 2 / 16, 2};
  nearSplat.color = {1, 0, 0};
  farSplat.position = {0.5 * 3 / 16, 0.5 * 3 / 16, 3};
  farSplat.color = {0, 1, 0};
  RenderOptions options;
  options.format = TargetFormat::Rgba8;
  options.composite = Composite::Over;
  for (bool nearFirst : {true, false}) {
    scene.splats = nearFirst ? std::vector<Splat>{nearSplat, farSplat} : std::vector<Splat>{farSplat, nearSplat};
    const ImageData image = render(scene, options).image;
    EXPECT_EQ(pixel(image, 16, 16, 0), 1.0f) << "near first: " << nearFirst;
    EXPECT_EQ(pixel(image, 16, 16, 1), 0.0f) << "near first: " << nearFirst;
  }
}

TEST_F(RenderTest, SplatsWiderThanTheLargestPointAreDrawnWhole) {
  PSPLAT_SKIP_UNLESS_LAVAPIPE();
  // R = 200 px (a 400 px point, over lavapipe's 255): drawn as a quad, its energy is intact.
  Scene scene = axisScene(512, 512);  // f = 256
  scene.kernel = {KernelType::Cubic, 200.0 / 256.0};
  Splat s;
  s.position = {0, 0, 1.0};
  s.alpha = 0.25f;
  scene.splats = {s};
  RenderOptions options;
  options.format = TargetFormat::Rgba32f;
  options.composite = Composite::Xray;
  const RenderResult result = render(scene, options);
  EXPECT_EQ(result.stats.quadPath, 1u);
  const double analytic = 0.25 * footprintEnergy(KernelType::Cubic) * 200.0 * 200.0;
  EXPECT_NEAR(channelSum(result.image, 3) / analytic, 1.0, 1e-3);
}

TEST_F(RenderTest, SplatsCentredOffScreenStillCoverTheirVisiblePixels) {
  // A point is clipped by its centre; the quad path keeps the visible part.
  Scene scene = axisScene(32, 32);  // f = 16
  scene.kernel = {KernelType::Gaussian, 1.0};
  Splat s;
  s.position = {(-5.0 - 16.0) * 2.0 / 16.0, 0.0, 2.0};  // centre x = -5 px, y = 16, R = 8 px
  scene.splats = {s};
  RenderOptions options;
  options.format = TargetFormat::Rgba32f;
  const RenderResult result = render(scene, options);
  EXPECT_EQ(result.stats.quadPath, 1u);
  const double u = std::hypot(0.5 + 5.0, 0.5) / 8.0;
  EXPECT_NEAR(pixel(result.image, 0, 15, 3), footprintValue(KernelType::Gaussian, u), 2e-5);
}

TEST_F(RenderTest, SplatsBehindTheEyeOrOutsideTheFrustumAreCulled) {
  // Each splat its own colour, on the axis or mirrored onto it: were the one behind the eye
  // projected through it, it would land on the image's centre too.
  Scene scene = axisScene(32, 32);  // f = 16
  Splat behind, outside, visible;
  behind.position = {0, 0, -5};
  behind.color = {1, 0, 0};
  outside.position = {50, 0, 5};  // 160 px right of the centre, 3.2 px in radius
  outside.color = {0, 1, 0};
  visible.position = {0, 0, 5};
  visible.color = {0, 0, 1};
  scene.splats = {behind, outside, visible};
  RenderOptions options;
  options.format = TargetFormat::Rgba32f;
  const RenderResult result = render(scene, options);
  EXPECT_EQ(result.stats.splatsInput, 3u);
  EXPECT_EQ(result.stats.splatsDrawn, 1u);
  // The engine's draw order holds the visible splat alone, and the image shows only its colour.
  const DrawOrder order = prepareDrawOrder(scene, {AAMode::Swan, FootprintMode::Plane, KernelType::Gaussian},
                                           Composite::Over, false, 255.0);
  ASSERT_EQ(order.entries.size(), 1u);
  EXPECT_EQ(order.entries[0].index, 2u);
  EXPECT_GT(pixel(result.image, 16, 16, 2), 0.5f);
  EXPECT_GT(channelSum(result.image, 2), 1.0);
  EXPECT_EQ(channelSum(result.image, 0), 0.0) << "the splat behind the eye was drawn";
  EXPECT_EQ(channelSum(result.image, 1), 0.0) << "the splat outside the frustum was drawn";
}

TEST_F(RenderTest, EveryTargetFormatAgreesWithFloat32WithinItsPrecision) {
  Scene scene = axisScene(48, 48);
  scene.kernel = {KernelType::Gaussian, 2.0};
  for (int i = 0; i < 40; ++i) {
    Splat s;
    s.position = {std::sin(i * 1.7) * 8, std::cos(i * 2.3) * 8, 12.0 + i};
    s.color = {0.2f + 0.02f * i, 0.8f, 0.5f};
    s.alpha = 0.3f + 0.01f * i;
    scene.splats.push_back(s);
  }
  RenderOptions options;
  options.format = TargetFormat::Rgba32f;
  const ImageData reference = render(scene, options).image;
  std::size_t covered = 0;
  for (std::size_t i = 3; i < reference.rgba.size(); i += 4) covered += reference.rgba[i] > 0.0f;
  ASSERT_GT(covered, 100u);
  struct Target {
    TargetFormat format;
    double bound;  // a pixel: rounding per blend (half a step) accumulated over the overlapping splats
    double step;   // the format's step in [0.5, 1]
  };
  for (const Target& t :
       {Target{TargetFormat::Rgba8, 8.0 / 255, 1.0 / 255}, Target{TargetFormat::Rgba16, 8.0 / 65535, 1.0 / 65535},
        Target{TargetFormat::Rgba16f, 8e-3, std::ldexp(1.0, -11)}}) {
    options.format = t.format;
    const ImageData image = render(scene, options).image;
    double worst = 0.0;
    for (std::size_t i = 0; i < image.rgba.size(); ++i)
      worst = std::max(worst, double(std::abs(image.rgba[i] - reference.rgba[i])));
    EXPECT_LE(worst, t.bound) << toString(t.format);
    // The summed alpha: rounding to the format's steps errs either way, so over the covered
    // pixels its error averages within half a step (on lavapipe 0.06, 0.01 and 0.2 of a half step).
    EXPECT_LE(std::abs(channelSum(image, 3) - channelSum(reference, 3)), 0.5 * t.step * double(covered))
        << toString(t.format);
  }
}

// A static camera redraws without the cull, projection and sort; a moved camera, changed
// settings or invalidate() prepares again, and a kept order draws the image a fresh one does.
TEST_F(RenderTest, AnUnchangedViewKeepsItsDrawOrderAndDrawsTheSameImage) {
  Scene scene = axisScene(32, 32);
  scene.kernel = {KernelType::Gaussian, 1.0};
  for (int i = 0; i < 40; ++i) {
    Splat s;
    s.position = {std::sin(i * 0.7) * 1.5, std::cos(i * 1.1) * 1.5, 3.0 + 0.1 * (i % 7)};
    s.color = {0.02f * i, 0.4f, 0.9f};
    s.alpha = 0.5f;
    scene.splats.push_back(s);
  }
  RenderSettings settings;
  settings.aa = AAMode::Swan;
  HeadlessTarget target(sharedContext(), TargetFormat::Rgba32f, {32, 32});
  SplatRenderer renderer(sharedContext(), vkFormat(TargetFormat::Rgba32f));
  EXPECT_FALSE(renderer.prepare(scene, settings).reusedPrepare);
  target.draw(renderer);
  const ImageData fresh = target.readback();
  EXPECT_GT(channelSum(fresh, 3), 1.0);

  EXPECT_TRUE(renderer.prepare(scene, settings).reusedPrepare);
  target.draw(renderer);
  EXPECT_EQ(target.readback().raw, fresh.raw);

  scene.camera.eye.x += 0.05;
  EXPECT_FALSE(renderer.prepare(scene, settings).reusedPrepare);
  EXPECT_TRUE(renderer.prepare(scene, settings).reusedPrepare);
  settings.kernel = KernelType::Cubic;
  EXPECT_FALSE(renderer.prepare(scene, settings).reusedPrepare);
  renderer.invalidate();
  EXPECT_FALSE(renderer.prepare(scene, settings).reusedPrepare);
}

}  // namespace
}  // namespace psplat::test

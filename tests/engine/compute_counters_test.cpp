// The compute backend's skipped-evaluation counters, which the host reads after the frame's
// fence (record() ends with a barrier from the tile pass's writes to host reads), against the
// hardware model's count of the same: per pixel, the entries of its bin's list that early
// termination skipped, for every bin shape. Bit for bit only on lavapipe (a pixel stops where
// its float32 accumulation crosses the threshold), so it skips elsewhere. Validation layer on.
#include <random>
#include <string>

#include "engine/compute_renderer.h"
#include "engine_fixture.h"
#include "hwmodel/compute_model.h"
#include "tests/common/lavapipe.h"
#include "model/error.h"

namespace psplat::test {
namespace {

// Opaque-ish splats stacked deep over a 45x37 image (a multiple of no bin side): most pixels
// terminate, at different depths, some never.
Scene stackedScene() {
  Scene scene = axisScene(45, 37);
  std::mt19937 random(17);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 2500; ++i) {
    Splat s;
    const double z = 5.0 + 30.0 * unit(random);
    s.position = {(unit(random) - 0.5) * 1.3 * z, (unit(random) - 0.5) * 1.1 * z, z};
    s.radius = float(1.0 + 2.0 * unit(random));
    s.color = {float(unit(random)), float(unit(random)), float(unit(random))};
    s.alpha = float(0.5 + 0.5 * unit(random));
    scene.splats.push_back(s);
  }
  scene.composite = Composite::Under;
  return scene;
}

TEST_F(RenderTest, ComputeSkippedEvaluationsAreTheHardwareModelsCount) {
  PSPLAT_SKIP_UNLESS_LAVAPIPE();
  const Scene scene = stackedScene();
  hw::SplatUnitConfig config;
  config.maxPointSize = sharedContext().maxPointSize();
  config.subpixelBits = int(sharedContext().properties().limits.subPixelPrecisionBits);
  config.reference = false;
  const hw::DrawList list = hw::prepareDrawList(scene, false, config.maxPointSize);
  for (std::uint32_t binWidth : {8u, 4u, 2u}) {
    hw::ComputeCounters counters;
    counters.binWidth = binWidth;
    hw::simulateCompute(list, scene.kernel.type, hw::binary32Format(), config, &counters);
    RenderOptions options;
    options.format = TargetFormat::Rgba32f;
    options.backend = Backend::Compute;
    options.binPixels = 8;  // the model's bins: 8 pixels, binWidth wide
    options.binWidth = int(binWidth);
    const RenderResult drawn = render(scene, options);
    EXPECT_GT(counters.skippedEvaluations, drawn.stats.pixelEvaluations / 10) << "bins " << binWidth << " wide";
    EXPECT_LT(counters.skippedEvaluations, drawn.stats.pixelEvaluations) << "bins " << binWidth << " wide";
    EXPECT_EQ(drawn.stats.skippedEvaluations, counters.skippedEvaluations) << "bins " << binWidth << " wide";
  }
}

// Over and xray never terminate: nothing is skipped, on the device or in the model.
TEST_F(RenderTest, ComputeSkipsNothingOverOrXray) {
  Scene scene = stackedScene();
  hw::SplatUnitConfig config;
  config.maxPointSize = sharedContext().maxPointSize();
  config.reference = false;
  for (Composite composite : {Composite::Over, Composite::Xray}) {
    scene.composite = composite;
    hw::ComputeCounters counters;
    hw::simulateCompute(hw::prepareDrawList(scene, false, config.maxPointSize), scene.kernel.type,
                        hw::binary32Format(), config, &counters);
    EXPECT_EQ(counters.skippedEvaluations, 0u) << toString(composite);
    RenderOptions options;
    options.backend = Backend::Compute;
    EXPECT_EQ(render(scene, options).stats.skippedEvaluations, 0u) << toString(composite);
  }
}

TEST(ComputeCounters, ABinWidthTheBackendLacksIsRefusedNamingTheField) {
  hw::ComputeCounters counters;
  counters.binWidth = 3;
  try {
    hw::simulateCompute(hw::prepareDrawList(axisScene(8, 8), false, 255.0), KernelType::Gaussian,
                        hw::binary32Format(), hw::SplatUnitConfig{}, &counters);
    FAIL() << "bin width 3 was accepted";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "ComputeCounters::binWidth is 3; the compute backend's bins are 8, 4 or 2 wide");
  }
}

}  // namespace
}  // namespace psplat::test

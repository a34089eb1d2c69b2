// A Vulkan call that fails half-way through making a target or a renderer, preparing a frame,
// drawing it or reading it back: everything made before the failure is destroyed. The objects
// live on a device of the test's own, which it destroys at the end: the validation layer
// reports every object still alive on a device that is destroyed.
#include "app/headless.h"
#include "engine/vk_check.h"
#include "engine_fixture.h"

namespace psplat::test {
namespace {

TEST_F(RenderTest, AVulkanFailureAtAnyCheckedCallLeaksNothing) {
  HostDevice hostDevice;
  const auto ctx = hostDevice.wrap();
  Scene scene = axisScene(16, 12);
  Splat s;
  s.position = {0.0, 0.0, 3.0};
  scene.splats.push_back(s);
  RenderSettings settings;
  int failures = 0;
  for (int n = 1; n < 1000; ++n) {
    injectVulkanFailure(n);  // the n-th checked Vulkan call below fails
    std::string error;
    try {
      HeadlessTarget target(*ctx, TargetFormat::Rgba8, {scene.image.width, scene.image.height});
      SplatRenderer renderer(*ctx, vkFormat(TargetFormat::Rgba8));
      renderer.prepare(scene, settings);
      target.draw(renderer);
      const ImageData image = target.readback();
      EXPECT_GT(channelSum(image, 3), 0.0);
    } catch (const Error& e) {
      error = e.what();
    }
    injectVulkanFailure(0);
    if (error.empty()) break;  // n is past the last checked call: the whole frame ran
    ++failures;
    EXPECT_NE(error.find("failed with VK_ERROR_OUT_OF_DEVICE_MEMORY"), std::string::npos) << error;
  }
  // Target 11 (image 4, read-back buffer 4, pool, command buffer, fence), renderer 6, prepare
  // 13 (three buffers and the pipeline, made before recording), draw 6, read-back 6.
  EXPECT_EQ(failures, 42);
  hostDevice.destroy();
}

}  // namespace
}  // namespace psplat::test

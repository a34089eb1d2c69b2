// A Vulkan call that fails half-way through making a target or a renderer, preparing a frame,
// drawing it or reading it back: everything made before the failure is destroyed. The frame's
// checked calls are counted on a run that fails none (vulkanChecksMade), then each is made to
// fail in turn, on a device of its own that the test destroys at once: the validation layer
// reports every object still alive on a device that is destroyed.
#include <cstdint>

#include "app/headless.h"
#include "engine/vk_check.h"
#include "engine_fixture.h"
#include "tests/common/error_of.h"
#include "model/error.h"

namespace psplat::test {
namespace {

// One frame: a target and a renderer made, the frame prepared, drawn and read back.
// The renderer is made first so that it goes last: the target, which submits, waits for the
// device as it goes (a renderer waits for nothing; its host waits before destroying it).
ImageData drawOneFrame(Context& ctx, const Scene& scene) {
  SplatRenderer renderer(ctx, vkFormat(TargetFormat::Rgba8));
  HeadlessTarget target(ctx, TargetFormat::Rgba8, {scene.image.width, scene.image.height});
  renderer.prepare(scene, RenderSettings{});
  target.draw(renderer);
  return target.readback();
}

TEST_F(RenderTest, AVulkanFailureAtAnyCheckedCallLeaksNothing) {
  Scene scene = axisScene(16, 12);
  Splat s;
  s.position = {0.0, 0.0, 3.0};
  scene.splats.push_back(s);

  std::uint64_t checks = 0;
  {
    HostDevice hostDevice;
    auto ctx = hostDevice.wrap();
    const std::uint64_t before = vulkanChecksMade;
    EXPECT_GT(channelSum(drawOneFrame(*ctx, scene), 3), 0.0);
    checks = vulkanChecksMade - before;
  }
  // A target, a renderer, a prepare, a draw and a read-back each make several.
  ASSERT_GE(checks, 5u);

  for (std::uint64_t n = 1; n <= checks; ++n) {
    const std::size_t messagesBefore = sharedContext().validationMessages().size();
    std::string error;
    {
      HostDevice hostDevice;
      auto ctx = hostDevice.wrap();
      injectVulkanFailure(int(n));  // the n-th checked call from here fails
      try {
        drawOneFrame(*ctx, scene);
      } catch (const Error& e) {
        error = e.what();
      }
      injectVulkanFailure(0);
      ctx.reset();
      hostDevice.destroy();  // validation: every object still on the device
    }
    EXPECT_TRUE(oneSentenceWith(error, "failed with VK_ERROR_OUT_OF_DEVICE_MEMORY"))
        << "checked call " << n << " of " << checks << " was made to fail";
    const auto messages = sharedContext().validationMessages();
    EXPECT_EQ(messages.size(), messagesBefore) << "the failure of checked call " << n << " of " << checks << " ("
                                               << error << ") left objects behind: " << messages.back();
  }
}

}  // namespace
}  // namespace psplat::test

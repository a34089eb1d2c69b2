// A host engine that owns its Vulkan objects: psplat wraps them, records into the host's own
// command buffer inside rendering the host began on its own target, and draws exactly what
// the headless path draws; the host's objects outlive the wrapped context.
#include "engine/resources.h"
#include "engine/vk_check.h"
#include "engine_fixture.h"
#include "host_frame.h"

namespace psplat::test {
namespace {

TEST_F(RenderTest, AHostsOwnDeviceAndTargetGetTheSameSplats) {
  // The host's device is its own, not the one the headless path below draws with, so that
  // objects psplat made on any other device would be a validation error in the host's
  // command buffer.
  HostDevice hostDevice;
  ASSERT_NE(hostDevice.device(), sharedContext().device());
  auto host = hostDevice.wrap();
  EXPECT_EQ(host->device(), hostDevice.device());
  EXPECT_EQ(host->queue(), hostDevice.queue());
  EXPECT_EQ(host->queueFamily(), hostDevice.queueFamily());

  Scene scene = axisScene(40, 30);
  scene.kernel = {KernelType::Cubic, 1.5};
  for (int i = 0; i < 25; ++i) {
    Splat s;
    s.position = {std::sin(i * 0.9) * 3, std::cos(i * 1.3) * 2, 4.0 + 0.3 * i};
    s.color = {0.1f * (i % 10), 0.5f, 1.0f - 0.03f * i};
    s.alpha = 0.6f;
    scene.splats.push_back(s);
  }
  RenderOptions options;
  options.format = TargetFormat::Rgba16f;
  const ImageData expected = render(scene, options).image;  // headless, on the shared context's device
  const VkExtent2D extent{scene.image.width, scene.image.height};
  ASSERT_EQ(expected.raw.size(), std::size_t(extent.width) * extent.height * 8);
  EXPECT_GT(channelSum(expected, 3), 1.0);

  // The host's side: its own image, command pool, fence and submission on its own device
  // (host_frame.h), psplat's own rendering pass recorded into its command buffer.
  std::vector<std::uint8_t> drawn;
  {
    SplatRenderer splats(*host, VK_FORMAT_R16G16B16A16_SFLOAT);
    splats.prepare(scene, resolveSettings(scene, options));
    HostTarget frame(*host, VK_FORMAT_R16G16B16A16_SFLOAT, extent);
    frame.submit(splats);
    drawn = frame.wait();
  }
  ASSERT_EQ(drawn.size(), expected.raw.size());
  std::size_t differing = 0;
  for (std::size_t i = 0; i < drawn.size(); ++i) differing += drawn[i] != expected.raw[i];
  EXPECT_EQ(differing, 0u) << "of " << drawn.size() << " bytes differ from the headless path's";

  // psplat never destroys a wrapped context's objects: once the wrapped context is gone the
  // host's device and queue still run a submission, and the host destroys the device itself
  // (a second destruction, or anything psplat left on it, is a validation error).
  host.reset();
  VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence = VK_NULL_HANDLE;
  ASSERT_EQ(vkCreateFence(hostDevice.device(), &fenceInfo, nullptr, &fence), VK_SUCCESS);
  EXPECT_EQ(vkQueueSubmit(hostDevice.queue(), 0, nullptr, fence), VK_SUCCESS);
  EXPECT_EQ(vkWaitForFences(hostDevice.device(), 1, &fence, VK_TRUE, UINT64_MAX), VK_SUCCESS);
  vkDestroyFence(hostDevice.device(), fence, nullptr);
  hostDevice.destroy();
}

}  // namespace
}  // namespace psplat::test

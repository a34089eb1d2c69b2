// A host engine that owns its Vulkan objects: psplat wraps them, records into the host's own
// command buffer inside rendering the host began on its own target, and draws exactly what
// the headless path draws.
#include "engine/resources.h"
#include "engine/vk_check.h"
#include "engine_fixture.h"

namespace psplat::test {
namespace {

TEST_F(RenderTest, AHostsOwnDeviceAndTargetGetTheSameSplats) {
  Context& owner = sharedContext();
  auto host = Context::wrap(owner.instance(), owner.physicalDevice(), owner.device(), owner.queue(), owner.queueFamily());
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
  const ImageData expected = render(scene, options).image;

  // The host's side: its own image, command pool and submission.
  const VkExtent2D extent{scene.image.width, scene.image.height};
  Image image = createColorTarget(*host, VK_FORMAT_R16G16B16A16_SFLOAT, extent);
  Buffer readback = createHostBuffer(*host, VkDeviceSize(extent.width) * extent.height * 8,
                                     VK_BUFFER_USAGE_TRANSFER_DST_BIT, "test read-back");
  VkCommandPool pool;
  VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  poolInfo.queueFamilyIndex = host->queueFamily();
  PSPLAT_VK_CHECK(vkCreateCommandPool(host->device(), &poolInfo, nullptr, &pool));
  VkCommandBuffer cmd;
  VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  alloc.commandPool = pool;
  alloc.commandBufferCount = 1;
  PSPLAT_VK_CHECK(vkAllocateCommandBuffers(host->device(), &alloc, &cmd));
  {
    SplatRenderer splats(*host, VK_FORMAT_R16G16B16A16_SFLOAT);
    splats.prepare(scene, resolveSettings(scene, options));
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    PSPLAT_VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
    imageBarrier(cmd, image.image.get(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                 VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                 VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT);
    splats.record(cmd, image.view.get(), extent, /*clear=*/true);
    imageBarrier(cmd, image.image.get(), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                 VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                 VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {extent.width, extent.height, 1};
    vkCmdCopyImageToBuffer(cmd, image.image.get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback.buffer.get(), 1,
                           &region);
    PSPLAT_VK_CHECK(vkEndCommandBuffer(cmd));
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &cmd;
    PSPLAT_VK_CHECK(vkQueueSubmit(host->queue(), 1, &submit, VK_NULL_HANDLE));
    PSPLAT_VK_CHECK(vkQueueWaitIdle(host->queue()));
  }
  const auto* bytes = static_cast<const std::uint8_t*>(readback.mapped);
  EXPECT_TRUE(std::equal(expected.raw.begin(), expected.raw.end(), bytes));
  EXPECT_GT(channelSum(expected, 3), 1.0);

  vkDestroyCommandPool(host->device(), pool, nullptr);
  readback = Buffer{};
  image = Image{};
  host.reset();  // a wrapped context destroys nothing of the host's
  EXPECT_NE(owner.device(), VK_NULL_HANDLE);
}

}  // namespace
}  // namespace psplat::test

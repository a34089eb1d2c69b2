// What the embedding tests (host_api_test.cpp, host_compute_test.cpp) stand in for a host
// with: its conventional projection, a way to catch psplat's one sentence, and a host's frame
// on psplat's shared context: its colour target, psplat's commands, a read-back, submitted with
// the frame's fence and waited for only in wait().
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/context.h"
#include "engine/resources.h"
#include "engine/vk_check.h"
#include "model/scene.h"

namespace psplat::test {

// The host's conventional Vulkan (depth 0..1) perspective, right-handed, with y flipped for
// Vulkan's framebuffer.
inline glm::dmat4 hostProjection(double fovYDeg, VkExtent2D extent, double nearZ, double farZ) {
  glm::dmat4 p = glm::perspectiveRH_ZO(glm::radians(fovYDeg), double(extent.width) / extent.height, nearZ, farZ);
  p[1][1] *= -1.0;
  return p;
}

// The sentence of the psplat::Error `f` throws, or "" when it throws none.
inline std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

class HostSubmission {
 public:
  HostSubmission(Context& ctx, VkFormat format, VkExtent2D extent)
      : ctx_(ctx), extent_(extent), bytesPerPixel_(format == VK_FORMAT_R32G32B32A32_SFLOAT ? 16 : 4) {
    color_ = createColorTarget(ctx, format, extent);
    readback_ = createHostBuffer(ctx, VkDeviceSize(extent.width) * extent.height * bytesPerPixel_,
                                 VK_BUFFER_USAGE_TRANSFER_DST_BIT, "test read-back");
    VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    poolInfo.queueFamilyIndex = ctx.queueFamily();
    VkCommandPool pool = VK_NULL_HANDLE;
    PSPLAT_VK_CHECK(vkCreateCommandPool(ctx.device(), &poolInfo, nullptr, &pool));
    pool_ = UniqueCommandPool(ctx.device(), pool);
    VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    alloc.commandPool = pool;
    alloc.commandBufferCount = 1;
    PSPLAT_VK_CHECK(vkAllocateCommandBuffers(ctx.device(), &alloc, &cmd_));
    VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VkFence fence = VK_NULL_HANDLE;
    PSPLAT_VK_CHECK(vkCreateFence(ctx.device(), &fenceInfo, nullptr, &fence));
    fence_ = UniqueFence(ctx.device(), fence);
  }
  ~HostSubmission() { vkDeviceWaitIdle(ctx_.device()); }
  HostSubmission(const HostSubmission&) = delete;
  HostSubmission& operator=(const HostSubmission&) = delete;

  // The host's wait for its fence; then the image's bytes.
  std::vector<std::uint8_t> wait() {
    const VkFence fence = fence_.get();
    PSPLAT_VK_CHECK(vkWaitForFences(ctx_.device(), 1, &fence, VK_TRUE, UINT64_MAX));
    const auto* bytes = static_cast<const std::uint8_t*>(readback_.mapped);
    return {bytes, bytes + readback_.size};
  }

 protected:
  // Record `draw`, which leaves the colour image in TRANSFER_SRC_OPTIMAL with its writes done,
  // then the read-back copy, and submit with the frame's fence (no wait).
  void submitWith(const std::function<void(VkCommandBuffer)>& draw) {
    PSPLAT_VK_CHECK(vkResetCommandBuffer(cmd_, 0));
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    PSPLAT_VK_CHECK(vkBeginCommandBuffer(cmd_, &begin));
    draw(cmd_);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {extent_.width, extent_.height, 1};
    vkCmdCopyImageToBuffer(cmd_, color_.image.get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback_.buffer.get(), 1,
                           &region);
    PSPLAT_VK_CHECK(vkEndCommandBuffer(cmd_));
    VkSubmitInfo submitInfo{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submitInfo.commandBufferCount = 1;
    submitInfo.pCommandBuffers = &cmd_;
    const VkFence fence = fence_.get();
    PSPLAT_VK_CHECK(vkResetFences(ctx_.device(), 1, &fence));
    PSPLAT_VK_CHECK(vkQueueSubmit(ctx_.queue(), 1, &submitInfo, fence));
  }

  Context& ctx_;
  VkExtent2D extent_;
  std::size_t bytesPerPixel_;
  Image color_;
  Buffer readback_;

 private:
  UniqueCommandPool pool_;
  VkCommandBuffer cmd_ = VK_NULL_HANDLE;
  UniqueFence fence_;
};

}  // namespace psplat::test

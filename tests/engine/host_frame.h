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

#include "engine/commands.h"
#include "engine/context.h"
#include "engine/readback.h"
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
    readback_ = ImageReadback(ctx, extent, bytesPerPixel_, "test read-back");
    pool_ = createCommandPool(ctx);
    cmd_ = allocateCommandBuffer(ctx, pool_.get());
    fence_ = createFence(ctx);
  }
  ~HostSubmission() { vkDeviceWaitIdle(ctx_.device()); }
  HostSubmission(const HostSubmission&) = delete;
  HostSubmission& operator=(const HostSubmission&) = delete;

  // The host's wait for its fence; then the image's bytes.
  std::vector<std::uint8_t> wait() {
    const VkFence fence = fence_.get();
    PSPLAT_VK_CHECK(vkWaitForFences(ctx_.device(), 1, &fence, VK_TRUE, UINT64_MAX));
    const std::uint8_t* bytes = readback_.bytes();
    return {bytes, bytes + readback_.size()};
  }

 protected:
  // Record `draw`, which leaves the colour image in TRANSFER_SRC_OPTIMAL with its writes done,
  // then the read-back copy, and submit with the frame's fence (no wait).
  void submitWith(const std::function<void(VkCommandBuffer)>& draw) {
    beginOneTimeCommands(cmd_);
    draw(cmd_);
    readback_.record(cmd_, color_.image.get());
    PSPLAT_VK_CHECK(vkEndCommandBuffer(cmd_));
    submit(ctx_, cmd_, fence_.get());
  }

  Context& ctx_;
  VkExtent2D extent_;
  std::size_t bytesPerPixel_;
  Image color_;
  ImageReadback readback_;

 private:
  UniqueCommandPool pool_;
  VkCommandBuffer cmd_ = VK_NULL_HANDLE;
  UniqueFence fence_;
};

}  // namespace psplat::test

// Reading a colour image back to the host: a host-visible buffer the image's bytes are copied
// into, the copy with the barrier that makes it visible to host reads, and the bytes once the
// fence of that submission has been waited for. The application's headless targets and the
// viewer's screenshots read their images so, and the tests' stand-in host its frames.
#pragma once

#include <cstddef>
#include <cstdint>

#include <vulkan/vulkan.h>

#include "engine/context.h"
#include "engine/resources.h"

namespace psplat {

class ImageReadback {
 public:
  ImageReadback() = default;
  // A buffer for an image of `extent` with `bytesPerPixel` bytes a pixel, rows tightly packed;
  // `purpose` names it in the Error when no memory type suits.
  ImageReadback(const Context& ctx, VkExtent2D extent, std::size_t bytesPerPixel, const char* purpose);

  // Record the copy of `image` (in TRANSFER_SRC_OPTIMAL, its writes already made available to
  // transfers) into the buffer, then the barrier that makes the copy visible to host reads.
  void record(VkCommandBuffer cmd, VkImage image) const;
  // The image's bytes, row 0 (the top) first, once the fence of the submission that holds
  // record() has been waited for (invalidated first where the memory is not coherent).
  const std::uint8_t* bytes() const;
  VkDeviceSize size() const { return buffer_.size; }
  VkExtent2D extent() const { return extent_; }

 private:
  const Context* ctx_ = nullptr;
  VkExtent2D extent_{0, 0};
  Buffer buffer_;
};

}  // namespace psplat

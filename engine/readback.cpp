#include "engine/readback.h"

namespace psplat {

ImageReadback::ImageReadback(const Context& ctx, VkExtent2D extent, std::size_t bytesPerPixel, const char* purpose)
    : ctx_(&ctx), extent_(extent) {
  buffer_ = createBuffer(ctx, VkDeviceSize(extent.width) * extent.height * bytesPerPixel,
                         VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback, purpose);
}

void ImageReadback::record(VkCommandBuffer cmd, VkImage image) const {
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {extent_.width, extent_.height, 1};
  ctx_->vk().CmdCopyImageToBuffer(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer_.buffer.get(), 1, &region);
  VkBufferMemoryBarrier2 toHost{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2};
  toHost.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
  toHost.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
  toHost.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
  toHost.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
  toHost.srcQueueFamilyIndex = toHost.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  toHost.buffer = buffer_.buffer.get();
  toHost.size = VK_WHOLE_SIZE;
  VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.bufferMemoryBarrierCount = 1;
  dep.pBufferMemoryBarriers = &toHost;
  ctx_->vk().CmdPipelineBarrier2(cmd, &dep);
}

const std::uint8_t* ImageReadback::bytes() const {
  // The barrier to host reads and the fence make the copy available; memory that is not
  // coherent needs it made visible too.
  buffer_.invalidate();
  return static_cast<const std::uint8_t*>(buffer_.mapped);
}

}  // namespace psplat

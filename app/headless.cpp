#include "app/headless.h"

#include <chrono>
#include <cstring>

#include <Imath/half.h>

#include "engine/compute_renderer.h"
#include "engine/vk_check.h"

namespace psplat {

const char* toString(TargetFormat f) {
  switch (f) {
    case TargetFormat::Rgba8: return "rgba8";
    case TargetFormat::Rgba16: return "rgba16";
    case TargetFormat::Rgba16f: return "rgba16f";
    case TargetFormat::Rgba32f: return "rgba32f";
  }
  return "?";
}

TargetFormat parseTargetFormat(const std::string& name, const std::string& what) {
  for (TargetFormat f : {TargetFormat::Rgba8, TargetFormat::Rgba16, TargetFormat::Rgba16f, TargetFormat::Rgba32f})
    if (name == toString(f)) return f;
  throw Error(what + " is \"" + name + "\"; it must be rgba8, rgba16, rgba16f or rgba32f");
}

VkFormat vkFormat(TargetFormat f) {
  switch (f) {
    case TargetFormat::Rgba8: return VK_FORMAT_R8G8B8A8_UNORM;
    case TargetFormat::Rgba16: return VK_FORMAT_R16G16B16A16_UNORM;
    case TargetFormat::Rgba16f: return VK_FORMAT_R16G16B16A16_SFLOAT;
    case TargetFormat::Rgba32f: return VK_FORMAT_R32G32B32A32_SFLOAT;
  }
  return VK_FORMAT_UNDEFINED;
}

std::size_t bytesPerPixel(TargetFormat f) {
  switch (f) {
    case TargetFormat::Rgba8: return 4;
    case TargetFormat::Rgba16: return 8;
    case TargetFormat::Rgba16f: return 8;
    case TargetFormat::Rgba32f: return 16;
  }
  return 0;
}

ImageData toImageData(const std::uint8_t* raw, VkExtent2D extent, TargetFormat format) {
  ImageData out;
  out.width = extent.width;
  out.height = extent.height;
  out.format = format;
  const std::size_t pixels = std::size_t(out.width) * out.height;
  out.raw.assign(raw, raw + pixels * bytesPerPixel(format));
  out.rgba.resize(pixels * 4);
  for (std::size_t i = 0; i < pixels * 4; ++i) {
    switch (format) {
      case TargetFormat::Rgba8: out.rgba[i] = out.raw[i] / 255.0f; break;
      case TargetFormat::Rgba16: {
        std::uint16_t v;
        std::memcpy(&v, &out.raw[2 * i], 2);
        out.rgba[i] = v / 65535.0f;
        break;
      }
      case TargetFormat::Rgba16f: {
        Imath::half h;
        std::uint16_t bits;
        std::memcpy(&bits, &out.raw[2 * i], 2);
        h.setBits(bits);
        out.rgba[i] = float(h);
        break;
      }
      case TargetFormat::Rgba32f: std::memcpy(&out.rgba[i], &out.raw[4 * i], 4); break;
    }
  }
  return out;
}

HeadlessTarget::HeadlessTarget(Context& ctx, TargetFormat format, VkExtent2D extent) : ctx_(ctx), format_(format) {
  image_ = createColorTarget(ctx_, vkFormat(format), extent);
  readback_ = createHostBuffer(ctx_, VkDeviceSize(extent.width) * extent.height * bytesPerPixel(format),
                               VK_BUFFER_USAGE_TRANSFER_DST_BIT, "read-back buffer");
  VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  poolInfo.queueFamilyIndex = ctx_.queueFamily();
  VkCommandPool pool = VK_NULL_HANDLE;
  PSPLAT_VK_CHECK(vkCreateCommandPool(ctx_.device(), &poolInfo, nullptr, &pool));
  pool_ = UniqueCommandPool(ctx_.device(), pool);
  VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  alloc.commandPool = pool;
  alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc.commandBufferCount = 1;
  PSPLAT_VK_CHECK(vkAllocateCommandBuffers(ctx_.device(), &alloc, &cmd_));
  VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence = VK_NULL_HANDLE;
  PSPLAT_VK_CHECK(vkCreateFence(ctx_.device(), &fenceInfo, nullptr, &fence));
  fence_ = UniqueFence(ctx_.device(), fence);
}

HeadlessTarget::~HeadlessTarget() {
  vkDeviceWaitIdle(ctx_.device());  // then the members destroy their objects
}

double HeadlessTarget::submit(const std::function<void(VkCommandBuffer)>& recordInside,
                              const std::function<void(VkCommandBuffer)>& recordBefore) {
  PSPLAT_VK_CHECK(vkResetCommandBuffer(cmd_, 0));
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  PSPLAT_VK_CHECK(vkBeginCommandBuffer(cmd_, &begin));
  if (recordBefore) recordBefore(cmd_);
  imageBarrier(cmd_, image_.image.get(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
               VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
               VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT);
  beginRendering(cmd_, image_.view.get(), image_.extent, /*clear=*/true);
  recordInside(cmd_);
  vkCmdEndRendering(cmd_);
  PSPLAT_VK_CHECK(vkEndCommandBuffer(cmd_));
  return submitAndWait();
}

double HeadlessTarget::submitAndWait() {
  const auto start = std::chrono::steady_clock::now();
  VkSubmitInfo submitInfo{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submitInfo.commandBufferCount = 1;
  submitInfo.pCommandBuffers = &cmd_;
  const VkFence fence = fence_.get();
  PSPLAT_VK_CHECK(vkResetFences(ctx_.device(), 1, &fence));
  PSPLAT_VK_CHECK(vkQueueSubmit(ctx_.queue(), 1, &submitInfo, fence));
  PSPLAT_VK_CHECK(vkWaitForFences(ctx_.device(), 1, &fence, VK_TRUE, UINT64_MAX));
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

HeadlessTimings HeadlessTarget::draw(SplatRenderer& renderer) {
  HeadlessTimings t;
  t.gpuMs = submit([&](VkCommandBuffer cmd) { renderer.recordDraws(cmd); },
                   [&](VkCommandBuffer cmd) { renderer.recordUpload(cmd); });
  return t;
}

HeadlessTimings HeadlessTarget::draw(ComputeSplatRenderer& renderer) {
  PSPLAT_VK_CHECK(vkResetCommandBuffer(cmd_, 0));
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  PSPLAT_VK_CHECK(vkBeginCommandBuffer(cmd_, &begin));
  imageBarrier(cmd_, image_.image.get(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
               VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
  renderer.record(cmd_, image_.image.get(), image_.extent);
  // Leave the target as the raster path does, so that readback() serves both.
  imageBarrier(cmd_, image_.image.get(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
               VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
               VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
               VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT);
  PSPLAT_VK_CHECK(vkEndCommandBuffer(cmd_));
  HeadlessTimings t;
  t.gpuMs = submitAndWait();
  return t;
}

ImageData HeadlessTarget::readback(HeadlessTimings* timings) {
  const auto start = std::chrono::steady_clock::now();
  PSPLAT_VK_CHECK(vkResetCommandBuffer(cmd_, 0));
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  PSPLAT_VK_CHECK(vkBeginCommandBuffer(cmd_, &begin));
  imageBarrier(cmd_, image_.image.get(), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
               VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
               VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {image_.extent.width, image_.extent.height, 1};
  vkCmdCopyImageToBuffer(cmd_, image_.image.get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback_.buffer.get(), 1,
                         &region);
  VkBufferMemoryBarrier2 toHost{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2};
  toHost.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
  toHost.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
  toHost.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
  toHost.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
  toHost.srcQueueFamilyIndex = toHost.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  toHost.buffer = readback_.buffer.get();
  toHost.size = VK_WHOLE_SIZE;
  VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.bufferMemoryBarrierCount = 1;
  dep.pBufferMemoryBarriers = &toHost;
  vkCmdPipelineBarrier2(cmd_, &dep);
  PSPLAT_VK_CHECK(vkEndCommandBuffer(cmd_));
  submitAndWait();

  // Coherent memory: no invalidate needed.
  ImageData out = toImageData(static_cast<const std::uint8_t*>(readback_.mapped), image_.extent, format_);
  if (timings)
    timings->readbackMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace psplat

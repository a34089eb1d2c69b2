// Buffers, images and barriers: small free functions over structs that own their Vulkan
// objects (move-only; the objects go with the struct).
#pragma once

#include <string>
#include <utility>

#include <vulkan/vulkan.h>

#include "engine/context.h"
#include "engine/vk_object.h"
#include "engine/vma.h"

namespace psplat {

// How a buffer's memory is used; VMA picks the memory type (engine/vma.h).
enum class MemoryUse {
  DeviceOnly,   // written and read by the device alone (device-local)
  Upload,       // written by the host once or rarely, read by the device: device-local, mapped
                // where the host can write it (lavapipe, integrated, resizable BAR); where not,
                // `mapped` is null and the caller stages (UploadBuffer does)
  HostWrite,    // written by the host every frame, read by the device: mapped, wherever VMA
                // finds host-writable memory (device-local first)
  Staging,      // a transfer source the host writes: host memory, mapped
  Readback,     // written by the device, read by the host: host memory, mapped, cached
};

// A buffer and its VMA allocation (move-only; both go with the struct).
struct Buffer {
  Buffer() = default;
  Buffer(Buffer&& other) noexcept { *this = std::move(other); }
  Buffer& operator=(Buffer&& other) noexcept;
  Buffer(const Buffer&) = delete;
  Buffer& operator=(const Buffer&) = delete;
  ~Buffer() { reset(); }
  void reset();

  struct Handle {
    VkBuffer value = VK_NULL_HANDLE;
    VkBuffer get() const { return value; }
    explicit operator bool() const { return value != VK_NULL_HANDLE; }
  } buffer;
  VkDeviceSize size = 0;
  void* mapped = nullptr;  // host-mapped buffers stay mapped for their lifetime
  VkMemoryPropertyFlags memoryFlags = 0;  // of the memory type VMA chose
  VmaAllocator allocator = nullptr;
  VmaAllocation allocation = nullptr;

  bool deviceLocal() const { return memoryFlags & VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT; }
  // After host writes to [offset, offset + bytes), before the device reads; a no-op where the
  // memory is coherent.
  void flush(VkDeviceSize offset = 0, VkDeviceSize bytes = VK_WHOLE_SIZE) const;
  // After the device's writes are complete (the fence), before host reads; no-op if coherent.
  void invalidate(VkDeviceSize offset = 0, VkDeviceSize bytes = VK_WHOLE_SIZE) const;
};

struct Image {
  Image() = default;
  Image(Image&& other) noexcept { *this = std::move(other); }
  Image& operator=(Image&& other) noexcept;
  Image(const Image&) = delete;
  Image& operator=(const Image&) = delete;
  ~Image() { reset(); }
  void reset();

  struct Handle {
    VkImage value = VK_NULL_HANDLE;
    VkImage get() const { return value; }
    explicit operator bool() const { return value != VK_NULL_HANDLE; }
  } image;
  UniqueImageView view;
  VkFormat format = VK_FORMAT_UNDEFINED;
  VkExtent2D extent{0, 0};
  VmaAllocator allocator = nullptr;
  VmaAllocation allocation = nullptr;
};

// A buffer of `size` bytes for `use`. Throws Error (the Vulkan result, and `purpose`) when VMA
// cannot allocate it.
Buffer createBuffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use, const char* purpose);

// A device-read buffer the host fills through `mapped` (write, then flush) where the memory is
// host-writable, or through a staging buffer whose copy recordCopy() records (then `pending`).
struct UploadBuffer {
  Buffer device;
  Buffer staging;  // only where `device` is not mapped
  bool pending = false;  // staged bytes not yet copied
  VkDeviceSize dirtyBegin = 0, dirtyEnd = 0;  // of those, the range the copy takes
  // Where the host writes: `device.mapped` or `staging.mapped`.
  void* target() const { return device.mapped ? device.mapped : staging.mapped; }
  // The host wrote [offset, offset + bytes) of target(): flush it, and mark a staged copy due.
  void wrote(VkDeviceSize offset, VkDeviceSize bytes);
  // Record the staged copy of the bytes written since the last one, when one is due; returns
  // whether it recorded one (the caller then records the barrier to its readers).
  bool recordCopy(const Context& ctx, VkCommandBuffer cmd);
};
// Whether createUploadBuffer(ctx, size, usage, ..., forceStaging) would add a staging buffer:
// forceStaging, or the memory type VMA picks for it is not host-visible (asked of VMA without
// allocating anything).
bool uploadIsStaged(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, bool forceStaging);
// `forceStaging`: stage even where the device buffer could be mapped (a test seam).
UploadBuffer createUploadBuffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, const char* purpose,
                                bool forceStaging = false);

// "VkFormat 97 (R16G16B16A16Sfloat)": the number and vulkan.hpp's name, for messages.
std::string formatName(VkFormat format);

// Depth formats: whether `format` has a depth aspect, and a stencil aspect too.
bool isDepthFormat(VkFormat format);
bool hasStencilAspect(VkFormat format);

// A device-local 2D colour image usable as attachment and copy source; throws Error when the
// format cannot be blended into on this device.
Image createColorTarget(const Context& ctx, VkFormat format, VkExtent2D extent);
// A device-local 2D image of `usage` with its memory and a view of `aspect`.
Image createTargetImage(const Context& ctx, VkFormat format, VkExtent2D extent, VkImageUsageFlags usage,
                        VkImageAspectFlags aspect, const char* purpose);

// A device-local 2D depth image usable as a depth attachment, with a view of its depth aspect;
// throws Error when `format` is not a depth format or not a depth attachment on this device.
Image createDepthTarget(const Context& ctx, VkFormat format, VkExtent2D extent);

UniqueShaderModule createShaderModule(const Context& ctx, const std::uint32_t* code, std::size_t bytes);

// A graphics pipeline for dynamic rendering into one colour attachment, no vertex input (the
// shaders pull their data), viewport and scissor dynamic. With a depth format it tests depth
// with `depthCompare` and never writes it (a depth-and-stencil format is declared as the
// stencil attachment's format too, with the stencil test off).
struct PipelineDesc {
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkShaderModule vertex = VK_NULL_HANDLE, fragment = VK_NULL_HANDLE;
  const VkSpecializationInfo* specialization = nullptr;  // for both stages
  VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkPipelineColorBlendAttachmentState blend{};
  VkFormat colorFormat = VK_FORMAT_UNDEFINED;
  VkFormat depthFormat = VK_FORMAT_UNDEFINED;  // UNDEFINED: no depth attachment
  VkCompareOp depthCompare = VK_COMPARE_OP_LESS_OR_EQUAL;
  // A render pass instead of dynamic rendering (the raster backend's layers pass): its subpass 0,
  // `colorAttachments` attachments each with `blend`, and the blend state's flags.
  VkRenderPass renderPass = VK_NULL_HANDLE;
  std::uint32_t colorAttachments = 1;
  VkPipelineColorBlendStateCreateFlags blendFlags = 0;
  bool depthWrite = false;  // the depth test writes (the expected-depth pass, engine/layer_depth.h)
};
UniquePipeline createGraphicsPipeline(const Context& ctx, const PipelineDesc& desc);

// Begin dynamic rendering on one colour attachment in COLOR_ATTACHMENT_OPTIMAL, cleared to
// transparent black or loaded, and set the viewport and scissor to the whole extent.
void beginRendering(const Context& ctx, VkCommandBuffer cmd, VkImageView target, VkExtent2D extent, bool clear);
// The same with a depth attachment (DEPTH_ATTACHMENT_OPTIMAL, or DEPTH_STENCIL_ATTACHMENT_OPTIMAL
// and bound as the stencil attachment too for a format with stencil), loaded and stored.
void beginRendering(const Context& ctx, VkCommandBuffer cmd, VkImageView target, VkImageView depth, VkFormat depthFormat,
                    VkExtent2D extent, bool clear);

void imageBarrier(const Context& ctx, VkCommandBuffer cmd, VkImage image, VkImageLayout oldLayout, VkImageLayout newLayout,
                  VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                  VkAccessFlags2 dstAccess);
// The same for another aspect (VK_IMAGE_ASPECT_DEPTH_BIT for a depth target).
void imageBarrier(const Context& ctx, VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout oldLayout,
                  VkImageLayout newLayout, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                  VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess);
// A global memory barrier: writes at srcStage/srcAccess made visible to dstStage/dstAccess.
void memoryBarrier(const Context& ctx, VkCommandBuffer cmd, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                   VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess);

}  // namespace psplat

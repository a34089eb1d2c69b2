// Buffers, images and barriers: small free functions over structs that own their Vulkan
// objects (move-only; the objects go with the struct).
#pragma once

#include <string>

#include <vulkan/vulkan.h>

#include "engine/context.h"
#include "engine/vk_object.h"

namespace psplat {

struct Buffer {
  UniqueMemory memory;  // declared first: destroyed after the buffer bound to it
  UniqueBuffer buffer;
  VkDeviceSize size = 0;
  void* mapped = nullptr;  // host-visible buffers stay mapped for their lifetime
};

struct Image {
  UniqueMemory memory;  // destroyed last: view, then image, then memory
  UniqueImage image;
  UniqueImageView view;
  VkFormat format = VK_FORMAT_UNDEFINED;
  VkExtent2D extent{0, 0};
};

// The first memory type allowed by `typeBits` with all of `required`; throws Error naming the
// missing properties (never falls back to another type).
std::uint32_t findMemoryType(const Context& ctx, std::uint32_t typeBits, VkMemoryPropertyFlags required,
                             const char* purpose);
// findMemoryType's refusal, one sentence: the device, `required` in hexadecimal and by name,
// and what the memory was for.
std::string memoryTypeRefusal(const std::string& deviceName, VkMemoryPropertyFlags required, const char* purpose);

// Whether a memory type allowed by `typeBits` has all of `flags`.
bool hasMemoryType(const Context& ctx, std::uint32_t typeBits, VkMemoryPropertyFlags flags);

// A buffer in memory with all of `required`, mapped for its lifetime when that includes
// HOST_VISIBLE (which must then come with HOST_COHERENT: psplat never flushes).
Buffer createBuffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, VkMemoryPropertyFlags required,
                    const char* purpose);

// A host-visible, coherent, persistently mapped buffer.
Buffer createHostBuffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, const char* purpose);

// "VkFormat 97 (R16G16B16A16Sfloat)": the number and vulkan.hpp's name, for messages.
std::string formatName(VkFormat format);

// Depth formats: whether `format` has a depth aspect, and a stencil aspect too.
bool isDepthFormat(VkFormat format);
bool hasStencilAspect(VkFormat format);

// A device-local 2D colour image usable as attachment and copy source; throws Error when the
// format cannot be blended into on this device.
Image createColorTarget(const Context& ctx, VkFormat format, VkExtent2D extent);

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
};
UniquePipeline createGraphicsPipeline(const Context& ctx, const PipelineDesc& desc);

// Begin dynamic rendering on one colour attachment in COLOR_ATTACHMENT_OPTIMAL, cleared to
// transparent black or loaded, and set the viewport and scissor to the whole extent.
void beginRendering(VkCommandBuffer cmd, VkImageView target, VkExtent2D extent, bool clear);
// The same with a depth attachment (DEPTH_ATTACHMENT_OPTIMAL, or DEPTH_STENCIL_ATTACHMENT_OPTIMAL
// and bound as the stencil attachment too for a format with stencil), loaded and stored.
void beginRendering(VkCommandBuffer cmd, VkImageView target, VkImageView depth, VkFormat depthFormat,
                    VkExtent2D extent, bool clear);

void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageLayout oldLayout, VkImageLayout newLayout,
                  VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                  VkAccessFlags2 dstAccess);
// The same for another aspect (VK_IMAGE_ASPECT_DEPTH_BIT for a depth target).
void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout oldLayout,
                  VkImageLayout newLayout, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                  VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess);
// A global memory barrier: writes at srcStage/srcAccess made visible to dstStage/dstAccess.
void memoryBarrier(VkCommandBuffer cmd, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                   VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess);

}  // namespace psplat

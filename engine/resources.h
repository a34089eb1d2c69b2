// Buffers, images and barriers: small free functions over structs that own their Vulkan
// objects (move-only; the objects go with the struct).
#pragma once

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

// A host-visible, coherent, persistently mapped buffer.
Buffer createHostBuffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, const char* purpose);

// A device-local 2D colour image usable as attachment and copy source; throws Error when the
// format cannot be blended into on this device.
Image createColorTarget(const Context& ctx, VkFormat format, VkExtent2D extent);

UniqueShaderModule createShaderModule(const Context& ctx, const std::uint32_t* code, std::size_t bytes);

// A graphics pipeline for dynamic rendering into one colour attachment, no vertex input (the
// shaders pull their data), no depth, viewport and scissor dynamic.
struct PipelineDesc {
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkShaderModule vertex = VK_NULL_HANDLE, fragment = VK_NULL_HANDLE;
  const VkSpecializationInfo* specialization = nullptr;  // for both stages
  VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkPipelineColorBlendAttachmentState blend{};
  VkFormat colorFormat = VK_FORMAT_UNDEFINED;
};
UniquePipeline createGraphicsPipeline(const Context& ctx, const PipelineDesc& desc);

// Begin dynamic rendering on one colour attachment in COLOR_ATTACHMENT_OPTIMAL, cleared to
// transparent black or loaded, and set the viewport and scissor to the whole extent.
void beginRendering(VkCommandBuffer cmd, VkImageView target, VkExtent2D extent, bool clear);

void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageLayout oldLayout, VkImageLayout newLayout,
                  VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                  VkAccessFlags2 dstAccess);

}  // namespace psplat

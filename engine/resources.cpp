#include "engine/resources.h"

#include <cstdio>
#include <string>

#include "engine/vk_check.h"

#include <vulkan/vulkan.hpp>
#include <vulkan/vulkan_to_string.hpp>

namespace psplat {

std::uint32_t findMemoryType(const Context& ctx, std::uint32_t typeBits, VkMemoryPropertyFlags required,
                             const char* purpose) {
  const auto& mem = ctx.memoryProperties();
  for (std::uint32_t i = 0; i < mem.memoryTypeCount; ++i)
    if ((typeBits & (1u << i)) && (mem.memoryTypes[i].propertyFlags & required) == required) return i;
  throw Error(memoryTypeRefusal(ctx.deviceName(), required, purpose));
}

std::string memoryTypeRefusal(const std::string& deviceName, VkMemoryPropertyFlags required, const char* purpose) {
  char hex[16];
  std::snprintf(hex, sizeof hex, "0x%x", unsigned(required));
  return "device \"" + deviceName + "\" has no memory type with properties " + hex + " (" +
         vk::to_string(vk::MemoryPropertyFlags(required)) + ") for the " + purpose;
}

bool hasMemoryType(const Context& ctx, std::uint32_t typeBits, VkMemoryPropertyFlags flags) {
  const auto& mem = ctx.memoryProperties();
  for (std::uint32_t i = 0; i < mem.memoryTypeCount; ++i)
    if ((typeBits & (1u << i)) && (mem.memoryTypes[i].propertyFlags & flags) == flags) return true;
  return false;
}

namespace {
// Memory for `req` of the first allowed type with all of `required`.
UniqueMemory allocateMemory(const Context& ctx, const VkMemoryRequirements& req, VkMemoryPropertyFlags required,
                            const char* purpose) {
  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.allocationSize = req.size;
  alloc.memoryTypeIndex = findMemoryType(ctx, req.memoryTypeBits, required, purpose);
  VkDeviceMemory memory = VK_NULL_HANDLE;
  PSPLAT_VK_CHECK(vkAllocateMemory(ctx.device(), &alloc, nullptr, &memory));
  return UniqueMemory(ctx.device(), memory);
}

// Memory of the first allowed type with all of `required`, bound to `buffer` or `image`.
UniqueMemory boundMemory(const Context& ctx, VkBuffer buffer, VkMemoryPropertyFlags required, const char* purpose) {
  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(ctx.device(), buffer, &req);
  UniqueMemory memory = allocateMemory(ctx, req, required, purpose);
  PSPLAT_VK_CHECK(vkBindBufferMemory(ctx.device(), buffer, memory.get(), 0));
  return memory;
}
UniqueMemory boundMemory(const Context& ctx, VkImage image, VkMemoryPropertyFlags required, const char* purpose) {
  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(ctx.device(), image, &req);
  UniqueMemory memory = allocateMemory(ctx, req, required, purpose);
  PSPLAT_VK_CHECK(vkBindImageMemory(ctx.device(), image, memory.get(), 0));
  return memory;
}
}  // namespace

Buffer createBuffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, VkMemoryPropertyFlags required,
                    const char* purpose) {
  const VkDevice device = ctx.device();
  Buffer b;  // owns each object as soon as it exists: a later failure destroys the earlier ones
  b.size = size;
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = size;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  VkBuffer buffer = VK_NULL_HANDLE;
  PSPLAT_VK_CHECK(vkCreateBuffer(device, &info, nullptr, &buffer));
  b.buffer = UniqueBuffer(device, buffer);
  b.memory = boundMemory(ctx, buffer, required, purpose);
  if (required & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT)
    PSPLAT_VK_CHECK(vkMapMemory(device, b.memory.get(), 0, VK_WHOLE_SIZE, 0, &b.mapped));  // freeing unmaps
  return b;
}

Buffer createHostBuffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, const char* purpose) {
  return createBuffer(ctx, size, usage, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT,
                      purpose);
}

std::string formatName(VkFormat format) {
  return "VkFormat " + std::to_string(int(format)) + " (" + vk::to_string(vk::Format(format)) + ")";
}

bool isDepthFormat(VkFormat format) {
  switch (format) {
    case VK_FORMAT_D16_UNORM:
    case VK_FORMAT_X8_D24_UNORM_PACK32:
    case VK_FORMAT_D32_SFLOAT:
    case VK_FORMAT_D16_UNORM_S8_UINT:
    case VK_FORMAT_D24_UNORM_S8_UINT:
    case VK_FORMAT_D32_SFLOAT_S8_UINT: return true;
    default: return false;
  }
}

bool hasStencilAspect(VkFormat format) {
  return format == VK_FORMAT_D16_UNORM_S8_UINT || format == VK_FORMAT_D24_UNORM_S8_UINT ||
         format == VK_FORMAT_D32_SFLOAT_S8_UINT;
}

namespace {
// A device-local 2D image of one level and layer, optimal tiling, with its memory and a view of
// `aspect`: what a colour or depth target is.
Image createTargetImage(const Context& ctx, VkFormat format, VkExtent2D extent, VkImageUsageFlags usage,
                        VkImageAspectFlags aspect, const char* purpose) {
  const VkDevice device = ctx.device();
  Image img;
  img.format = format;
  img.extent = extent;
  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = format;
  info.extent = {extent.width, extent.height, 1};
  info.mipLevels = 1;
  info.arrayLayers = 1;
  info.samples = VK_SAMPLE_COUNT_1_BIT;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = usage;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkImage image = VK_NULL_HANDLE;
  PSPLAT_VK_CHECK(vkCreateImage(device, &info, nullptr, &image));
  img.image = UniqueImage(device, image);
  img.memory = boundMemory(ctx, image, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, purpose);
  VkImageViewCreateInfo viewInfo{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  viewInfo.image = image;
  viewInfo.viewType = VK_IMAGE_VIEW_TYPE_2D;
  viewInfo.format = format;
  viewInfo.subresourceRange = {aspect, 0, 1, 0, 1};
  VkImageView view = VK_NULL_HANDLE;
  PSPLAT_VK_CHECK(vkCreateImageView(device, &viewInfo, nullptr, &view));
  img.view = UniqueImageView(device, view);
  return img;
}

}  // namespace

Image createColorTarget(const Context& ctx, VkFormat format, VkExtent2D extent) {
  VkFormatProperties fp;
  vkGetPhysicalDeviceFormatProperties(ctx.physicalDevice(), format, &fp);
  const VkFormatFeatureFlags needed = VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT |
                                      VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BLEND_BIT |
                                      VK_FORMAT_FEATURE_TRANSFER_SRC_BIT;
  if ((fp.optimalTilingFeatures & needed) != needed)
    throw Error("device \"" + ctx.deviceName() + "\" cannot blend into or read back " + formatName(format) +
                " as a colour target; choose another target format");
  // TRANSFER_DST: the compute backend copies its finished pixels in.
  return createTargetImage(ctx, format, extent,
                           VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                               VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                           VK_IMAGE_ASPECT_COLOR_BIT, "colour target");
}

Image createDepthTarget(const Context& ctx, VkFormat format, VkExtent2D extent) {
  VkFormatProperties fp;
  vkGetPhysicalDeviceFormatProperties(ctx.physicalDevice(), format, &fp);
  if (!isDepthFormat(format) || !(fp.optimalTilingFeatures & VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT))
    throw Error("device \"" + ctx.deviceName() + "\" cannot use " + formatName(format) + " as a depth attachment");
  return createTargetImage(ctx, format, extent, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, VK_IMAGE_ASPECT_DEPTH_BIT,
                           "depth target");
}

UniqueShaderModule createShaderModule(const Context& ctx, const std::uint32_t* code, std::size_t bytes) {
  VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  info.codeSize = bytes;
  info.pCode = code;
  VkShaderModule module = VK_NULL_HANDLE;
  PSPLAT_VK_CHECK(vkCreateShaderModule(ctx.device(), &info, nullptr, &module));
  return UniqueShaderModule(ctx.device(), module);
}

UniquePipeline createGraphicsPipeline(const Context& ctx, const PipelineDesc& desc) {
  VkPipelineShaderStageCreateInfo stages[2] = {
      {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_VERTEX_BIT, desc.vertex, "main",
       desc.specialization},
      {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_FRAGMENT_BIT, desc.fragment,
       "main", desc.specialization}};
  VkPipelineVertexInputStateCreateInfo vertexInput{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  assembly.topology = desc.topology;
  VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  viewport.viewportCount = 1;
  viewport.scissorCount = 1;
  VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  raster.polygonMode = VK_POLYGON_MODE_FILL;
  raster.cullMode = VK_CULL_MODE_NONE;
  raster.lineWidth = 1.0f;
  VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
  VkPipelineDepthStencilStateCreateInfo depthState{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  const bool depth = desc.depthFormat != VK_FORMAT_UNDEFINED;
  depthState.depthTestEnable = depth ? VK_TRUE : VK_FALSE;
  depthState.depthWriteEnable = VK_FALSE;
  depthState.depthCompareOp = desc.depthCompare;
  VkPipelineColorBlendStateCreateInfo blendState{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  blendState.attachmentCount = 1;
  blendState.pAttachments = &desc.blend;
  const VkDynamicState dynamic[2] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
  VkPipelineDynamicStateCreateInfo dynamicState{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
  dynamicState.dynamicStateCount = 2;
  dynamicState.pDynamicStates = dynamic;
  VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
  rendering.colorAttachmentCount = 1;
  rendering.pColorAttachmentFormats = &desc.colorFormat;
  rendering.depthAttachmentFormat = desc.depthFormat;
  if (hasStencilAspect(desc.depthFormat)) rendering.stencilAttachmentFormat = desc.depthFormat;
  VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
  info.pNext = &rendering;
  info.stageCount = 2;
  info.pStages = stages;
  info.pVertexInputState = &vertexInput;
  info.pInputAssemblyState = &assembly;
  info.pViewportState = &viewport;
  info.pRasterizationState = &raster;
  info.pMultisampleState = &multisample;
  info.pColorBlendState = &blendState;
  if (depth) info.pDepthStencilState = &depthState;
  info.pDynamicState = &dynamicState;
  info.layout = desc.layout;
  VkPipeline pipeline = VK_NULL_HANDLE;
  PSPLAT_VK_CHECK(vkCreateGraphicsPipelines(ctx.device(), VK_NULL_HANDLE, 1, &info, nullptr, &pipeline));
  return UniquePipeline(ctx.device(), pipeline);
}

void beginRendering(VkCommandBuffer cmd, VkImageView target, VkExtent2D extent, bool clear) {
  beginRendering(cmd, target, VK_NULL_HANDLE, VK_FORMAT_UNDEFINED, extent, clear);
}

void beginRendering(VkCommandBuffer cmd, VkImageView target, VkImageView depth, VkFormat depthFormat,
                    VkExtent2D extent, bool clear) {
  VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  color.imageView = target;
  color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  color.loadOp = clear ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_LOAD;
  color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  color.clearValue.color = {{0.0f, 0.0f, 0.0f, 0.0f}};
  VkRenderingAttachmentInfo depthAttachment{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  depthAttachment.imageView = depth;
  depthAttachment.imageLayout = hasStencilAspect(depthFormat) ? VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL
                                                              : VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  depthAttachment.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
  depthAttachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
  info.renderArea = {{0, 0}, extent};
  info.layerCount = 1;
  info.colorAttachmentCount = 1;
  info.pColorAttachments = &color;
  if (depth != VK_NULL_HANDLE) {
    info.pDepthAttachment = &depthAttachment;
    if (hasStencilAspect(depthFormat)) info.pStencilAttachment = &depthAttachment;
  }
  vkCmdBeginRendering(cmd, &info);
  const VkViewport viewport{0.0f, 0.0f, float(extent.width), float(extent.height), 0.0f, 1.0f};
  const VkRect2D scissor{{0, 0}, extent};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
}

void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageLayout oldLayout, VkImageLayout newLayout,
                  VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                  VkAccessFlags2 dstAccess) {
  imageBarrier(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, oldLayout, newLayout, srcStage, srcAccess, dstStage, dstAccess);
}

void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout oldLayout,
                  VkImageLayout newLayout, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                  VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) {
  VkImageMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
  barrier.srcStageMask = srcStage;
  barrier.srcAccessMask = srcAccess;
  barrier.dstStageMask = dstStage;
  barrier.dstAccessMask = dstAccess;
  barrier.oldLayout = oldLayout;
  barrier.newLayout = newLayout;
  barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.image = image;
  barrier.subresourceRange = {aspect, 0, 1, 0, 1};
  VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.imageMemoryBarrierCount = 1;
  dep.pImageMemoryBarriers = &barrier;
  vkCmdPipelineBarrier2(cmd, &dep);
}

void memoryBarrier(VkCommandBuffer cmd, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                   VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) {
  VkMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
  barrier.srcStageMask = srcStage;
  barrier.srcAccessMask = srcAccess;
  barrier.dstStageMask = dstStage;
  barrier.dstAccessMask = dstAccess;
  VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.memoryBarrierCount = 1;
  dep.pMemoryBarriers = &barrier;
  vkCmdPipelineBarrier2(cmd, &dep);
}

}  // namespace psplat

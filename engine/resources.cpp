#include "engine/resources.h"

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "engine/vk_check.h"

#define VULKAN_HPP_DISPATCH_LOADER_DYNAMIC 1  // the engine has no prototypes (vk_dispatch.h)
#include <vulkan/vulkan.hpp>
#include <vulkan/vulkan_to_string.hpp>
#include "model/error.h"

namespace psplat {

Buffer& Buffer::operator=(Buffer&& other) noexcept {
  if (this != &other) {
    reset();
    buffer = std::exchange(other.buffer, {});
    size = std::exchange(other.size, 0);
    mapped = std::exchange(other.mapped, nullptr);
    memoryFlags = std::exchange(other.memoryFlags, 0);
    allocator = std::exchange(other.allocator, nullptr);
    allocation = std::exchange(other.allocation, nullptr);
  }
  return *this;
}

void Buffer::reset() {
  if (buffer) vmaDestroyBuffer(allocator, buffer.value, allocation);  // unmaps a mapped allocation
  buffer = {};
  allocation = nullptr;
  mapped = nullptr;
  size = 0;
}

void Buffer::flush(VkDeviceSize offset, VkDeviceSize bytes) const {
  if (allocation && !(memoryFlags & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT))
    PSPLAT_VK_CHECK(vmaFlushAllocation(allocator, allocation, offset, bytes));
}

void Buffer::invalidate(VkDeviceSize offset, VkDeviceSize bytes) const {
  if (allocation && !(memoryFlags & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT))
    PSPLAT_VK_CHECK(vmaInvalidateAllocation(allocator, allocation, offset, bytes));
}

Image& Image::operator=(Image&& other) noexcept {
  if (this != &other) {
    reset();
    view = std::move(other.view);
    image = std::exchange(other.image, {});
    format = other.format;
    extent = other.extent;
    allocator = std::exchange(other.allocator, nullptr);
    allocation = std::exchange(other.allocation, nullptr);
  }
  return *this;
}

void Image::reset() {
  view.reset();  // the view before its image
  if (image) vmaDestroyImage(allocator, image.value, allocation);
  image = {};
  allocation = nullptr;
}

namespace {
VmaAllocationCreateInfo allocationInfo(MemoryUse use) {
  VmaAllocationCreateInfo alloc{};
  switch (use) {
    case MemoryUse::DeviceOnly: alloc.usage = VMA_MEMORY_USAGE_AUTO_PREFER_DEVICE; break;
    case MemoryUse::Upload:
      alloc.usage = VMA_MEMORY_USAGE_AUTO_PREFER_DEVICE;
      alloc.flags = VMA_ALLOCATION_CREATE_HOST_ACCESS_SEQUENTIAL_WRITE_BIT |
                    VMA_ALLOCATION_CREATE_HOST_ACCESS_ALLOW_TRANSFER_INSTEAD_BIT | VMA_ALLOCATION_CREATE_MAPPED_BIT;
      break;
    case MemoryUse::HostWrite:
      alloc.usage = VMA_MEMORY_USAGE_AUTO;
      alloc.flags = VMA_ALLOCATION_CREATE_HOST_ACCESS_SEQUENTIAL_WRITE_BIT | VMA_ALLOCATION_CREATE_MAPPED_BIT;
      break;
    case MemoryUse::Staging:
      alloc.usage = VMA_MEMORY_USAGE_AUTO_PREFER_HOST;
      alloc.flags = VMA_ALLOCATION_CREATE_HOST_ACCESS_SEQUENTIAL_WRITE_BIT | VMA_ALLOCATION_CREATE_MAPPED_BIT;
      break;
    case MemoryUse::Readback:
      alloc.usage = VMA_MEMORY_USAGE_AUTO_PREFER_HOST;
      alloc.flags = VMA_ALLOCATION_CREATE_HOST_ACCESS_RANDOM_BIT | VMA_ALLOCATION_CREATE_MAPPED_BIT;
      break;
  }
  return alloc;
}

VkBufferCreateInfo bufferInfo(VkDeviceSize size, VkBufferUsageFlags usage) {
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = size;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  return info;
}
}  // namespace

Buffer createBuffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use, const char* purpose) {
  const VkBufferCreateInfo info = bufferInfo(size, usage);
  const VmaAllocationCreateInfo alloc = allocationInfo(use);
  Buffer b;
  VkBuffer buffer = VK_NULL_HANDLE;
  VmaAllocation allocation = nullptr;
  VmaAllocationInfo allocated{};
  const VkResult result = ::psplat::vulkanFailureInjected() ? VK_ERROR_OUT_OF_DEVICE_MEMORY
                                                            : vmaCreateBuffer(ctx.allocator(), &info, &alloc, &buffer,
                                                                              &allocation, &allocated);
  ++::psplat::vulkanChecksMade;
  if (result != VK_SUCCESS)
    throw Error("psplat could not allocate " + std::to_string(size) + " bytes for the " + purpose + " on device \"" +
                    ctx.deviceName() + "\": vmaCreateBuffer failed with " + vkResultName(result),
                Error::Kind::Vulkan, int(result));
  b.buffer.value = buffer;
  b.allocator = ctx.allocator();
  b.allocation = allocation;
  b.size = size;
  b.mapped = allocated.pMappedData;
  vmaGetAllocationMemoryProperties(ctx.allocator(), allocation, &b.memoryFlags);
  return b;
}

void UploadBuffer::wrote(VkDeviceSize offset, VkDeviceSize bytes) {
  if (bytes == 0) return;
  if (device.mapped) {
    device.flush(offset, bytes);
  } else {
    staging.flush(offset, bytes);
    dirtyBegin = pending ? std::min(dirtyBegin, offset) : offset;
    dirtyEnd = pending ? std::max(dirtyEnd, offset + bytes) : offset + bytes;
    pending = true;
  }
}

bool UploadBuffer::recordCopy(const Context& ctx, VkCommandBuffer cmd) {
  if (!pending) return false;
  const VkBufferCopy region{dirtyBegin, dirtyBegin, dirtyEnd - dirtyBegin};
  ctx.vk().CmdCopyBuffer(cmd, staging.buffer.get(), device.buffer.get(), 1, &region);
  pending = false;
  return true;
}

bool uploadIsStaged(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, bool forceStaging) {
  if (forceStaging) return true;
  const VkBufferCreateInfo info = bufferInfo(std::max<VkDeviceSize>(size, 1), usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT);
  const VmaAllocationCreateInfo alloc = allocationInfo(MemoryUse::Upload);
  std::uint32_t type = 0;
  if (vmaFindMemoryTypeIndexForBufferInfo(ctx.allocator(), &info, &alloc, &type) != VK_SUCCESS) return true;
  return !(ctx.memoryProperties().memoryTypes[type].propertyFlags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT);
}

UploadBuffer createUploadBuffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, const char* purpose,
                                bool forceStaging) {
  UploadBuffer u;
  u.device = createBuffer(ctx, size, usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                          forceStaging ? MemoryUse::DeviceOnly : MemoryUse::Upload, purpose);
  if (forceStaging) u.device.mapped = nullptr;
  if (!u.device.mapped)
    u.staging = createBuffer(ctx, size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUse::Staging, purpose);
  return u;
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
  VmaAllocationCreateInfo alloc{};
  alloc.usage = VMA_MEMORY_USAGE_AUTO_PREFER_DEVICE;
  alloc.flags = VMA_ALLOCATION_CREATE_DEDICATED_MEMORY_BIT;  // render targets: VMA's advice
  VkImage image = VK_NULL_HANDLE;
  VmaAllocation allocation = nullptr;
  const VkResult result = ::psplat::vulkanFailureInjected()
                              ? VK_ERROR_OUT_OF_DEVICE_MEMORY
                              : vmaCreateImage(ctx.allocator(), &info, &alloc, &image, &allocation, nullptr);
  ++::psplat::vulkanChecksMade;
  if (result != VK_SUCCESS)
    throw Error(std::string("psplat could not allocate the ") + purpose + " (" + std::to_string(extent.width) + "x" +
                std::to_string(extent.height) + ") on device \"" + ctx.deviceName() + "\": vmaCreateImage failed with " +
                    vkResultName(result),
                Error::Kind::Vulkan, int(result));
  img.image.value = image;
  img.allocator = ctx.allocator();
  img.allocation = allocation;
  VkImageViewCreateInfo viewInfo{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  viewInfo.image = image;
  viewInfo.viewType = VK_IMAGE_VIEW_TYPE_2D;
  viewInfo.format = format;
  viewInfo.subresourceRange = {aspect, 0, 1, 0, 1};
  VkImageView view = VK_NULL_HANDLE;
  PSPLAT_VK_CHECK(ctx.vk().CreateImageView(device, &viewInfo, ctx.allocationCallbacks(), &view));
  img.view = UniqueImageView(ctx, view);
  return img;
}


Image createColorTarget(const Context& ctx, VkFormat format, VkExtent2D extent) {
  VkFormatProperties fp;
  ctx.vk().GetPhysicalDeviceFormatProperties(ctx.physicalDevice(), format, &fp);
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
  ctx.vk().GetPhysicalDeviceFormatProperties(ctx.physicalDevice(), format, &fp);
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
  PSPLAT_VK_CHECK(ctx.vk().CreateShaderModule(ctx.device(), &info, ctx.allocationCallbacks(), &module));
  return UniqueShaderModule(ctx, module);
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
  depthState.depthWriteEnable = desc.depthWrite ? VK_TRUE : VK_FALSE;
  depthState.depthCompareOp = desc.depthCompare;
  VkPipelineColorBlendStateCreateInfo blendState{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  const std::vector<VkPipelineColorBlendAttachmentState> blends(desc.colorAttachments, desc.blend);
  blendState.flags = desc.blendFlags;
  blendState.attachmentCount = desc.colorAttachments;
  blendState.pAttachments = blends.data();
  const VkDynamicState dynamic[2] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
  VkPipelineDynamicStateCreateInfo dynamicState{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
  dynamicState.dynamicStateCount = 2;
  dynamicState.pDynamicStates = dynamic;
  VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
  rendering.colorAttachmentCount = desc.colorAttachments;
  rendering.pColorAttachmentFormats = &desc.colorFormat;
  rendering.depthAttachmentFormat = desc.depthFormat;
  if (hasStencilAspect(desc.depthFormat)) rendering.stencilAttachmentFormat = desc.depthFormat;
  VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
  info.pNext = desc.renderPass ? nullptr : &rendering;
  info.renderPass = desc.renderPass;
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
  PSPLAT_VK_CHECK(
      ctx.vk().CreateGraphicsPipelines(ctx.device(), VK_NULL_HANDLE, 1, &info, ctx.allocationCallbacks(), &pipeline));
  return UniquePipeline(ctx, pipeline);
}

void beginRendering(const Context& ctx, VkCommandBuffer cmd, VkImageView target, VkExtent2D extent, bool clear) {
  beginRendering(ctx, cmd, target, VK_NULL_HANDLE, VK_FORMAT_UNDEFINED, extent, clear);
}

void beginRendering(const Context& ctx, VkCommandBuffer cmd, VkImageView target, VkImageView depth, VkFormat depthFormat,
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
  const VulkanFunctions& vk = ctx.vk();
  vk.CmdBeginRendering(cmd, &info);
  const VkViewport viewport{0.0f, 0.0f, float(extent.width), float(extent.height), 0.0f, 1.0f};
  const VkRect2D scissor{{0, 0}, extent};
  vk.CmdSetViewport(cmd, 0, 1, &viewport);
  vk.CmdSetScissor(cmd, 0, 1, &scissor);
}

void imageBarrier(const Context& ctx, VkCommandBuffer cmd, VkImage image, VkImageLayout oldLayout, VkImageLayout newLayout,
                  VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                  VkAccessFlags2 dstAccess) {
  imageBarrier(ctx, cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, oldLayout, newLayout, srcStage, srcAccess, dstStage, dstAccess);
}

void imageBarrier(const Context& ctx, VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout oldLayout,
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
  ctx.vk().CmdPipelineBarrier2(cmd, &dep);
}

void memoryBarrier(const Context& ctx, VkCommandBuffer cmd, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                   VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) {
  VkMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
  barrier.srcStageMask = srcStage;
  barrier.srcAccessMask = srcAccess;
  barrier.dstStageMask = dstStage;
  barrier.dstAccessMask = dstAccess;
  VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.memoryBarrierCount = 1;
  dep.pMemoryBarriers = &barrier;
  ctx.vk().CmdPipelineBarrier2(cmd, &dep);
}

}  // namespace psplat

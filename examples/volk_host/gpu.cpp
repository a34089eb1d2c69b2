// The volk host's own Vulkan (gpu.h): every function through volk's pointers.
#include "gpu.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <psplat/psplat.h>

#include "mesh_frag_spv.h"
#include "mesh_vert_spv.h"

namespace gpu {
namespace {

int messages = 0;
VKAPI_ATTR VkBool32 VKAPI_CALL onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT, VkDebugUtilsMessageTypeFlagsEXT,
                                         const VkDebugUtilsMessengerCallbackDataEXT* data, void*) {
  std::fprintf(stderr, "validation: %s\n", data->pMessage);
  ++messages;
  return VK_FALSE;
}

bool hasExtension(VkPhysicalDevice physical, const char* name) {
  std::uint32_t count = 0;
  vkEnumerateDeviceExtensionProperties(physical, nullptr, &count, nullptr);
  std::vector<VkExtensionProperties> extensions(count);
  vkEnumerateDeviceExtensionProperties(physical, nullptr, &count, extensions.data());
  for (const VkExtensionProperties& e : extensions)
    if (std::strcmp(e.extensionName, name) == 0) return true;
  return false;
}

// The first device named like PSPLAT_DEVICE (if set) that psplat accepts, with a queue family of
// the flags psplat needs.
bool pickDevice(Device& d, const psplat::DeviceRequirements& needs) {
  const char* wanted = std::getenv("PSPLAT_DEVICE");
  std::uint32_t count = 0;
  vkEnumeratePhysicalDevices(d.instance, &count, nullptr);
  std::vector<VkPhysicalDevice> devices(count);
  vkEnumeratePhysicalDevices(d.instance, &count, devices.data());
  for (VkPhysicalDevice candidate : devices) {
    VkPhysicalDeviceProperties props;
    vkGetPhysicalDeviceProperties(candidate, &props);
    if (wanted && *wanted && !strcasestr(props.deviceName, wanted)) continue;
    if (const psplat::Status s = psplat::checkPhysicalDevice(vkGetInstanceProcAddr, d.instance, candidate); !s) {
      std::fprintf(stderr, "skipping a device: %s\n", s.message().c_str());
      continue;
    }
    std::uint32_t families = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(candidate, &families, nullptr);
    std::vector<VkQueueFamilyProperties> qf(families);
    vkGetPhysicalDeviceQueueFamilyProperties(candidate, &families, qf.data());
    for (std::uint32_t i = 0; i < families; ++i)
      if ((qf[i].queueFlags & needs.queueFlags) == needs.queueFlags) {
        d.physical = candidate;
        d.family = i;
        return true;
      }
  }
  std::fprintf(stderr, "no Vulkan device psplat can use (named like PSPLAT_DEVICE if set)\n");
  return false;
}

}  // namespace

bool ok(VkResult result, const char* what) {
  if (result == VK_SUCCESS) return true;
  std::fprintf(stderr, "%s failed with VkResult %d\n", what, int(result));
  return false;
}

int validationMessages() { return messages; }

bool Device::create() {
  if (!ok(volkInitialize(), "volkInitialize (opening the Vulkan loader)")) return false;
  const char* env = std::getenv("PSPLAT_VALIDATION");
  const bool validation = env && std::string(env) == "1";
  const psplat::DeviceRequirements needs = psplat::deviceRequirements();
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "psplat_volk_host";
  app.apiVersion = needs.apiVersion;
  const char* layer = "VK_LAYER_KHRONOS_validation";
  const char* debugUtils = VK_EXT_DEBUG_UTILS_EXTENSION_NAME;
  VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  info.pApplicationInfo = &app;
  if (validation) {
    info.enabledLayerCount = 1;
    info.ppEnabledLayerNames = &layer;
    info.enabledExtensionCount = 1;
    info.ppEnabledExtensionNames = &debugUtils;
  }
  if (!ok(vkCreateInstance(&info, nullptr, &instance), "vkCreateInstance")) return false;
  volkLoadInstance(instance);
  if (validation) {
    VkDebugUtilsMessengerCreateInfoEXT m{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    m.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    m.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                    VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    m.pfnUserCallback = onMessage;
    if (!ok(vkCreateDebugUtilsMessengerEXT(instance, &m, nullptr, &messenger), "vkCreateDebugUtilsMessengerEXT"))
      return false;
  }
  if (!pickDevice(*this, needs)) return false;

  // The host's own feature chain (what its renderer wants besides psplat: here sample-rate
  // shading where the device has it, and dynamic rendering for its mesh pass), psplat's merged in.
  VkPhysicalDeviceFeatures available{};
  vkGetPhysicalDeviceFeatures(physical, &available);
  VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  f13.dynamicRendering = VK_TRUE;
  VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f13};
  features.features.sampleRateShading = available.sampleRateShading;
  needs.mergeInto(features, f13);
  std::vector<const char*> extensions = needs.requiredDeviceExtensions;
  for (const char* optional : needs.optionalDeviceExtensions)
    if (hasExtension(physical, optional)) {
      extensions.push_back(optional);
      if (std::strcmp(optional, VK_EXT_MEMORY_BUDGET_EXTENSION_NAME) == 0) memoryBudget = true;
    }
  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queueInfo.queueFamilyIndex = family;
  queueInfo.queueCount = 1;
  queueInfo.pQueuePriorities = &priority;
  VkDeviceCreateInfo deviceInfo{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  deviceInfo.pNext = &features;
  deviceInfo.queueCreateInfoCount = 1;
  deviceInfo.pQueueCreateInfos = &queueInfo;
  deviceInfo.enabledExtensionCount = std::uint32_t(extensions.size());
  deviceInfo.ppEnabledExtensionNames = extensions.data();
  if (!ok(vkCreateDevice(physical, &deviceInfo, nullptr, &device), "vkCreateDevice")) return false;
  volkLoadDevice(device);  // device functions straight from the driver
  vkGetDeviceQueue(device, family, 0, &queue);

  // The host's allocator, which psplat will allocate through too (HostDevice::allocator).
  VmaVulkanFunctions functions{};
  functions.vkGetInstanceProcAddr = vkGetInstanceProcAddr;
  functions.vkGetDeviceProcAddr = vkGetDeviceProcAddr;
  VmaAllocatorCreateInfo allocatorInfo{};
  allocatorInfo.flags = memoryBudget ? VMA_ALLOCATOR_CREATE_EXT_MEMORY_BUDGET_BIT : 0;
  allocatorInfo.physicalDevice = physical;
  allocatorInfo.device = device;
  allocatorInfo.instance = instance;
  allocatorInfo.vulkanApiVersion = needs.apiVersion;
  allocatorInfo.pVulkanFunctions = &functions;
  return ok(vmaCreateAllocator(&allocatorInfo, &allocator), "vmaCreateAllocator");
}

void Device::destroy() {
  if (allocator) vmaDestroyAllocator(allocator);
  if (device) vkDestroyDevice(device, nullptr);
  if (messenger) vkDestroyDebugUtilsMessengerEXT(instance, messenger, nullptr);
  if (instance) vkDestroyInstance(instance, nullptr);
  *this = Device{};
}

bool createImage(const Device& d, VkFormat format, VkExtent2D extent, VkImageUsageFlags usage, VkImageAspectFlags aspect,
                 Image& img) {
  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = format;
  info.extent = {extent.width, extent.height, 1};
  info.mipLevels = info.arrayLayers = 1;
  info.samples = VK_SAMPLE_COUNT_1_BIT;
  info.usage = usage;
  VmaAllocationCreateInfo alloc{};
  alloc.usage = VMA_MEMORY_USAGE_AUTO_PREFER_DEVICE;
  if (!ok(vmaCreateImage(d.allocator, &info, &alloc, &img.image, &img.allocation, nullptr), "vmaCreateImage"))
    return false;
  VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  view.image = img.image;
  view.viewType = VK_IMAGE_VIEW_TYPE_2D;
  view.format = format;
  view.subresourceRange = {aspect, 0, 1, 0, 1};
  return ok(vkCreateImageView(d.device, &view, nullptr, &img.view), "vkCreateImageView");
}

void destroy(const Device& d, Image& img) {
  if (img.view) vkDestroyImageView(d.device, img.view, nullptr);
  if (img.image) vmaDestroyImage(d.allocator, img.image, img.allocation);
  img = Image{};
}

bool createMappedBuffer(const Device& d, VkDeviceSize size, VkBufferUsageFlags usage, bool hostReads, Buffer& b) {
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = size;
  info.usage = usage;
  VmaAllocationCreateInfo alloc{};
  alloc.usage = VMA_MEMORY_USAGE_AUTO;
  alloc.flags = VMA_ALLOCATION_CREATE_MAPPED_BIT | (hostReads ? VMA_ALLOCATION_CREATE_HOST_ACCESS_RANDOM_BIT
                                                              : VMA_ALLOCATION_CREATE_HOST_ACCESS_SEQUENTIAL_WRITE_BIT);
  VmaAllocationInfo allocation{};
  if (!ok(vmaCreateBuffer(d.allocator, &info, &alloc, &b.buffer, &b.allocation, &allocation), "vmaCreateBuffer"))
    return false;
  b.mapped = allocation.pMappedData;
  return true;
}

void destroy(const Device& d, Buffer& b) {
  if (b.buffer) vmaDestroyBuffer(d.allocator, b.buffer, b.allocation);
  b = Buffer{};
}

bool createMeshPipeline(const Device& d, VkFormat colorFormat, VkFormat depthFormat, MeshPipeline& p) {
  VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(glm::mat4)};
  VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layoutInfo.pushConstantRangeCount = 1;
  layoutInfo.pPushConstantRanges = &push;
  if (!ok(vkCreatePipelineLayout(d.device, &layoutInfo, nullptr, &p.layout), "vkCreatePipelineLayout")) return false;
  VkShaderModule modules[2]{};
  const std::uint32_t* code[2] = {mesh_vert_spv, mesh_frag_spv};
  const std::size_t bytes[2] = {sizeof(mesh_vert_spv), sizeof(mesh_frag_spv)};
  for (int i = 0; i < 2; ++i) {
    VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    info.codeSize = bytes[i];
    info.pCode = code[i];
    if (!ok(vkCreateShaderModule(d.device, &info, nullptr, &modules[i]), "vkCreateShaderModule")) return false;
  }
  VkPipelineShaderStageCreateInfo stages[2] = {
      {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_VERTEX_BIT, modules[0], "main", nullptr},
      {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_FRAGMENT_BIT, modules[1], "main", nullptr}};
  VkVertexInputBindingDescription binding{0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX};
  VkVertexInputAttributeDescription attributes[2] = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, position)},
                                                     {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, color)}};
  VkPipelineVertexInputStateCreateInfo input{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  input.vertexBindingDescriptionCount = 1;
  input.pVertexBindingDescriptions = &binding;
  input.vertexAttributeDescriptionCount = 2;
  input.pVertexAttributeDescriptions = attributes;
  VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  viewport.viewportCount = viewport.scissorCount = 1;
  VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  raster.cullMode = VK_CULL_MODE_NONE;
  raster.lineWidth = 1.0f;
  VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
  VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  depth.depthTestEnable = depth.depthWriteEnable = VK_TRUE;
  depth.depthCompareOp = VK_COMPARE_OP_LESS;
  VkPipelineColorBlendAttachmentState blend{};
  blend.colorWriteMask = 0xf;
  VkPipelineColorBlendStateCreateInfo blendState{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  blendState.attachmentCount = 1;
  blendState.pAttachments = &blend;
  const VkDynamicState dynamic[2] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
  VkPipelineDynamicStateCreateInfo dynamicState{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
  dynamicState.dynamicStateCount = 2;
  dynamicState.pDynamicStates = dynamic;
  VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
  rendering.colorAttachmentCount = 1;
  rendering.pColorAttachmentFormats = &colorFormat;
  rendering.depthAttachmentFormat = depthFormat;
  VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
  info.pNext = &rendering;
  info.stageCount = 2;
  info.pStages = stages;
  info.pVertexInputState = &input;
  info.pInputAssemblyState = &assembly;
  info.pViewportState = &viewport;
  info.pRasterizationState = &raster;
  info.pMultisampleState = &multisample;
  info.pDepthStencilState = &depth;
  info.pColorBlendState = &blendState;
  info.pDynamicState = &dynamicState;
  info.layout = p.layout;
  const VkResult result = vkCreateGraphicsPipelines(d.device, VK_NULL_HANDLE, 1, &info, nullptr, &p.pipeline);
  for (VkShaderModule module : modules) vkDestroyShaderModule(d.device, module, nullptr);
  return ok(result, "vkCreateGraphicsPipelines");
}

void destroy(const Device& d, MeshPipeline& p) {
  if (p.pipeline) vkDestroyPipeline(d.device, p.pipeline, nullptr);
  if (p.layout) vkDestroyPipelineLayout(d.device, p.layout, nullptr);
  p = MeshPipeline{};
}

void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout from, VkImageLayout to,
                  VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                  VkAccessFlags2 dstAccess) {
  VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
  b.srcStageMask = srcStage;
  b.srcAccessMask = srcAccess;
  b.dstStageMask = dstStage;
  b.dstAccessMask = dstAccess;
  b.oldLayout = from;
  b.newLayout = to;
  b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = image;
  b.subresourceRange = {aspect, 0, 1, 0, 1};
  VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.imageMemoryBarrierCount = 1;
  dep.pImageMemoryBarriers = &b;
  vkCmdPipelineBarrier2(cmd, &dep);
}

}  // namespace gpu

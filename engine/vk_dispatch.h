// Every Vulkan entry point the engine calls, loaded at run time through one
// PFN_vkGetInstanceProcAddr: the host's own (its loader, volk, or a table of its own) when it
// embeds psplat, or the system loader's, opened with dlopen, when psplat makes its own instance.
// The engine is compiled with VK_NO_PROTOTYPES and does not link libvulkan: a call that is not
// in this table does not compile. Internal: not installed.
#pragma once

#include <vulkan/vulkan.h>

// Loader-level functions (vkGetInstanceProcAddr(NULL, name)).
#define PSPLAT_VK_LOADER_FUNCTIONS(X) \
  X(CreateInstance)                   \
  X(EnumerateInstanceLayerProperties) \
  X(EnumerateInstanceExtensionProperties)

// Instance-level functions, including those that take a physical device.
#define PSPLAT_VK_INSTANCE_FUNCTIONS(X)       \
  X(DestroyInstance)                          \
  X(EnumeratePhysicalDevices)                 \
  X(GetPhysicalDeviceProperties)              \
  X(GetPhysicalDeviceProperties2)             \
  X(GetPhysicalDeviceFeatures2)               \
  X(GetPhysicalDeviceFormatProperties)        \
  X(GetPhysicalDeviceMemoryProperties)        \
  X(GetPhysicalDeviceQueueFamilyProperties)   \
  X(EnumerateDeviceExtensionProperties)       \
  X(CreateDevice)                             \
  X(GetDeviceProcAddr)

// Instance-level functions of extensions, null where the instance lacks them.
#define PSPLAT_VK_INSTANCE_EXTENSION_FUNCTIONS(X) \
  X(CreateDebugUtilsMessengerEXT)                 \
  X(DestroyDebugUtilsMessengerEXT)

// Device-level functions (vkGetDeviceProcAddr: no loader trampoline).
#define PSPLAT_VK_DEVICE_FUNCTIONS(X) \
  X(DestroyDevice)                    \
  X(GetDeviceQueue)                   \
  X(DeviceWaitIdle)                   \
  X(QueueSubmit)                      \
  X(CreateBuffer)                     \
  X(DestroyBuffer)                    \
  X(CreateBufferView)                 \
  X(DestroyBufferView)                \
  X(CreateImage)                      \
  X(DestroyImage)                     \
  X(CreateImageView)                  \
  X(DestroyImageView)                 \
  X(CreateShaderModule)               \
  X(DestroyShaderModule)              \
  X(CreateGraphicsPipelines)          \
  X(CreateComputePipelines)           \
  X(DestroyPipeline)                  \
  X(CreatePipelineLayout)             \
  X(DestroyPipelineLayout)            \
  X(CreateDescriptorSetLayout)        \
  X(DestroyDescriptorSetLayout)       \
  X(CreateDescriptorPool)             \
  X(DestroyDescriptorPool)            \
  X(AllocateDescriptorSets)           \
  X(UpdateDescriptorSets)             \
  X(CreateCommandPool)                \
  X(DestroyCommandPool)               \
  X(AllocateCommandBuffers)           \
  X(ResetCommandBuffer)               \
  X(BeginCommandBuffer)               \
  X(EndCommandBuffer)                 \
  X(CreateFence)                      \
  X(DestroyFence)                     \
  X(ResetFences)                      \
  X(WaitForFences)                    \
  X(CreateRenderPass)                 \
  X(DestroyRenderPass)                \
  X(CreateFramebuffer)                \
  X(DestroyFramebuffer)               \
  X(CmdBeginRenderPass)               \
  X(CmdEndRenderPass)                 \
  X(CmdBeginRendering)                \
  X(CmdEndRendering)                  \
  X(CmdBindPipeline)                  \
  X(CmdBindDescriptorSets)            \
  X(CmdPushConstants)                 \
  X(CmdSetViewport)                   \
  X(CmdSetScissor)                    \
  X(CmdDraw)                          \
  X(CmdDispatchBase)                  \
  X(CmdCopyBuffer)                    \
  X(CmdCopyBufferToImage)             \
  X(CmdCopyImageToBuffer)             \
  X(CmdPipelineBarrier2)

namespace psplat {

struct VulkanFunctions {
  PFN_vkGetInstanceProcAddr GetInstanceProcAddr = nullptr;
  const char* source = "";  // what gave GetInstanceProcAddr, for messages (a string literal)
#define PSPLAT_VK_MEMBER(name) PFN_vk##name name = nullptr;
  PSPLAT_VK_LOADER_FUNCTIONS(PSPLAT_VK_MEMBER)
  PSPLAT_VK_INSTANCE_FUNCTIONS(PSPLAT_VK_MEMBER)
  PSPLAT_VK_INSTANCE_EXTENSION_FUNCTIONS(PSPLAT_VK_MEMBER)
  PSPLAT_VK_DEVICE_FUNCTIONS(PSPLAT_VK_MEMBER)
#undef PSPLAT_VK_MEMBER

  // Each step throws Error naming the first function the loader did not return (and `source`,
  // what gave getInstanceProcAddr: "the host's PFN_vkGetInstanceProcAddr" or the system loader).
  void loadLoader(PFN_vkGetInstanceProcAddr getInstanceProcAddr, const char* source);
  void loadInstance(VkInstance instance);
  void loadDevice(VkDevice device);
};

// The system Vulkan loader (libvulkan.so.1), opened once for the process and never closed; its
// vkGetInstanceProcAddr. Throws Error saying how to install it when it cannot be opened.
PFN_vkGetInstanceProcAddr systemGetInstanceProcAddr();

}  // namespace psplat

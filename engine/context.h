// The Vulkan instance, device and queue psplat draws with, the functions it calls them through
// (engine/vk_dispatch.h) and the memory allocator. Either psplat creates them (headless: the
// system loader, a real GPU if present, else lavapipe), or a host hands over its own and keeps
// ownership (Context::wrap), with its loader, its VmaAllocator and its allocation callbacks.
// Internal: hosts reach it through psplat/psplat.h's Engine.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include <vulkan/vulkan.h>

#include <psplat/psplat.h>

#include "engine/vk_dispatch.h"
#include "engine/vk_object.h"

namespace psplat {

struct ContextOptions {
  std::string deviceName;   // case-insensitive substring of the device name; empty: the best one
  bool validation = false;  // enable VK_LAYER_KHRONOS_validation and record its messages
  // What a program that presents to a window needs beyond psplat's own (the viewer: GLFW's
  // surface extensions, VK_KHR_swapchain). A device lacking a device extension is refused,
  // saying which.
  std::vector<std::string> instanceExtensions, deviceExtensions;
  // When set, the queue psplat picks must also satisfy this (e.g. it can present to the
  // window system); a device with no such graphics queue is refused.
  std::function<bool(VkInstance, VkPhysicalDevice, std::uint32_t family)> presentSupport;
  // What set deviceName, as the refusal of a name no device has says it: this field by
  // default; contextOptionsFromEnvironment names PSPLAT_DEVICE, the psplat program --device.
  std::string deviceNameSource = "ContextOptions::deviceName";
  // At most this many bytes of device memory, whatever the device has (0: what it has): the
  // renderers refuse a scene or frame that needs more (engine/device_memory.h). A test seam, and
  // a way to see whether a scene fits a smaller device; deviceMemoryLimitSource names what set
  // it in those refusals (contextOptionsFromEnvironment: PSPLAT_DEVICE_MEMORY_LIMIT_MB).
  std::uint64_t deviceMemoryLimit = 0;
  std::string deviceMemoryLimitSource = "ContextOptions::deviceMemoryLimit";
  // Enable the pipelineStatisticsQuery and occlusionQueryPrecise features where the device has
  // both (Context::pipelineStatistics() says whether it did): a test seam, for counting what the
  // GPU rasterised and blended.
  bool pipelineStatistics = false;
};

// The ContextOptions a command-line program starts from, read from the environment:
// PSPLAT_VALIDATION=1 turns validation on, and PSPLAT_DEVICE=NAME sets deviceName (the test
// suite sets both: PSPLAT_DEVICE=llvmpipe unless configured with another PSPLAT_TEST_DEVICE);
// PSPLAT_DEVICE_MEMORY_LIMIT_MB=N sets deviceMemoryLimit to N * 10^6 bytes (a whole number
// above 0; anything else throws Error naming it).
ContextOptions contextOptionsFromEnvironment();

// What psplat needs of a device, as found on one.
struct DeviceSupport {
  std::uint32_t apiVersion = 0;
  bool largePoints = false, dynamicRendering = false, synchronization2 = false, graphicsQueue = false;
};
// Why a device with `support` cannot run psplat, as one sentence naming everything it lacks
// ("it lacks the dynamicRendering feature and a graphics queue"); "" when it can.
std::string refusalReason(const DeviceSupport& support);
// What psplat needs of `device`, as found on it; `family` becomes its first graphics queue family.
DeviceSupport deviceSupport(const VulkanFunctions& vk, VkPhysicalDevice device, std::uint32_t& family);

class Context {
 public:
  // Create an instance and pick a device. Throws Error listing each refused device and why, or,
  // when no device's name contains deviceName, naming deviceNameSource and every device found.
  static std::unique_ptr<Context> create(const ContextOptions& options);
  // Use a host's objects; nothing of the host's is destroyed by psplat. The device must have
  // been created with deviceRequirements() (psplat/psplat.h), and `queueFamily` must have
  // graphics. Throws Error (one sentence) for a null handle or loader, a queue family without
  // graphics, or a device that lacks what psplat needs.
  static std::unique_ptr<Context> wrap(const HostDevice& host);
  // The same through the system loader, for programs that link libvulkan themselves.
  static std::unique_ptr<Context> wrap(VkInstance instance, VkPhysicalDevice physicalDevice,
                                       VkDevice device, VkQueue queue, std::uint32_t queueFamily);
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  const VulkanFunctions& vk() const { return vk_; }
  const VkAllocationCallbacks* allocationCallbacks() const { return allocationCallbacks_; }
  VmaAllocator allocator() const { return allocator_; }
  bool memoryBudget() const { return memoryBudget_; }
  // ContextOptions::pipelineStatistics was asked for and the device has both features.
  bool pipelineStatistics() const { return pipelineStatistics_; }
  // VK_EXT_rasterization_order_attachment_access with its colour feature is enabled (a context
  // psplat made, on a device that has it, or a host's that says so in
  // HostDevice::rasterOrderAttachmentsEnabled): the raster backend can draw the layers.
  bool rasterOrderAttachments() const { return rasterOrderAttachments_; }
  // What psplat's owned objects are destroyed through (vk_object.h).
  operator DeviceRef() const { return {device_, &vk_, allocationCallbacks_}; }

  VkInstance instance() const { return instance_; }
  VkPhysicalDevice physicalDevice() const { return physicalDevice_; }
  VkDevice device() const { return device_; }
  VkQueue queue() const { return queue_; }
  std::uint32_t queueFamily() const { return queueFamily_; }
  const VkPhysicalDeviceProperties& properties() const { return properties_; }
  const VkPhysicalDeviceMemoryProperties& memoryProperties() const { return memoryProperties_; }
  std::string deviceName() const { return properties_.deviceName; }
  float maxPointSize() const { return properties_.limits.pointSizeRange[1]; }
  // VkPhysicalDeviceSubgroupProperties::subgroupSize (Vulkan 1.1): how many invocations run
  // together; the compute backend's bins follow it (compute_renderer.h's binShapeForSubgroup).
  std::uint32_t subgroupSize() const { return subgroupSize_; }

  // Validation-layer messages (warnings and errors) recorded so far; a message is a bug.
  std::vector<std::string> validationMessages() const;

  // ContextOptions::deviceMemoryLimit (0: none) and what set it; settable on any context (a
  // wrapped host's too: tests).
  std::uint64_t deviceMemoryLimit() const { return deviceMemoryLimit_; }
  const std::string& deviceMemoryLimitSource() const { return deviceMemoryLimitSource_; }
  void setDeviceMemoryLimit(std::uint64_t bytes, std::string source = "ContextOptions::deviceMemoryLimit") {
    deviceMemoryLimit_ = bytes;
    deviceMemoryLimitSource_ = std::move(source);
  }

 private:
  Context() = default;
  void loadDevice(VmaAllocator hostAllocator);  // the device functions, properties, allocator
  static VKAPI_ATTR VkBool32 VKAPI_CALL onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                  VkDebugUtilsMessageTypeFlagsEXT type,
                                                  const VkDebugUtilsMessengerCallbackDataEXT* data, void* self);
  bool owned_ = false;
  VulkanFunctions vk_;
  const VkAllocationCallbacks* allocationCallbacks_ = nullptr;
  VmaAllocator allocator_ = nullptr;
  bool ownsAllocator_ = false, memoryBudget_ = false, pipelineStatistics_ = false, rasterOrderAttachments_ = false;
  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkPhysicalDevice physicalDevice_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  std::uint32_t queueFamily_ = 0;
  VkPhysicalDeviceProperties properties_{};
  std::uint32_t subgroupSize_ = 0;
  VkPhysicalDeviceMemoryProperties memoryProperties_{};
  std::uint64_t deviceMemoryLimit_ = 0;
  std::string deviceMemoryLimitSource_;
  mutable std::mutex messagesMutex_;
  std::vector<std::string> messages_;
};

}  // namespace psplat

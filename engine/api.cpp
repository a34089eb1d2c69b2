// The public API's Engine and its free functions (psplat/psplat.h) over engine/context.h.
#include <psplat/psplat.h>

#include <algorithm>
#include <cstring>
#include <new>

#include "engine/api_access.h"
#include "engine/vk_check.h"
#include "engine/vma.h"
#include "model/error.h"

namespace psplat {

Status currentStatus() {
  try {
    throw;
  } catch (const Error& e) {
    switch (e.kind()) {
      case Error::Kind::Unsupported: return {StatusCode::Unsupported, e.what()};
      case Error::Kind::HostMemory: return {StatusCode::OutOfHostMemory, e.what()};
      case Error::Kind::DeviceMemory: return {StatusCode::OutOfDeviceMemory, e.what()};
      case Error::Kind::Vulkan: {
        const auto result = VkResult(e.vkResult());
        if (result == VK_ERROR_OUT_OF_DEVICE_MEMORY) return {StatusCode::OutOfDeviceMemory, e.what(), result};
        if (result == VK_ERROR_OUT_OF_HOST_MEMORY) return {StatusCode::OutOfHostMemory, e.what(), result};
        return {StatusCode::VulkanError, e.what(), result};
      }
      case Error::Kind::Invalid: break;
    }
    return {StatusCode::InvalidArgument, e.what()};
  } catch (const std::bad_alloc&) {
    return {StatusCode::OutOfHostMemory, "psplat ran out of host memory"};
  } catch (const std::exception& e) {
    return {StatusCode::InvalidArgument, std::string("psplat failed: ") + e.what()};
  } catch (...) {
    return {StatusCode::InvalidArgument, "psplat failed with an exception that is not a std::exception"};
  }
}

// ---------------------------------------------------------------------------------------------
// Requirements

DeviceRequirements deviceRequirements() {
  DeviceRequirements r;
  r.features.largePoints = VK_TRUE;
  r.vulkan13.dynamicRendering = VK_TRUE;
  r.vulkan13.synchronization2 = VK_TRUE;
  r.optionalDeviceExtensions = {VK_EXT_MEMORY_BUDGET_EXTENSION_NAME, VK_EXT_RASTERIZATION_ORDER_ATTACHMENT_ACCESS_EXTENSION_NAME};
  r.minPushConstantsSize = sizeof(gpu::FrameParams);
  return r;
}

void DeviceRequirements::mergeInto(VkPhysicalDeviceFeatures2& host, VkPhysicalDeviceVulkan13Features& host13) const {
  // Every VkBool32 of the two structures: psplat's on, the host's kept.
  auto merge = [](const VkBool32* ours, VkBool32* theirs, std::size_t count) {
    for (std::size_t i = 0; i < count; ++i) theirs[i] = theirs[i] || ours[i];
  };
  merge(&features.robustBufferAccess, &host.features.robustBufferAccess, sizeof(VkPhysicalDeviceFeatures) / sizeof(VkBool32));
  merge(&vulkan13.robustImageAccess, &host13.robustImageAccess,
        (sizeof(VkPhysicalDeviceVulkan13Features) - offsetof(VkPhysicalDeviceVulkan13Features, robustImageAccess)) /
            sizeof(VkBool32));
}

Status checkPhysicalDevice(PFN_vkGetInstanceProcAddr getInstanceProcAddr, VkInstance instance,
                           VkPhysicalDevice physicalDevice) {
  return guardStatus([&] {
    if (instance == VK_NULL_HANDLE || physicalDevice == VK_NULL_HANDLE)
      throw Error("checkPhysicalDevice was given a null VkInstance or VkPhysicalDevice");
    VulkanFunctions vk;
    vk.loadLoader(getInstanceProcAddr, "the host's vkGetInstanceProcAddr");
    vk.loadInstance(instance);
    VkPhysicalDeviceProperties props;
    vk.GetPhysicalDeviceProperties(physicalDevice, &props);
    std::uint32_t family = 0;
    const DeviceSupport s = deviceSupport(vk, physicalDevice, family);
    const std::string why = refusalReason(s);
    if (!why.empty())
      throw Error(std::string("device \"") + props.deviceName + "\" cannot run psplat: " + why, Error::Kind::Unsupported);
    if (props.limits.maxPushConstantsSize < deviceRequirements().minPushConstantsSize)
      throw Error(std::string("device \"") + props.deviceName + "\" allows " +
                      std::to_string(props.limits.maxPushConstantsSize) + " bytes of push constants; psplat needs " +
                      std::to_string(deviceRequirements().minPushConstantsSize),
                  Error::Kind::Unsupported);
  });
}

// ---------------------------------------------------------------------------------------------
// Engine

Engine::Engine(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Engine::Engine(Engine&&) noexcept = default;
Engine& Engine::operator=(Engine&&) noexcept = default;
Engine::~Engine() = default;

Result<Engine> Engine::create(const HostDevice& host) {
  return guardResult<Engine>([&] {
    auto impl = std::make_unique<Impl>();
    impl->owned = Context::wrap(host);
    impl->ctx = impl->owned.get();
    return ApiAccess::engine(std::move(impl));
  });
}

Result<Engine> Engine::createHeadless(const HeadlessOptions& options) {
  return guardResult<Engine>([&] {
    ContextOptions contextOptions;
    contextOptions.deviceName = options.deviceName;
    contextOptions.validation = options.validation;
    contextOptions.deviceNameSource = "HeadlessOptions::deviceName";
    auto impl = std::make_unique<Impl>();
    impl->owned = Context::create(contextOptions);
    impl->ctx = impl->owned.get();
    return ApiAccess::engine(std::move(impl));
  });
}

Engine borrowEngine(Context& ctx) {
  auto impl = std::make_unique<Engine::Impl>();
  impl->ctx = &ctx;
  return ApiAccess::engine(std::move(impl));
}

HostDevice Engine::handles() const {
  const Context& ctx = *impl_->ctx;
  HostDevice h;
  h.getInstanceProcAddr = ctx.vk().GetInstanceProcAddr;
  h.instance = ctx.instance();
  h.physicalDevice = ctx.physicalDevice();
  h.device = ctx.device();
  h.queue = ctx.queue();
  h.queueFamily = ctx.queueFamily();
  h.allocator = ctx.allocator();
  h.allocationCallbacks = ctx.allocationCallbacks();
  h.memoryBudgetEnabled = ctx.memoryBudget();
  h.rasterOrderAttachmentsEnabled = ctx.rasterOrderAttachments();
  return h;
}

std::string Engine::deviceName() const { return impl_->ctx->deviceName(); }

bool Engine::deviceLocalIsHostVisible() const {
  // Whether the largest device-local heap can be written by the host (all of it, not a window).
  const VkPhysicalDeviceMemoryProperties& memory = impl_->ctx->memoryProperties();
  VkDeviceSize largestLocal = 0, largestWritable = 0;
  for (std::uint32_t i = 0; i < memory.memoryTypeCount; ++i) {
    const VkMemoryType& type = memory.memoryTypes[i];
    const VkDeviceSize heap = memory.memoryHeaps[type.heapIndex].size;
    const VkMemoryPropertyFlags both = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT | VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT;
    if (type.propertyFlags & VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT) largestLocal = std::max(largestLocal, heap);
    if ((type.propertyFlags & both) == both) largestWritable = std::max(largestWritable, heap);
  }
  return largestLocal > 0 && largestWritable >= largestLocal;
}

MemoryReport Engine::memory() const {
  const Context& ctx = *impl_->ctx;
  MemoryReport report;
  VmaTotalStatistics stats{};
  vmaCalculateStatistics(ctx.allocator(), &stats);
  const VkPhysicalDeviceMemoryProperties& memory = ctx.memoryProperties();
  for (std::uint32_t i = 0; i < memory.memoryTypeCount; ++i) {
    const VkDeviceSize bytes = stats.memoryType[i].statistics.allocationBytes;
    if (memory.memoryTypes[i].propertyFlags & VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT) report.deviceLocalBytes += bytes;
    if (memory.memoryTypes[i].propertyFlags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT) report.hostVisibleBytes += bytes;
  }
  VmaBudget budgets[VK_MAX_MEMORY_HEAPS]{};
  vmaGetHeapBudgets(ctx.allocator(), budgets);
  for (std::uint32_t h = 0; h < memory.memoryHeapCount; ++h) {
    report.budgetBytes += budgets[h].budget;
    report.usageBytes += budgets[h].usage;
  }
  report.budgetFromExtension = ctx.memoryBudget();
  return report;
}

std::vector<std::string> Engine::validationMessages() const { return impl_->ctx->validationMessages(); }

}  // namespace psplat

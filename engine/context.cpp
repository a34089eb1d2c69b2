#include "engine/context.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <new>
#include <string>

#include "engine/vk_check.h"
#include "engine/vma.h"
#include "model/error.h"

namespace psplat {

ContextOptions contextOptionsFromEnvironment() {
  ContextOptions options;
  const char* v = std::getenv("PSPLAT_VALIDATION");
  options.validation = v && std::strcmp(v, "0") != 0 && *v;
  if (const char* device = std::getenv("PSPLAT_DEVICE"); device && *device) {
    options.deviceName = device;
    options.deviceNameSource = "the environment variable PSPLAT_DEVICE";
  }
  if (const char* limit = std::getenv("PSPLAT_DEVICE_MEMORY_LIMIT_MB"); limit && *limit) {
    char* end = nullptr;
    const unsigned long long mb = std::strtoull(limit, &end, 10);
    if (*end || mb == 0 || mb > 1000000000ull || *limit == '-')
      throw Error(std::string("the environment variable PSPLAT_DEVICE_MEMORY_LIMIT_MB is \"") + limit +
                  "\"; it must be a whole number of megabytes (10^6 bytes), 1 to 10^9");
    options.deviceMemoryLimit = mb * 1000000ull;
    options.deviceMemoryLimitSource = "the environment variable PSPLAT_DEVICE_MEMORY_LIMIT_MB";
  }
  return options;
}

std::string refusalReason(const DeviceSupport& s) {
  if (s.apiVersion < VK_API_VERSION_1_3)
    return "it supports Vulkan " + std::to_string(VK_API_VERSION_MAJOR(s.apiVersion)) + "." +
           std::to_string(VK_API_VERSION_MINOR(s.apiVersion)) + ", and psplat needs 1.3";
  std::vector<std::string> missing;
  if (!s.largePoints) missing.push_back("the largePoints feature (point sprites wider than 1 pixel)");
  if (!s.dynamicRendering) missing.push_back("the dynamicRendering feature");
  if (!s.synchronization2) missing.push_back("the synchronization2 feature");
  if (!s.graphicsQueue) missing.push_back("a graphics queue");
  if (missing.empty()) return "";
  std::string sentence = "it lacks ";
  for (std::size_t i = 0; i < missing.size(); ++i)
    sentence += (i == 0 ? "" : i + 1 == missing.size() ? " and " : ", ") + missing[i];
  return sentence;
}

namespace {

bool hasLayer(const VulkanFunctions& vk, const char* name) {
  std::uint32_t count = 0;
  vk.EnumerateInstanceLayerProperties(&count, nullptr);
  std::vector<VkLayerProperties> layers(count);
  vk.EnumerateInstanceLayerProperties(&count, layers.data());
  for (const auto& l : layers)
    if (std::strcmp(l.layerName, name) == 0) return true;
  return false;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

int typeScore(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 4;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 3;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return 1;
    default: return 0;
  }
}

}  // namespace

DeviceSupport deviceSupport(const VulkanFunctions& vk, VkPhysicalDevice device, std::uint32_t& family) {
  DeviceSupport s;
  VkPhysicalDeviceProperties props;
  vk.GetPhysicalDeviceProperties(device, &props);
  s.apiVersion = props.apiVersion;
  if (props.apiVersion >= VK_API_VERSION_1_3) {  // a 1.2 device does not know the 1.3 feature struct
    VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f13};
    vk.GetPhysicalDeviceFeatures2(device, &features);
    s.largePoints = features.features.largePoints;
    s.dynamicRendering = f13.dynamicRendering;
    s.synchronization2 = f13.synchronization2;
  }
  std::uint32_t count = 0;
  vk.GetPhysicalDeviceQueueFamilyProperties(device, &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vk.GetPhysicalDeviceQueueFamilyProperties(device, &count, families.data());
  for (std::uint32_t i = 0; i < count && !s.graphicsQueue; ++i)
    if (families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) {
      family = i;
      s.graphicsQueue = true;
    }
  return s;
}

namespace {

std::string refusal(const VulkanFunctions& vk, VkPhysicalDevice device, std::uint32_t& family) {
  return refusalReason(deviceSupport(vk, device, family));
}

// What `options` asks of a device beyond psplat's needs: its device extensions, and a graphics
// queue that passes presentSupport (which then becomes `family`). "" when it has them.
std::string optionsRefusal(const VulkanFunctions& vk, const ContextOptions& options, VkInstance instance, VkPhysicalDevice device,
                           std::uint32_t& family) {
  std::uint32_t count = 0;
  vk.EnumerateDeviceExtensionProperties(device, nullptr, &count, nullptr);
  std::vector<VkExtensionProperties> available(count);
  vk.EnumerateDeviceExtensionProperties(device, nullptr, &count, available.data());
  std::vector<std::string> missing;
  for (const std::string& name : options.deviceExtensions)
    if (std::none_of(available.begin(), available.end(), [&](const VkExtensionProperties& e) { return name == e.extensionName; }))
      missing.push_back("the " + name + " extension");
  if (options.presentSupport) {
    vk.GetPhysicalDeviceQueueFamilyProperties(device, &count, nullptr);
    std::vector<VkQueueFamilyProperties> families(count);
    vk.GetPhysicalDeviceQueueFamilyProperties(device, &count, families.data());
    bool found = false;
    for (std::uint32_t i = 0; i < count && !found; ++i)
      if ((families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) && options.presentSupport(instance, device, i)) {
        family = i;
        found = true;
      }
    if (!found) missing.push_back("a graphics queue that can present to the window system");
  }
  if (missing.empty()) return "";
  std::string sentence = "it lacks ";
  for (std::size_t i = 0; i < missing.size(); ++i)
    sentence += (i == 0 ? "" : i + 1 == missing.size() ? " and " : ", ") + missing[i];
  return sentence;
}

}  // namespace

VKAPI_ATTR VkBool32 VKAPI_CALL Context::onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT,
                                                  VkDebugUtilsMessageTypeFlagsEXT,
                                                  const VkDebugUtilsMessengerCallbackDataEXT* data, void* self) {
  auto* context = static_cast<Context*>(self);
  std::lock_guard<std::mutex> lock(context->messagesMutex_);
  context->messages_.push_back(data->pMessage ? data->pMessage : "(empty validation message)");
  return VK_FALSE;
}

std::unique_ptr<Context> Context::create(const ContextOptions& options) {
  std::unique_ptr<Context> ctx(new Context);
  ctx->owned_ = true;
  ctx->setDeviceMemoryLimit(options.deviceMemoryLimit, options.deviceMemoryLimitSource);
  VulkanFunctions& vk = ctx->vk_;
  vk.loadLoader(systemGetInstanceProcAddr(), "the system loader libvulkan.so.1");

  std::vector<const char*> layers, extensions;
  if (options.validation) {
    if (!hasLayer(vk, "VK_LAYER_KHRONOS_validation"))
      throw Error("Vulkan validation was asked for, but VK_LAYER_KHRONOS_validation is not installed "
                  "(Debian package vulkan-validationlayers)");
    layers.push_back("VK_LAYER_KHRONOS_validation");
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  }
  for (const std::string& name : options.instanceExtensions) extensions.push_back(name.c_str());
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "psplat";
  app.apiVersion = VK_API_VERSION_1_3;
  VkDebugUtilsMessengerCreateInfoEXT messengerInfo{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  messengerInfo.messageSeverity =
      VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  messengerInfo.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                              VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                              VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  messengerInfo.pfnUserCallback = &Context::onMessage;
  messengerInfo.pUserData = ctx.get();
  VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  info.pNext = options.validation ? &messengerInfo : nullptr;  // also catches create/destroy
  info.pApplicationInfo = &app;
  info.enabledLayerCount = std::uint32_t(layers.size());
  info.ppEnabledLayerNames = layers.data();
  info.enabledExtensionCount = std::uint32_t(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();
  const VkResult created = vk.CreateInstance(&info, nullptr, &ctx->instance_);
  if (created == VK_ERROR_INCOMPATIBLE_DRIVER)
    throw Error("no Vulkan driver is installed (on Debian: apt-get install mesa-vulkan-drivers for lavapipe)");
  if (created == VK_ERROR_EXTENSION_NOT_PRESENT && !options.instanceExtensions.empty()) {
    std::string names;
    for (const std::string& name : options.instanceExtensions) names += (names.empty() ? "" : ", ") + name;
    throw Error("the Vulkan driver lacks an instance extension among those asked for (" + names + ")");
  }
  PSPLAT_VK_CHECK(created);
  vk.loadInstance(ctx->instance_);
  if (options.validation) {
    if (!vk.CreateDebugUtilsMessengerEXT) throw Error("the Vulkan loader returned no vkCreateDebugUtilsMessengerEXT");
    PSPLAT_VK_CHECK(vk.CreateDebugUtilsMessengerEXT(ctx->instance_, &messengerInfo, nullptr, &ctx->messenger_));
  }

  std::uint32_t count = 0;
  PSPLAT_VK_CHECK(vk.EnumeratePhysicalDevices(ctx->instance_, &count, nullptr));
  std::vector<VkPhysicalDevice> devices(count);
  PSPLAT_VK_CHECK(vk.EnumeratePhysicalDevices(ctx->instance_, &count, devices.data()));
  if (devices.empty())
    throw Error("Vulkan found no device (on Debian: apt-get install mesa-vulkan-drivers for lavapipe)");

  std::string refused, available;
  int bestScore = -1;
  for (VkPhysicalDevice device : devices) {
    VkPhysicalDeviceProperties props;
    vk.GetPhysicalDeviceProperties(device, &props);
    const std::string name = props.deviceName;
    available += (available.empty() ? "" : ", ") + ("\"" + name + "\"");
    if (!options.deviceName.empty() && lower(name).find(lower(options.deviceName)) == std::string::npos) continue;
    std::uint32_t family = 0;
    std::string why = refusal(vk, device, family);
    if (why.empty()) why = optionsRefusal(vk, options, ctx->instance_, device, family);
    if (!why.empty()) {
      refused += (refused.empty() ? "" : "; ") + ("\"" + name + "\" was refused: " + why);
      continue;
    }
    if (typeScore(props.deviceType) > bestScore) {
      bestScore = typeScore(props.deviceType);
      ctx->physicalDevice_ = device;
      ctx->queueFamily_ = family;
    }
  }
  if (ctx->physicalDevice_ == VK_NULL_HANDLE) {
    if (!refused.empty()) throw Error("no usable Vulkan device: " + refused, Error::Kind::Unsupported);
    throw Error("no Vulkan device matches " + options.deviceNameSource + " \"" + options.deviceName +
                "\"; available: " + available);
  }
  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queueInfo.queueFamilyIndex = ctx->queueFamily_;
  queueInfo.queueCount = 1;
  queueInfo.pQueuePriorities = &priority;
  VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  f13.dynamicRendering = VK_TRUE;
  f13.synchronization2 = VK_TRUE;
  VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f13};
  features.features.largePoints = VK_TRUE;
  if (options.pipelineStatistics) {
    VkPhysicalDeviceFeatures2 has{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    vk.GetPhysicalDeviceFeatures2(ctx->physicalDevice_, &has);
    ctx->pipelineStatistics_ = has.features.pipelineStatisticsQuery == VK_TRUE;
    features.features.pipelineStatisticsQuery = has.features.pipelineStatisticsQuery;
    features.features.occlusionQueryPrecise = has.features.occlusionQueryPrecise;
    ctx->pipelineStatistics_ = ctx->pipelineStatistics_ && has.features.occlusionQueryPrecise == VK_TRUE;
  }
  VkDeviceCreateInfo deviceInfo{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  deviceInfo.pNext = &features;
  deviceInfo.queueCreateInfoCount = 1;
  deviceInfo.pQueueCreateInfos = &queueInfo;
  std::vector<const char*> deviceExtensions;
  for (const std::string& name : options.deviceExtensions) deviceExtensions.push_back(name.c_str());
  // VK_EXT_rasterization_order_attachment_access's colour feature where the device has it: the
  // raster backend's layers pass reads its attachments in rasterization order (engine/splat_layers.h).
  VkPhysicalDeviceRasterizationOrderAttachmentAccessFeaturesEXT rasterOrder{
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_RASTERIZATION_ORDER_ATTACHMENT_ACCESS_FEATURES_EXT};
  VkPhysicalDeviceFeatures2 hasRasterOrder{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &rasterOrder};
  // VK_EXT_memory_budget where the device has it: VMA then reports the driver's budgets.
  {
    std::uint32_t count = 0;
    vk.EnumerateDeviceExtensionProperties(ctx->physicalDevice_, nullptr, &count, nullptr);
    std::vector<VkExtensionProperties> available(count);
    vk.EnumerateDeviceExtensionProperties(ctx->physicalDevice_, nullptr, &count, available.data());
    for (const auto& e : available)
      if (std::strcmp(e.extensionName, VK_EXT_MEMORY_BUDGET_EXTENSION_NAME) == 0) {
        deviceExtensions.push_back(VK_EXT_MEMORY_BUDGET_EXTENSION_NAME);
        ctx->memoryBudget_ = true;
      } else if (std::strcmp(e.extensionName, VK_EXT_RASTERIZATION_ORDER_ATTACHMENT_ACCESS_EXTENSION_NAME) == 0) {
        rasterOrder.pNext = f13.pNext;
        vk.GetPhysicalDeviceFeatures2(ctx->physicalDevice_, &hasRasterOrder);
        if (rasterOrder.rasterizationOrderColorAttachmentAccess) {
          deviceExtensions.push_back(VK_EXT_RASTERIZATION_ORDER_ATTACHMENT_ACCESS_EXTENSION_NAME);
          rasterOrder.rasterizationOrderDepthAttachmentAccess = VK_FALSE;
          rasterOrder.rasterizationOrderStencilAttachmentAccess = VK_FALSE;
          f13.pNext = &rasterOrder;
          ctx->rasterOrderAttachments_ = true;
        }
      }
  }
  deviceInfo.enabledExtensionCount = std::uint32_t(deviceExtensions.size());
  deviceInfo.ppEnabledExtensionNames = deviceExtensions.data();
  PSPLAT_VK_CHECK(vk.CreateDevice(ctx->physicalDevice_, &deviceInfo, nullptr, &ctx->device_));
  ctx->loadDevice(nullptr);
  return ctx;
}

void Context::loadDevice(VmaAllocator hostAllocator) {
  vk_.loadDevice(device_);
  vk_.GetDeviceQueue(device_, queueFamily_, 0, &queue_);
  VkPhysicalDeviceSubgroupProperties subgroup{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES};
  VkPhysicalDeviceProperties2 properties{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &subgroup};
  vk_.GetPhysicalDeviceProperties2(physicalDevice_, &properties);
  properties_ = properties.properties;
  subgroupSize_ = subgroup.subgroupSize;
  vk_.GetPhysicalDeviceMemoryProperties(physicalDevice_, &memoryProperties_);
  if (hostAllocator) {
    allocator_ = hostAllocator;
    return;
  }
  VmaVulkanFunctions functions{};
  functions.vkGetInstanceProcAddr = vk_.GetInstanceProcAddr;
  functions.vkGetDeviceProcAddr = vk_.GetDeviceProcAddr;
  VmaAllocatorCreateInfo info{};
  info.flags = memoryBudget_ ? VMA_ALLOCATOR_CREATE_EXT_MEMORY_BUDGET_BIT : 0;
  info.physicalDevice = physicalDevice_;
  info.device = device_;
  info.pAllocationCallbacks = allocationCallbacks_;
  info.pVulkanFunctions = &functions;
  info.instance = instance_;
  info.vulkanApiVersion = VK_API_VERSION_1_3;
  PSPLAT_VK_CHECK(vmaCreateAllocator(&info, &allocator_));
  ownsAllocator_ = true;
}

std::unique_ptr<Context> Context::wrap(const HostDevice& host) try {
  if (!host.getInstanceProcAddr)
    throw Error("HostDevice::getInstanceProcAddr is null; pass the host's vkGetInstanceProcAddr (its loader's or "
                "volk's), through which psplat loads every Vulkan function");
  if (host.instance == VK_NULL_HANDLE || host.physicalDevice == VK_NULL_HANDLE || host.device == VK_NULL_HANDLE ||
      host.queue == VK_NULL_HANDLE)
    throw Error(std::string("HostDevice::") +
                (host.instance == VK_NULL_HANDLE         ? "instance"
                 : host.physicalDevice == VK_NULL_HANDLE ? "physicalDevice"
                 : host.device == VK_NULL_HANDLE         ? "device"
                                                         : "queue") +
                " is null; pass the host's own objects");
  std::unique_ptr<Context> ctx(new Context);
  VulkanFunctions& vk = ctx->vk_;
  vk.loadLoader(host.getInstanceProcAddr, "the host's vkGetInstanceProcAddr");
  vk.loadInstance(host.instance);
  std::uint32_t familyCount = 0;
  vk.GetPhysicalDeviceQueueFamilyProperties(host.physicalDevice, &familyCount, nullptr);
  std::vector<VkQueueFamilyProperties> families(familyCount);
  vk.GetPhysicalDeviceQueueFamilyProperties(host.physicalDevice, &familyCount, families.data());
  if (host.queueFamily >= familyCount || !(families[host.queueFamily].queueFlags & VK_QUEUE_GRAPHICS_BIT))
    throw Error("the host's queue family " + std::to_string(host.queueFamily) +
                " has no graphics queue; psplat draws on a graphics queue");
  std::uint32_t family = 0;
  const std::string why = refusal(vk, host.physicalDevice, family);
  if (!why.empty()) throw Error("the host's Vulkan device cannot run psplat: " + why, Error::Kind::Unsupported);
  ctx->instance_ = host.instance;
  ctx->physicalDevice_ = host.physicalDevice;
  ctx->device_ = host.device;
  ctx->queueFamily_ = host.queueFamily;
  ctx->allocationCallbacks_ = host.allocationCallbacks;
  ctx->memoryBudget_ = host.memoryBudgetEnabled;
  ctx->rasterOrderAttachments_ = host.rasterOrderAttachmentsEnabled;
  ctx->loadDevice(host.allocator);
  ctx->queue_ = host.queue;
  return ctx;
} catch (const std::bad_alloc&) {
  throw Error("psplat ran out of host memory in Context::wrap");
}

std::unique_ptr<Context> Context::wrap(VkInstance instance, VkPhysicalDevice physicalDevice, VkDevice device,
                                       VkQueue queue, std::uint32_t queueFamily) {
  HostDevice host;
  host.getInstanceProcAddr = systemGetInstanceProcAddr();
  host.instance = instance;
  host.physicalDevice = physicalDevice;
  host.device = device;
  host.queue = queue;
  host.queueFamily = queueFamily;
  return wrap(host);
}

Context::~Context() {
  if (ownsAllocator_) vmaDestroyAllocator(allocator_);
  if (!owned_) return;
  // psplat's own device (headless programs): nothing of a host's is in flight on it.
  if (device_) {
    vk_.DeviceWaitIdle(device_);
    vk_.DestroyDevice(device_, nullptr);
  }
  if (messenger_ && vk_.DestroyDebugUtilsMessengerEXT) vk_.DestroyDebugUtilsMessengerEXT(instance_, messenger_, nullptr);
  if (instance_) vk_.DestroyInstance(instance_, nullptr);
}

std::vector<std::string> Context::validationMessages() const {
  std::lock_guard<std::mutex> lock(messagesMutex_);
  return messages_;
}

}  // namespace psplat

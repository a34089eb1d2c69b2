#include "engine/vk_dispatch.h"

#include <dlfcn.h>

#include <mutex>
#include <string>

#include "model/error.h"

namespace psplat {
namespace {

[[noreturn]] void missing(const char* name, const std::string& source) {
  throw Error(std::string("the Vulkan loader (") + source + ") returned no vk" + name +
              "; psplat needs Vulkan 1.3 and every core entry point it lists in engine/vk_dispatch.h");
}

}  // namespace

void VulkanFunctions::loadLoader(PFN_vkGetInstanceProcAddr getInstanceProcAddr, const char* source) {
  if (!getInstanceProcAddr) throw Error(std::string("psplat was given a null vkGetInstanceProcAddr (") + source + ")");
  this->source = source;
  GetInstanceProcAddr = getInstanceProcAddr;
#define PSPLAT_VK_LOAD(name)                                                                   \
  name = reinterpret_cast<PFN_vk##name>(GetInstanceProcAddr(VK_NULL_HANDLE, "vk" #name)); \
  if (!name) missing(#name, source);
  PSPLAT_VK_LOADER_FUNCTIONS(PSPLAT_VK_LOAD)
#undef PSPLAT_VK_LOAD
}

void VulkanFunctions::loadInstance(VkInstance instance) {
#define PSPLAT_VK_LOAD(name)                                                             \
  name = reinterpret_cast<PFN_vk##name>(GetInstanceProcAddr(instance, "vk" #name)); \
  if (!name) missing(#name, source);
  PSPLAT_VK_INSTANCE_FUNCTIONS(PSPLAT_VK_LOAD)
#undef PSPLAT_VK_LOAD
#define PSPLAT_VK_LOAD_OPTIONAL(name) name = reinterpret_cast<PFN_vk##name>(GetInstanceProcAddr(instance, "vk" #name));
  PSPLAT_VK_INSTANCE_EXTENSION_FUNCTIONS(PSPLAT_VK_LOAD_OPTIONAL)
#undef PSPLAT_VK_LOAD_OPTIONAL
}

void VulkanFunctions::loadDevice(VkDevice device) {
#define PSPLAT_VK_LOAD(name)                                                         \
  name = reinterpret_cast<PFN_vk##name>(GetDeviceProcAddr(device, "vk" #name)); \
  if (!name) missing(#name, source);
  PSPLAT_VK_DEVICE_FUNCTIONS(PSPLAT_VK_LOAD)
#undef PSPLAT_VK_LOAD
}

PFN_vkGetInstanceProcAddr systemGetInstanceProcAddr() {
  static std::once_flag once;
  static PFN_vkGetInstanceProcAddr found = nullptr;
  std::call_once(once, [] {
    void* library = dlopen("libvulkan.so.1", RTLD_NOW | RTLD_LOCAL);
    if (!library) library = dlopen("libvulkan.so", RTLD_NOW | RTLD_LOCAL);
    if (library) found = reinterpret_cast<PFN_vkGetInstanceProcAddr>(dlsym(library, "vkGetInstanceProcAddr"));
  });
  if (!found)
    throw Error("the Vulkan loader libvulkan.so.1 could not be opened (on Debian: apt-get install libvulkan1 "
                "mesa-vulkan-drivers); a host that loads Vulkan itself passes its vkGetInstanceProcAddr instead");
  return found;
}

}  // namespace psplat

// The host's own VMA implementation, from the header psplat was built with
// (psplat/third_party/vk_mem_alloc.h, installed with the package), calling Vulkan through the
// functions the host hands it (volk's vkGetInstanceProcAddr and vkGetDeviceProcAddr,
// VmaVulkanFunctions in gpu.cpp), never through prototypes. Linking it, the host's program
// leaves psplat's own copy in libpsplat_engine.a out: one VMA in the process, the host's, and
// psplat allocates through the host's VmaAllocator (HostDevice::allocator).
#include <volk.h>

#define VMA_STATIC_VULKAN_FUNCTIONS 0
#define VMA_DYNAMIC_VULKAN_FUNCTIONS 1
#define VMA_IMPLEMENTATION
#include <psplat/third_party/vk_mem_alloc.h>

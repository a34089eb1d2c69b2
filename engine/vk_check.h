// One check for every Vulkan call, on in every build type: a failure throws psplat::Error
// naming the call, its result, the file and the line.
#pragma once

#include <cstdint>
#include <string>

#include <vulkan/vulkan.h>

#include "model/error.h"

namespace psplat {

// The result's name as the Vulkan headers spell it, e.g. "VK_ERROR_OUT_OF_DEVICE_MEMORY".
std::string vkResultName(VkResult result);
[[noreturn]] void vkFail(const char* call, VkResult result, const char* file, int line);

// A test seam for the clean-up after a failure half-way: the n-th PSPLAT_VK_CHECK from now on,
// on this thread, fails with VK_ERROR_OUT_OF_DEVICE_MEMORY without making its call; 0 turns
// this off. vulkanFailureInjected() is the macro's question: is this the check to fail?
void injectVulkanFailure(int n);
bool vulkanFailureInjected();

// The other half of that seam: how many PSPLAT_VK_CHECKs this thread has made, so that a test
// can make each one of a frame's checked calls fail in turn and know it missed none.
inline thread_local std::uint64_t vulkanChecksMade = 0;

}  // namespace psplat

#define PSPLAT_VK_CHECK(call)                                                                    \
  do {                                                                                           \
    ++::psplat::vulkanChecksMade;                                                                \
    const VkResult psplatResult_ =                                                               \
        ::psplat::vulkanFailureInjected() ? VK_ERROR_OUT_OF_DEVICE_MEMORY : (call);              \
    if (psplatResult_ != VK_SUCCESS) ::psplat::vkFail(#call, psplatResult_, __FILE__, __LINE__); \
  } while (0)

#include "engine/vk_check.h"

#include <cctype>

// The names come from vulkan.hpp's generated vk::to_string (camel case, "ErrorOutOfDeviceMemory"),
// so that every result the installed headers know is named; only this file pays for the header.
#include <vulkan/vulkan.hpp>
#include <vulkan/vulkan_to_string.hpp>
#include "model/error.h"

namespace psplat {

std::string vkResultName(VkResult result) {
  const std::string camel = vk::to_string(vk::Result(result));
  if (camel.rfind("invalid", 0) == 0) return "an unknown VkResult";  // vk::to_string's "invalid ( 0x... )"
  // "ErrorOutOfDateKHR" -> "VK_ERROR_OUT_OF_DATE_KHR": a word starts at a capital after a lower-case letter or digit.
  std::string name = "VK";
  for (std::size_t i = 0; i < camel.size(); ++i) {
    const unsigned char c = camel[i];
    if (std::isupper(c) && (i == 0 || !std::isupper(static_cast<unsigned char>(camel[i - 1])))) name += '_';
    name += char(std::toupper(c));
  }
  return name;
}

void vkFail(const char* call, VkResult result, const char* file, int line) {
  throw Error(std::string("Vulkan call ") + call + " failed with " + vkResultName(result) + " (" +
                  std::to_string(int(result)) + ") at " + file + ":" + std::to_string(line),
              Error::Kind::Vulkan, int(result));
}

namespace {
thread_local int failureCountdown = 0;
}  // namespace

void injectVulkanFailure(int n) { failureCountdown = n; }

bool vulkanFailureInjected() { return failureCountdown > 0 && --failureCountdown == 0; }

}  // namespace psplat

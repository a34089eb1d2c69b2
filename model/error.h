// The one exception psplat's libraries throw: every user-facing failure carries one sentence
// that names the file (or API field), the field and the value that is wrong. Its kind and, for
// a failed Vulkan call, the VkResult (as an int: the model knows no Vulkan) become the public
// API's Status (psplat/psplat.h), which throws nothing.
#pragma once

#include <stdexcept>
#include <string>

namespace psplat {

class Error : public std::runtime_error {
 public:
  // DeviceMemory: psplat refused, before allocating, what needs more device memory than the
  // device has (no Vulkan call failed).
  enum class Kind { Invalid, Unsupported, HostMemory, DeviceMemory, Vulkan };
  explicit Error(const std::string& what, Kind kind = Kind::Invalid, int vkResult = 0)
      : std::runtime_error(what), kind_(kind), vkResult_(vkResult) {}
  Kind kind() const { return kind_; }
  int vkResult() const { return vkResult_; }

 private:
  Kind kind_;
  int vkResult_;
};

}  // namespace psplat

// The application's side of the public API's Status: psplat's own programs throw (the CLI
// prints the sentence and exits non-zero), so a failed Status becomes a psplat::Error carrying
// the same sentence.
#pragma once

#include <utility>

#include <psplat/psplat.h>

#include "model/error.h"

namespace psplat {

inline Error::Kind errorKind(const Status& status) {
  switch (status.code()) {
    case StatusCode::Unsupported: return Error::Kind::Unsupported;
    case StatusCode::OutOfHostMemory: return Error::Kind::HostMemory;
    // A failed allocation (its VkResult), or psplat's refusal before any.
    case StatusCode::OutOfDeviceMemory:
      return status.vkResult() == VK_SUCCESS ? Error::Kind::DeviceMemory : Error::Kind::Vulkan;
    case StatusCode::VulkanError: return Error::Kind::Vulkan;
    default: return Error::Kind::Invalid;
  }
}

inline void orThrow(const Status& status) {
  if (!status) throw Error(status.message(), errorKind(status), int(status.vkResult()));
}

template <class T>
T orThrow(Result<T>&& result) {
  orThrow(result.status());
  return std::move(result).value();
}

}  // namespace psplat

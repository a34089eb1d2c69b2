// The window's swapchain: images psplat blits each frame into and presents, re-made when the
// window changes size or the surface says it is out of date.
#pragma once

#include <utility>

#include <cstdint>
#include <optional>
#include <vector>

#include <vulkan/vulkan.h>

#include "engine/context.h"
#include "engine/vk_object.h"

namespace psplat {

// The viewer's own presentation objects, destroyed through the system loader it links (the
// engine's DeviceObject calls through the functions psplat loaded, which have no swapchain).
template <class Handle, auto Destroy>
class ViewerObject {
 public:
  ViewerObject() = default;
  ViewerObject(VkDevice device, Handle handle) : device_(device), handle_(handle) {}
  ViewerObject(ViewerObject&& other) noexcept
      : device_(other.device_), handle_(std::exchange(other.handle_, VK_NULL_HANDLE)) {}
  ViewerObject& operator=(ViewerObject&& other) noexcept {
    if (this != &other) {
      reset();
      device_ = other.device_;
      handle_ = std::exchange(other.handle_, VK_NULL_HANDLE);
    }
    return *this;
  }
  ~ViewerObject() { reset(); }
  Handle get() const { return handle_; }
  explicit operator bool() const { return handle_ != VK_NULL_HANDLE; }
  void reset() {
    if (handle_ != VK_NULL_HANDLE) Destroy(device_, handle_, nullptr);
    handle_ = VK_NULL_HANDLE;
  }

 private:
  VkDevice device_ = VK_NULL_HANDLE;
  Handle handle_ = VK_NULL_HANDLE;
};
using UniqueSemaphore = ViewerObject<VkSemaphore, vkDestroySemaphore>;
using UniqueSwapchain = ViewerObject<VkSwapchainKHR, vkDestroySwapchainKHR>;

class Swapchain {
 public:
  // `surface` must outlive this. `wanted` is the window's framebuffer size, used where the
  // surface leaves the extent to the application.
  Swapchain(Context& ctx, VkSurfaceKHR surface, VkExtent2D wanted);
  ~Swapchain() = default;
  Swapchain(const Swapchain&) = delete;
  Swapchain& operator=(const Swapchain&) = delete;

  // Wait for the device, then make the images again for the window's new size.
  void recreate(VkExtent2D wanted);

  // The index of the next image, `signal` signalled when it may be written; nullopt when the
  // swapchain is out of date (recreate, then acquire again).
  std::optional<std::uint32_t> acquire(VkSemaphore signal);
  // Present image `index` once readyToPresent(index) is signalled; false when the swapchain
  // should be re-made (out of date or suboptimal).
  bool present(std::uint32_t index);

  VkImage image(std::uint32_t index) const { return images_[index]; }
  // Signalled by the frame that draws into image `index`; present waits on it. One a swapchain
  // image, so that no semaphore is re-signalled before its present has consumed it.
  VkSemaphore readyToPresent(std::uint32_t index) const { return ready_[index].get(); }
  VkExtent2D extent() const { return extent_; }
  VkFormat format() const { return format_; }
  VkPresentModeKHR presentMode() const { return presentMode_; }

 private:
  void create(VkExtent2D wanted);
  Context& ctx_;
  VkSurfaceKHR surface_;
  UniqueSwapchain swapchain_;
  std::vector<VkImage> images_;  // owned by the swapchain
  std::vector<UniqueSemaphore> ready_;
  VkExtent2D extent_{0, 0};
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  VkPresentModeKHR presentMode_ = VK_PRESENT_MODE_FIFO_KHR;
};

const char* toString(VkPresentModeKHR mode);

}  // namespace psplat

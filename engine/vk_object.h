// An owning handle of one object a VkDevice made: the holder destroys it, through the function
// psplat loaded (vk_dispatch.h) and with the host's allocation callbacks, when it goes, so that
// a constructor that throws half-way destroys what it had already made.
//
// A small holder rather than vulkan.hpp's vk::UniqueHandle or vk::raii: those need the C++
// handle types (and vulkan.hpp, a large header, in every file that holds one) throughout an
// engine whose interface to hosts is the C API, and vk::raii also wants its own dispatcher.
#pragma once

#include <utility>

#include <vulkan/vulkan.h>

#include "engine/vk_dispatch.h"

namespace psplat {

// A device, the functions to call on it and the host's allocation callbacks (Context converts).
struct DeviceRef {
  VkDevice device = VK_NULL_HANDLE;
  const VulkanFunctions* vk = nullptr;
  const VkAllocationCallbacks* allocator = nullptr;
};

template <class Handle, auto Destroy>  // Destroy: &VulkanFunctions::DestroyX
class DeviceObject {
 public:
  DeviceObject() = default;
  DeviceObject(const DeviceRef& device, Handle handle) : device_(device), handle_(handle) {}
  DeviceObject(DeviceObject&& other) noexcept
      : device_(other.device_), handle_(std::exchange(other.handle_, VK_NULL_HANDLE)) {}
  DeviceObject& operator=(DeviceObject&& other) noexcept {
    if (this != &other) {
      reset();
      device_ = other.device_;
      handle_ = std::exchange(other.handle_, VK_NULL_HANDLE);
    }
    return *this;
  }
  DeviceObject(const DeviceObject&) = delete;
  DeviceObject& operator=(const DeviceObject&) = delete;
  ~DeviceObject() { reset(); }

  Handle get() const { return handle_; }
  explicit operator bool() const { return handle_ != VK_NULL_HANDLE; }
  void reset() {
    if (handle_ != VK_NULL_HANDLE) (device_.vk->*Destroy)(device_.device, handle_, device_.allocator);
    handle_ = VK_NULL_HANDLE;
  }

 private:
  DeviceRef device_;
  Handle handle_ = VK_NULL_HANDLE;
};

using UniqueImageView = DeviceObject<VkImageView, &VulkanFunctions::DestroyImageView>;
using UniqueBufferView = DeviceObject<VkBufferView, &VulkanFunctions::DestroyBufferView>;
using UniqueShaderModule = DeviceObject<VkShaderModule, &VulkanFunctions::DestroyShaderModule>;
using UniquePipeline = DeviceObject<VkPipeline, &VulkanFunctions::DestroyPipeline>;
using UniquePipelineLayout = DeviceObject<VkPipelineLayout, &VulkanFunctions::DestroyPipelineLayout>;
using UniqueDescriptorSetLayout = DeviceObject<VkDescriptorSetLayout, &VulkanFunctions::DestroyDescriptorSetLayout>;
using UniqueDescriptorPool = DeviceObject<VkDescriptorPool, &VulkanFunctions::DestroyDescriptorPool>;  // frees its sets
using UniqueCommandPool = DeviceObject<VkCommandPool, &VulkanFunctions::DestroyCommandPool>;  // frees its buffers
using UniqueRenderPass = DeviceObject<VkRenderPass, &VulkanFunctions::DestroyRenderPass>;
using UniqueFramebuffer = DeviceObject<VkFramebuffer, &VulkanFunctions::DestroyFramebuffer>;
using UniqueFence = DeviceObject<VkFence, &VulkanFunctions::DestroyFence>;

}  // namespace psplat

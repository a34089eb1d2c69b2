#include "app/viewer/swapchain.h"

#include <algorithm>
#include <cstdio>

#include "engine/vk_check.h"
#include "model/error.h"

namespace psplat {

const char* toString(VkPresentModeKHR mode) {
  switch (mode) {
    case VK_PRESENT_MODE_IMMEDIATE_KHR: return "immediate";
    case VK_PRESENT_MODE_MAILBOX_KHR: return "mailbox";
    case VK_PRESENT_MODE_FIFO_KHR: return "fifo";
    case VK_PRESENT_MODE_FIFO_RELAXED_KHR: return "fifo-relaxed";
    default: return "other";
  }
}

Swapchain::Swapchain(Context& ctx, VkSurfaceKHR surface, VkExtent2D wanted) : ctx_(ctx), surface_(surface) {
  create(wanted);
}

void Swapchain::recreate(VkExtent2D wanted) {
  PSPLAT_VK_CHECK(vkDeviceWaitIdle(ctx_.device()));
  create(wanted);
}

void Swapchain::create(VkExtent2D wanted) {
  const VkPhysicalDevice gpu = ctx_.physicalDevice();
  VkBool32 supported = VK_FALSE;
  PSPLAT_VK_CHECK(vkGetPhysicalDeviceSurfaceSupportKHR(gpu, ctx_.queueFamily(), surface_, &supported));
  if (!supported) throw Error("the device's graphics queue cannot present to this window's surface");
  VkSurfaceCapabilitiesKHR caps;
  PSPLAT_VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(gpu, surface_, &caps));
  if (!(caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_DST_BIT))
    throw Error("the window's surface does not let its images be written by a copy, which the viewer needs");

  if (format_ == VK_FORMAT_UNDEFINED) {
    std::uint32_t count = 0;
    PSPLAT_VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(gpu, surface_, &count, nullptr));
    std::vector<VkSurfaceFormatKHR> formats(count);
    PSPLAT_VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(gpu, surface_, &count, formats.data()));
    // 8-bit UNORM: the numbers shown are the linear values times 255, as psplat's PNGs hold them.
    for (VkFormat f : {VK_FORMAT_B8G8R8A8_UNORM, VK_FORMAT_R8G8B8A8_UNORM})
      for (const auto& s : formats)
        if (s.format == f && format_ == VK_FORMAT_UNDEFINED) format_ = f;
    if (format_ == VK_FORMAT_UNDEFINED)
      throw Error("the window's surface offers no 8-bit UNORM format (B8G8R8A8 or R8G8B8A8) to show psplat's "
                  "linear values in");
    VkFormatProperties props;
    vkGetPhysicalDeviceFormatProperties(gpu, format_, &props);
    if (!(props.optimalTilingFeatures & VK_FORMAT_FEATURE_BLIT_DST_BIT))
      throw Error("the device cannot blit into the window's image format");

    PSPLAT_VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(gpu, surface_, &count, nullptr));
    std::vector<VkPresentModeKHR> modes(count);
    PSPLAT_VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(gpu, surface_, &count, modes.data()));
    // Mailbox shows the newest frame without tearing and without waiting for vertical blank
    // (the fps the title shows are the renderer's); FIFO is always there.
    presentMode_ = std::find(modes.begin(), modes.end(), VK_PRESENT_MODE_MAILBOX_KHR) != modes.end()
                       ? VK_PRESENT_MODE_MAILBOX_KHR
                       : VK_PRESENT_MODE_FIFO_KHR;
  }

  extent_ = caps.currentExtent;
  if (extent_.width == 0xFFFFFFFFu) {
    extent_.width = std::clamp(wanted.width, caps.minImageExtent.width, caps.maxImageExtent.width);
    extent_.height = std::clamp(wanted.height, caps.minImageExtent.height, caps.maxImageExtent.height);
  }
  std::uint32_t imageCount = caps.minImageCount + 1;
  if (caps.maxImageCount > 0) imageCount = std::min(imageCount, caps.maxImageCount);

  VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
  info.surface = surface_;
  info.minImageCount = imageCount;
  info.imageFormat = format_;
  info.imageColorSpace = VK_COLOR_SPACE_SRGB_NONLINEAR_KHR;
  info.imageExtent = extent_;
  info.imageArrayLayers = 1;
  info.imageUsage = VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.preTransform = caps.currentTransform;
  // Premultiplied colour over transparent black is the colour over black: alpha is not shown.
  info.compositeAlpha = (caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR)
                            ? VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR
                            : VkCompositeAlphaFlagBitsKHR(caps.supportedCompositeAlpha & -caps.supportedCompositeAlpha);
  info.presentMode = presentMode_;
  info.clipped = VK_TRUE;
  info.oldSwapchain = swapchain_.get();
  VkSwapchainKHR swapchain = VK_NULL_HANDLE;
  PSPLAT_VK_CHECK(vkCreateSwapchainKHR(ctx_.device(), &info, nullptr, &swapchain));
  swapchain_ = UniqueSwapchain(ctx_.device(), swapchain);  // destroys the old one, now retired

  std::uint32_t count = 0;
  PSPLAT_VK_CHECK(vkGetSwapchainImagesKHR(ctx_.device(), swapchain, &count, nullptr));
  images_.resize(count);
  PSPLAT_VK_CHECK(vkGetSwapchainImagesKHR(ctx_.device(), swapchain, &count, images_.data()));
  ready_.clear();
  for (std::uint32_t i = 0; i < count; ++i) {
    VkSemaphoreCreateInfo semaphoreInfo{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    VkSemaphore semaphore = VK_NULL_HANDLE;
    PSPLAT_VK_CHECK(vkCreateSemaphore(ctx_.device(), &semaphoreInfo, nullptr, &semaphore));
    ready_.emplace_back(ctx_.device(), semaphore);
  }
}

std::optional<std::uint32_t> Swapchain::acquire(VkSemaphore signal) {
  std::uint32_t index = 0;
  const VkResult result =
      vkAcquireNextImageKHR(ctx_.device(), swapchain_.get(), UINT64_MAX, signal, VK_NULL_HANDLE, &index);
  if (result == VK_ERROR_OUT_OF_DATE_KHR) return std::nullopt;
  if (result != VK_SUBOPTIMAL_KHR) PSPLAT_VK_CHECK(result);  // suboptimal: still acquired; present says re-make
  return index;
}

bool Swapchain::present(std::uint32_t index) {
  VkPresentInfoKHR info{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
  const VkSemaphore wait = ready_[index].get();
  const VkSwapchainKHR swapchain = swapchain_.get();
  info.waitSemaphoreCount = 1;
  info.pWaitSemaphores = &wait;
  info.swapchainCount = 1;
  info.pSwapchains = &swapchain;
  info.pImageIndices = &index;
  const VkResult result = vkQueuePresentKHR(ctx_.queue(), &info);
  if (result == VK_ERROR_OUT_OF_DATE_KHR || result == VK_SUBOPTIMAL_KHR) return false;
  PSPLAT_VK_CHECK(result);
  return true;
}

}  // namespace psplat

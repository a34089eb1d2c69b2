// Shared set-up for render tests: one Vulkan context with the Khronos validation layer on for
// the whole test program, and a check after every test that the layer said nothing.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "engine/context.h"
#include "app/render.h"
#include "engine/vk_check.h"
#include "core/footprint.h"
#include "core/primitive.h"

namespace psplat::test {

inline Context& sharedContext() {
  static std::unique_ptr<Context> ctx = [] {
    ContextOptions options = contextOptionsFromEnvironment();  // PSPLAT_DEVICE: the device ctest pins
    options.validation = true;
    return Context::create(options);
  }();
  return *ctx;
}

class RenderTest : public ::testing::Test {
 protected:
  void TearDown() override {
    const auto messages = sharedContext().validationMessages();
    EXPECT_TRUE(messages.empty()) << messages.size() << " validation message(s); the first: "
                                  << (messages.empty() ? "" : messages.front());
  }
  RenderResult render(const Scene& scene, const RenderOptions& options) {
    return renderScene(sharedContext(), scene, options);
  }

 public:
  ImageData renderImage(const Scene& scene, const RenderOptions& options) { return render(scene, options).image; }
};

// A host's own VkDevice, made and destroyed with the raw API on the shared context's instance
// (validation on) and physical device, with the features psplat needs. Destroying it while any
// object made on it is still alive is a validation error, which RenderTest's check reports.
class HostDevice {
 public:
  HostDevice() {
    Context& shared = sharedContext();
    physicalDevice_ = shared.physicalDevice();
    family_ = shared.queueFamily();
    const float priority = 1.0f;
    VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queueInfo.queueFamilyIndex = family_;
    queueInfo.queueCount = 1;
    queueInfo.pQueuePriorities = &priority;
    VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    f13.dynamicRendering = VK_TRUE;
    f13.synchronization2 = VK_TRUE;
    VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f13};
    features.features.largePoints = VK_TRUE;
    VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    info.pNext = &features;
    info.queueCreateInfoCount = 1;
    info.pQueueCreateInfos = &queueInfo;
    PSPLAT_VK_CHECK(vkCreateDevice(physicalDevice_, &info, nullptr, &device_));
    vkGetDeviceQueue(device_, family_, 0, &queue_);
  }
  ~HostDevice() { destroy(); }
  HostDevice(const HostDevice&) = delete;
  HostDevice& operator=(const HostDevice&) = delete;

  std::unique_ptr<Context> wrap() const {
    return Context::wrap(sharedContext().instance(), physicalDevice_, device_, queue_, family_);
  }
  // The host destroys its device itself; validation reports every object left on it.
  void destroy() {
    if (device_ != VK_NULL_HANDLE) vkDestroyDevice(device_, nullptr);
    device_ = VK_NULL_HANDLE;
  }
  VkDevice device() const { return device_; }
  VkQueue queue() const { return queue_; }
  std::uint32_t queueFamily() const { return family_; }

 private:
  VkPhysicalDevice physicalDevice_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  std::uint32_t family_ = 0;
};

// A camera at the origin looking down +z with a 90-degree field of view: the focal length is
// half the image height, so k = (height / 2) * spacing.
inline Scene axisScene(std::uint32_t width, std::uint32_t height) {
  Scene scene;
  scene.name = "test";
  scene.camera.eye = {0, 0, 0};
  scene.camera.target = {0, 0, 1};
  scene.camera.up = {0, -1, 0};  // image +y is world +y
  scene.camera.fovYDeg = 90.0;
  scene.camera.nearDepth = 0.01;
  scene.image = {width, height};
  scene.spacing = 1.0;
  return scene;
}

// 100,000 splats well under a pixel, one behind the other on pixel (8, 8)'s centre of a 16x16
// axisScene, alpha 1e-4 each: one list longer than PSPLAT_LIST_WINDOW, so several tile passes.
inline Scene hundredThousandOnOnePixel() {
  Scene scene = axisScene(16, 16);
  scene.aa = AAMode::None;
  scene.kernel.radius = 0.02;  // well under a pixel: each draws one fragment
  for (int i = 0; i < 100000; ++i) {
    Splat s;
    const double z = 10.0 + 1e-4 * i;
    s.position = {0.5 * z / 8.0, 0.5 * z / 8.0, z};  // on pixel (8, 8)'s centre (focal 8 px)
    s.radius = 0.02f;
    s.alpha = 1e-4f;
    scene.splats.push_back(s);
  }
  return scene;
}

// The largest difference between two images' channels (their sizes must agree).
inline double maxAbsDifference(const ImageData& a, const ImageData& b) {
  EXPECT_EQ(a.rgba.size(), b.rgba.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < std::min(a.rgba.size(), b.rgba.size()); ++i)
    worst = std::max(worst, std::abs(double(a.rgba[i]) - double(b.rgba[i])));
  return worst;
}

// Sum of one channel over the image.
inline double channelSum(const ImageData& image, int channel) {
  double sum = 0.0;
  for (std::size_t i = channel; i < image.rgba.size(); i += 4) sum += image.rgba[i];
  return sum;
}

inline float pixel(const ImageData& image, std::uint32_t x, std::uint32_t y, int channel) {
  return image.rgba[(std::size_t(y) * image.width + x) * 4 + channel];
}

}  // namespace psplat::test

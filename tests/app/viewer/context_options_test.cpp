// The ContextOptions a presenting program adds (the viewer's): extensions it needs, and a
// queue that can present. A device lacking them is refused with a sentence saying what it
// lacks, as psplat's own needs are; one that has them gets them enabled.
#include <gtest/gtest.h>

#include "engine/context.h"
#include <psplat/scene.h>  // psplat::Error
#include "model/error.h"

namespace psplat {
namespace {

std::string errorOf(const ContextOptions& options) {
  try {
    Context::create(options);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ContextOptions, RefusesADeviceWithoutTheDeviceExtensionsAskedFor) {
  ContextOptions options = contextOptionsFromEnvironment();  // PSPLAT_DEVICE: the device ctest pins
  options.deviceExtensions = {"VK_PSPLAT_no_such_extension"};
  const std::string message = errorOf(options);
  EXPECT_EQ(message.rfind("no usable Vulkan device: ", 0), 0u) << message;
  EXPECT_NE(message.find("was refused: it lacks the VK_PSPLAT_no_such_extension extension"), std::string::npos) << message;
}

TEST(ContextOptions, RefusesADeviceWhoseQueuesCannotPresent) {
  ContextOptions options = contextOptionsFromEnvironment();  // PSPLAT_DEVICE: the device ctest pins
  options.presentSupport = [](VkInstance, VkPhysicalDevice, std::uint32_t) { return false; };
  const std::string message = errorOf(options);
  EXPECT_NE(message.find("it lacks a graphics queue that can present to the window system"), std::string::npos)
      << message;
}

TEST(ContextOptions, NamesInstanceExtensionsTheDriverLacks) {
  ContextOptions options = contextOptionsFromEnvironment();  // PSPLAT_DEVICE: the device ctest pins
  options.instanceExtensions = {"VK_PSPLAT_no_such_instance_extension"};
  EXPECT_EQ(errorOf(options),
            "the Vulkan driver lacks an instance extension among those asked for (VK_PSPLAT_no_such_instance_extension)");
}

TEST(ContextOptions, ChoosesTheFamilyThatPassesAndEnablesTheExtensions) {
  ContextOptions options = contextOptionsFromEnvironment();  // PSPLAT_DEVICE: the device ctest pins
  options.validation = true;
  std::uint32_t asked = 0;
  options.presentSupport = [&](VkInstance instance, VkPhysicalDevice, std::uint32_t) {
    ++asked;
    return instance != VK_NULL_HANDLE;
  };
  options.instanceExtensions = {VK_KHR_SURFACE_EXTENSION_NAME};   // which VK_KHR_swapchain needs
  options.deviceExtensions = {VK_KHR_SWAPCHAIN_EXTENSION_NAME};  // lavapipe and GPUs have it
  const auto ctx = Context::create(options);
  EXPECT_GT(asked, 0u);
  // An enabled extension's device function resolves; one not enabled would give null.
  EXPECT_NE(vkGetDeviceProcAddr(ctx->device(), "vkCreateSwapchainKHR"), nullptr);
  EXPECT_TRUE(ctx->validationMessages().empty()) << ctx->validationMessages().front();
}

}  // namespace
}  // namespace psplat

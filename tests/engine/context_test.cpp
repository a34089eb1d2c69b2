// What psplat says about devices and Vulkan failures: a refused device's every missing
// feature in one sentence, and results named as the Vulkan headers name them.
#include <gtest/gtest.h>

#include "engine/context.h"
#include "engine/vk_check.h"

namespace psplat {
namespace {

TEST(DeviceRefusal, NamesEveryMissingFeatureInOneSentence) {
  DeviceSupport none;
  none.apiVersion = VK_API_VERSION_1_3;
  EXPECT_EQ(refusalReason(none),
            "it lacks the largePoints feature (point sprites wider than 1 pixel), the dynamicRendering feature, "
            "the synchronization2 feature and a graphics queue");
  DeviceSupport two = none;
  two.largePoints = two.graphicsQueue = true;
  EXPECT_EQ(refusalReason(two), "it lacks the dynamicRendering feature and the synchronization2 feature");
  DeviceSupport one = two;
  one.dynamicRendering = true;
  EXPECT_EQ(refusalReason(one), "it lacks the synchronization2 feature");
  DeviceSupport all = one;
  all.synchronization2 = true;
  EXPECT_EQ(refusalReason(all), "");
  all.apiVersion = VK_API_VERSION_1_2;
  EXPECT_EQ(refusalReason(all), "it supports Vulkan 1.2, and psplat needs 1.3");
}

TEST(VkCheck, NamesResultsAsTheVulkanHeadersDo) {
  EXPECT_EQ(vkResultName(VK_SUCCESS), "VK_SUCCESS");
  EXPECT_EQ(vkResultName(VK_ERROR_OUT_OF_DEVICE_MEMORY), "VK_ERROR_OUT_OF_DEVICE_MEMORY");
  EXPECT_EQ(vkResultName(VK_ERROR_OUT_OF_DATE_KHR), "VK_ERROR_OUT_OF_DATE_KHR");        // an extension's suffix
  EXPECT_EQ(vkResultName(VK_PIPELINE_COMPILE_REQUIRED), "VK_PIPELINE_COMPILE_REQUIRED");  // not in the old table
  EXPECT_EQ(vkResultName(VK_ERROR_COMPRESSION_EXHAUSTED_EXT), "VK_ERROR_COMPRESSION_EXHAUSTED_EXT");
  EXPECT_EQ(vkResultName(VkResult(-123456)), "an unknown VkResult");
  try {
    vkFail("vkCreateBuffer(...)", VK_ERROR_OUT_OF_HOST_MEMORY, "f.cpp", 7);
    FAIL() << "vkFail returned";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "Vulkan call vkCreateBuffer(...) failed with VK_ERROR_OUT_OF_HOST_MEMORY (-1) at f.cpp:7");
  }
}

}  // namespace
}  // namespace psplat

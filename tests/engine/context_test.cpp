// What psplat says about Vulkan failures: results named as the Vulkan headers name them.
#include <gtest/gtest.h>

#include "engine/vk_check.h"

namespace psplat {
namespace {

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

// What psplat says about devices and Vulkan failures: a refused device's every missing
// feature in one sentence, results named as the Vulkan headers name them, the device the
// environment (PSPLAT_DEVICE) asks for, and which device the lavapipe-only checks run on.
#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>
#include <string>

#include "engine/context.h"
#include "engine/vk_check.h"
#include "tests/common/lavapipe.h"
#include "model/error.h"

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

// PSPLAT_DEVICE set to `value` (unset for nullopt) for one scope, restored after it.
class ScopedDeviceVariable {
 public:
  explicit ScopedDeviceVariable(const std::optional<std::string>& value) {
    if (const char* old = std::getenv("PSPLAT_DEVICE")) old_ = old;
    if (value)
      setenv("PSPLAT_DEVICE", value->c_str(), 1);
    else
      unsetenv("PSPLAT_DEVICE");
  }
  ~ScopedDeviceVariable() {
    if (old_)
      setenv("PSPLAT_DEVICE", old_->c_str(), 1);
    else
      unsetenv("PSPLAT_DEVICE");
  }

 private:
  std::optional<std::string> old_;
};

TEST(DeviceFromEnvironment, ANameNoDeviceHasIsRefusedNamingTheVariableAndEveryDevice) {
  const std::string seen = Context::create(ContextOptions{})->deviceName();  // a device Vulkan has
  ScopedDeviceVariable variable(std::string("no-such-device-anywhere"));
  const ContextOptions options = contextOptionsFromEnvironment();
  EXPECT_EQ(options.deviceName, "no-such-device-anywhere");
  try {
    Context::create(options);
    FAIL() << "a device name no device has was accepted";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("no Vulkan device matches the environment variable PSPLAT_DEVICE "
                           "\"no-such-device-anywhere\"; available: "),
              std::string::npos)
        << message;
    EXPECT_NE(message.find("\"" + seen + "\""), std::string::npos) << message;
    EXPECT_EQ(message.find("--"), std::string::npos) << "a library message names no flag: " << message;
  }
}

TEST(DeviceFromEnvironment, TheLibrarysOwnRefusalNamesTheApiField) {
  ContextOptions options;
  options.deviceName = "no-such-device-anywhere";
  try {
    Context::create(options);
    FAIL() << "a device name no device has was accepted";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("no Vulkan device matches ContextOptions::deviceName \"no-such-device-anywhere\""),
              std::string::npos)
        << message;
    EXPECT_EQ(message.find("--"), std::string::npos) << message;
  }
}

TEST(DeviceFromEnvironment, UnsetOrEmptyLeavesTheChoiceToPsplatAndANamePicksByIt) {
  {
    ScopedDeviceVariable variable(std::nullopt);
    EXPECT_EQ(contextOptionsFromEnvironment().deviceName, "");
  }
  {
    ScopedDeviceVariable variable(std::string(""));
    EXPECT_EQ(contextOptionsFromEnvironment().deviceName, "");
  }
  // The device psplat picks by itself, asked for by part of its name in capitals.
  const std::string best = Context::create(ContextOptions{})->deviceName();
  std::string part = best.substr(0, 4);
  for (char& c : part) c = char(std::toupper(static_cast<unsigned char>(c)));
  ScopedDeviceVariable variable(part);
  const ContextOptions options = contextOptionsFromEnvironment();
  EXPECT_EQ(options.deviceName, part);
  EXPECT_EQ(options.deviceNameSource, "the environment variable PSPLAT_DEVICE");
  EXPECT_NE(Context::create(options)->deviceName().find(best.substr(0, 4)), std::string::npos);
}

TEST(LavapipeOnlyChecks, RunOnLavapipeAndSkipWithASentenceElsewhere) {
  EXPECT_TRUE(test::isLavapipe("llvmpipe (LLVM 15.0.6, 256 bits)"));
  EXPECT_FALSE(test::isLavapipe("NVIDIA H100 80GB HBM3"));
  EXPECT_FALSE(test::isLavapipe("AMD Radeon Pro W7900 (RADV NAVI31)"));
  EXPECT_EQ(test::lavapipeOnlyReason("llvmpipe (LLVM 15.0.6, 256 bits)"), "");
  const std::string reason = test::lavapipeOnlyReason("NVIDIA H100 80GB HBM3");
  EXPECT_NE(reason.find("holds only on lavapipe"), std::string::npos) << reason;
  EXPECT_NE(reason.find("\"NVIDIA H100 80GB HBM3\""), std::string::npos) << reason;
  EXPECT_NE(reason.find("PSPLAT_DEVICE=llvmpipe"), std::string::npos) << reason;
  // Under ctest the selected device is the one PSPLAT_DEVICE names, lavapipe unless the build
  // was configured with another PSPLAT_TEST_DEVICE.
  const char* pinned = std::getenv("PSPLAT_DEVICE");
  if (pinned && test::isLavapipe(pinned)) {
    EXPECT_TRUE(test::isLavapipe(test::selectedDeviceName()));
  }
  EXPECT_EQ(test::lavapipeOnlyReason(test::selectedDeviceName()).empty(), test::isLavapipe(test::selectedDeviceName()));
}

}  // namespace
}  // namespace psplat

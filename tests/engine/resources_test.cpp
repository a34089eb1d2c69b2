// What psplat says when a device lacks the memory a buffer needs (the properties in
// hexadecimal and by name, the device and the buffer's purpose) or a colour format.
#include <gtest/gtest.h>

#include <string>

#include "engine/context.h"
#include "engine/resources.h"
#include "engine/vk_check.h"
#include "model/error.h"

namespace psplat {
namespace {

TEST(BufferMemory, AFailedAllocationNamesTheBufferItsSizeAndTheVulkanResult) {
  const auto ctx = Context::create(contextOptionsFromEnvironment());
  injectVulkanFailure(1);  // the allocation's check
  try {
    createBuffer(*ctx, 4096, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::Upload, "test buffer");
    FAIL() << "the injected failure made no Error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("could not allocate 4096 bytes for the test buffer on device \"" + ctx->deviceName() + "\""),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("VK_ERROR_OUT_OF_DEVICE_MEMORY"), std::string::npos) << what;
    EXPECT_EQ(e.kind(), Error::Kind::Vulkan);
  }
  injectVulkanFailure(0);
}

// Where each use's memory lands: on lavapipe all memory is the host's and device-local, so an
// upload buffer is written in place, while forceStaging's goes through a staging copy.
TEST(BufferMemory, EachUseGetsMemoryItsAccessNeeds) {
  const auto ctx = Context::create(contextOptionsFromEnvironment());
  const Buffer device = createBuffer(*ctx, 256, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::DeviceOnly, "device");
  EXPECT_TRUE(device.deviceLocal());
  for (MemoryUse use : {MemoryUse::HostWrite, MemoryUse::Staging, MemoryUse::Readback}) {
    const Buffer mapped = createBuffer(*ctx, 256, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, use, "mapped");
    EXPECT_NE(mapped.mapped, nullptr) << int(use);
    EXPECT_TRUE(mapped.memoryFlags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT) << int(use);
  }
  UploadBuffer direct = createUploadBuffer(*ctx, 256, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "direct");
  UploadBuffer staged = createUploadBuffer(*ctx, 256, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "staged", true);
  if (ctx->deviceName().find("llvmpipe") != std::string::npos) {
    EXPECT_NE(direct.device.mapped, nullptr);
    EXPECT_FALSE(direct.staging.buffer);
  }
  EXPECT_EQ(staged.device.mapped, nullptr);
  ASSERT_NE(staged.staging.mapped, nullptr);
  EXPECT_EQ(staged.target(), staged.staging.mapped);
  staged.wrote(0, 16);
  EXPECT_TRUE(staged.pending);  // the copy is due at the next recorded upload
  direct.wrote(0, 16);
  EXPECT_FALSE(direct.pending);
}

// A library message names what a host set, never a flag of the psplat program (which words
// this one as --format).
TEST(ColorTarget, AFormatTheDeviceCannotBlendIntoIsRefusedNamingTheFormatAndNoFlag) {
  const auto ctx = Context::create(contextOptionsFromEnvironment());
  try {
    createColorTarget(*ctx, VK_FORMAT_R32G32B32A32_SINT, {4, 4});  // integer: no blending anywhere
    FAIL() << "an integer colour target was accepted";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("cannot blend into or read back VkFormat 108 (R32G32B32A32Sint) as a colour target; "
                           "choose another target format"),
              std::string::npos)
        << message;
    EXPECT_EQ(message.find("--"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace psplat

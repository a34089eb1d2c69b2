// What psplat says when a device lacks the memory a buffer needs (the properties in
// hexadecimal and by name, the device and the buffer's purpose) or a colour format.
#include <gtest/gtest.h>

#include <string>

#include "engine/context.h"
#include "engine/resources.h"
#include "model/error.h"

namespace psplat {
namespace {

TEST(MemoryTypeRefusal, PrintsThePropertiesInHexadecimalAndByName) {
  EXPECT_EQ(memoryTypeRefusal("llvmpipe", VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT,
                              "splat buffer"),
            "device \"llvmpipe\" has no memory type with properties 0x6 ({ HostVisible | HostCoherent }) for the "
            "splat buffer");
  const std::string protectedLocal = memoryTypeRefusal(
      "GPU", VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT | VK_MEMORY_PROPERTY_PROTECTED_BIT, "colour target");
  EXPECT_NE(protectedLocal.find("properties 0x21 ({ DeviceLocal | Protected })"), std::string::npos) << protectedLocal;
}

TEST(MemoryTypeRefusal, ABufferNoMemoryTypeCanHoldIsRefusedWithThatSentence) {
  const auto ctx = Context::create(contextOptionsFromEnvironment());
  // Bit 31 is no memory property a device has.
  const VkMemoryPropertyFlags impossible = 0x80000000u | VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT;
  try {
    createBuffer(*ctx, 64, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, impossible, "test buffer");
    FAIL() << "a buffer with impossible memory properties was made";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), memoryTypeRefusal(ctx->deviceName(), impossible, "test buffer"));
    EXPECT_NE(std::string(e.what()).find("properties 0x80000002 ("), std::string::npos) << e.what();
  }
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

// The device-name parser behind the lavapipe vector-width workaround (engine/device_workarounds.h):
// splat.vert's kLaneBits is this number, so a wrong parse either drops the workaround (a crash
// at 128 bits after a 256-bit run, docs/lavapipe.md#vector-widths) or specialises the shader on
// a device that does not need it.
#include <gtest/gtest.h>

#include "engine/device_workarounds.h"

namespace psplat {
namespace {

TEST(LlvmpipeVectorBits, ReadsTheWidthLavapipeNamesItsDeviceWith) {
  EXPECT_EQ(llvmpipeVectorBits("llvmpipe (LLVM 15.0.6, 128 bits)"), 128u);
  EXPECT_EQ(llvmpipeVectorBits("llvmpipe (LLVM 15.0.6, 256 bits)"), 256u);
  EXPECT_EQ(llvmpipeVectorBits("llvmpipe (LLVM 17.0.6, 256 bits)"), 256u);
  EXPECT_EQ(llvmpipeVectorBits("llvmpipe (LLVM 19.1.7, 512 bits)"), 512u);
}

TEST(LlvmpipeVectorBits, IsZeroOnEveryOtherDevice) {
  for (const char* name : {"NVIDIA GeForce RTX 4090", "AMD Radeon RX 7900 XTX (RADV NAVI31)",
                           "Intel(R) UHD Graphics 630 (CFL GT2)", "SwiftShader Device (Subzero)",
                           "Microsoft Direct3D12 (NVIDIA GeForce GTX 1080)",
                           "A virtual GPU (LLVM 15.0.6, 256 bits)",  // the format, but not llvmpipe
                           ""})
    EXPECT_EQ(llvmpipeVectorBits(name), 0u) << name;
}

TEST(LlvmpipeVectorBits, IsZeroForANameThatDoesNotEndInTheWidth) {
  for (const char* name : {"llvmpipe", "llvmpipe (LLVM 15.0.6)", "llvmpipe (LLVM 15.0.6, bits)",
                           "llvmpipe (LLVM 15.0.6, 0 bits)", "llvmpipe (LLVM 15.0.6, -128 bits)",
                           "llvmpipe (LLVM 15.0.6,128 bits)", "llvmpipe (LLVM 15.0.6, 128 bits) ",
                           "llvmpipe (LLVM 15.0.6, 128 bit)", "llvmpipe (LLVM 15.0.6, 128bits)",
                           "llvmpipe (LLVM 15.0.6, 12 8 bits)", " bits)", "llvmpipe bits)",
                           // more digits than any width: no overflow, no exception, no workaround
                           "llvmpipe (LLVM 15.0.6, 99999999999999999999 bits)", "llvmpipe (LLVM 15.0.6, 128000 bits)"})
    EXPECT_EQ(llvmpipeVectorBits(name), 0u) << name;
}

TEST(RasterWorkarounds, NameTheVectorWidthWorkaroundOnLavapipeOnly) {
  EXPECT_EQ(rasterWorkarounds("llvmpipe (LLVM 15.0.6, 128 bits)"),
            std::vector<std::string>{"lavapipe-vector-width-shader-cache"});
  EXPECT_EQ(rasterWorkarounds("llvmpipe (LLVM 15.0.6, 256 bits)"),
            std::vector<std::string>{"lavapipe-vector-width-shader-cache"});
  EXPECT_TRUE(rasterWorkarounds("NVIDIA GeForce RTX 4090").empty());
  EXPECT_TRUE(rasterWorkarounds("llvmpipe (LLVM 15.0.6)").empty());
}

}  // namespace
}  // namespace psplat

// The rasterizer rules the hardware model and the compute backend share (core/raster_rules.h)
// at a given sub-pixel precision: coordinates snap to 2^-bits pixel with ties away from zero,
// a pixel is covered when its centre lies in [lo, hi), and a device's limits are taken or
// refused with one sentence.
#include <gtest/gtest.h>

#include <string>

#include "core/raster_rules.h"
#include "model/error.h"

namespace psplat {
namespace {

TEST(RasterRules, SnapToTheGridOfTheGivenSubpixelBitsWithTiesAwayFromZero) {
  // 1/32 px is half a unit at 4 bits and 8 units at 8 bits.
  EXPECT_EQ(snapToSubpixel(1.0f / 32.0f, 4), 1);
  EXPECT_EQ(snapToSubpixel(-1.0f / 32.0f, 4), -1);
  EXPECT_EQ(snapToSubpixel(0.03f, 4), 0);  // 0.48 of a unit
  EXPECT_EQ(snapToSubpixel(1.0f / 32.0f, 8), 8);
  EXPECT_EQ(snapToSubpixel(10.52f, 4), 168);   // 168.32 units of 1/16
  EXPECT_EQ(snapToSubpixel(10.52f, 8), 2693);  // 2693.12 units of 1/256
  EXPECT_EQ(snapToSubpixel(2.5f, 0), 3);       // whole pixels, the tie away from zero
  EXPECT_EQ(snapToSubpixel(2.49f, 0), 2);
  EXPECT_EQ(snapToSubpixel(1.0f, kMaxSubpixelBits), std::int64_t(1) << kMaxSubpixelBits);
}

// A left edge at 10.52 px: on the 1/16 grid it snaps to 10.5, pixel 10's centre, which [lo, hi)
// covers; on the 1/256 grid to 10.5195, past the centre, so pixel 10 is not covered.
TEST(RasterRules, CoverageFollowsTheSnappedEdgesOfTheGivenGrid) {
  for (const auto& [bits, first] : {std::pair{4, 10}, {8, 11}}) {
    const std::int64_t lo = 2 * snapToSubpixel(10.52f, bits), hi = 2 * snapToSubpixel(14.5f, bits);
    std::int64_t a = 0, b = 0;
    coveredRange(lo, hi, bits, a, b);
    EXPECT_EQ(a, first) << bits << " bits";
    EXPECT_EQ(b, 13) << bits << " bits: 14.5 is pixel 14's centre, which [lo, hi) leaves out";
  }
}

TEST(RasterRules, TakeADevicesLimitsOrRefuseThemNamingTheDevice) {
  const RasterLimits lavapipe = rasterLimits("llvmpipe", 8, 255.0f);
  EXPECT_EQ(lavapipe.subpixelBits, 8);
  EXPECT_EQ(lavapipe.maxPointSize, 255.0f);
  EXPECT_EQ(rasterLimits("gpu", 4, 2047.0f).subpixelBits, 4);
  try {
    rasterLimits("Fine GPU", 20, 2047.0f);
    FAIL() << "20 sub-pixel bits were accepted";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "device \"Fine GPU\" snaps to 2^-20 pixel (VkPhysicalDeviceLimits::subPixelPrecisionBits 20); "
                           "psplat's rasterizer rules reproduce 0 to 16 sub-pixel bits");
  }
  EXPECT_THROW(rasterLimits("Odd GPU", 8, 0.5f), Error);
}

}  // namespace
}  // namespace psplat

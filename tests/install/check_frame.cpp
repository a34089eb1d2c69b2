// Check the host example's frame (examples/host/main.cpp), read with psplat's PNG reader (tests/common/png_image.h).
//
// The scene, 256x192: a near red quad covers columns 0-72, a far blue quad columns 162-255 (both
// the whole height), and a band of green splats between them in depth covers rows 46-146 across
// the whole width. Where the mesh is nearer the splats must be hidden (pure red); elsewhere they
// must show (green), over the background in the middle and over the blue quad on the right,
// which shows above the band. Pixels near the quads' edges and the band's soft edge are left out.
// Usage: psplat_check_host_frame [gtest options] FRAME.png    (exit 0 when every region holds; 1 otherwise)
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/common/png_image.h"

namespace {

struct Region {
  const char* name;
  std::uint32_t x0, x1, y0, y1;  // columns [x0, x1), rows [y0, y1)
  std::function<bool(int r, int g, int b)> holds;
  const char* meaning;
};

}  // namespace

const char* framePath = nullptr;  // the frame to check, from the command line

// Each region's rule on every one of its pixels.
TEST(HostExampleFrame, SplatsAreHiddenBehindTheNearMeshAndShowElsewhere) {
  ASSERT_NE(framePath, nullptr) << "usage: psplat_check_host_frame [gtest options] FRAME.png";
  const psplat::test::PngImage frame = psplat::test::readPng(framePath, 4);
  ASSERT_EQ(frame.width, 256);
  ASSERT_EQ(frame.height, 192);
  const Region regions[] = {
      {"left", 4, 66, 64, 128, [](int r, int g, int b) { return r >= 250 && g <= 4 && b <= 4; },
       "the near red mesh hides the splats"},
      {"middle", 82, 150, 64, 128, [](int r, int g, int b) { return g >= 200 && r <= 4 && b <= 4; },
       "the splats show over the background"},
      {"right", 172, 252, 64, 128, [](int r, int g, int b) { return g >= 200 && r <= 4 && b <= 40; },
       "the splats show in front of the far blue mesh"},
      {"right, above the band", 172, 252, 4, 30, [](int r, int g, int b) { return b >= 250 && r <= 4 && g <= 4; },
       "the far blue mesh shows where no splat is"},
      {"middle, above the band", 82, 150, 4, 30, [](int r, int g, int b) { return r <= 4 && g <= 4 && b <= 4; },
       "the background shows where no splat is"},
  };
  for (const Region& region : regions) {
    std::size_t bad = 0;
    std::string first;
    for (std::uint32_t y = region.y0; y < region.y1; ++y)
      for (std::uint32_t x = region.x0; x < region.x1; ++x) {
        const std::uint8_t* p = frame.at(int(x), int(y));
        if (region.holds(p[0], p[1], p[2])) continue;
        if (bad++ == 0)
          first = "(" + std::to_string(x) + ", " + std::to_string(y) + ") is " + std::to_string(p[0]) + " " +
                  std::to_string(p[1]) + " " + std::to_string(p[2]) + " " + std::to_string(p[3]);
      }
    const std::size_t count = std::size_t(region.x1 - region.x0) * (region.y1 - region.y0);
    EXPECT_EQ(bad, 0u) << region.name << ": " << bad << " of " << count << " pixels break '" << region.meaning
                       << "'; the first, " << first;
  }
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);  // leaves the arguments that are not its own
  if (argc == 2) framePath = argv[1];
  return RUN_ALL_TESTS();
}

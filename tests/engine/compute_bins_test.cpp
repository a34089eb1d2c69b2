// The compute backend's bins (engine/compute_renderer.h, docs/rendering.md "The compute
// backend"): by default as many pixels as the device's subgroup runs invocations together,
// clamped to [8, 64]; forced with RenderSettings::binPixels and binWidth. A bin's shape changes
// which invocations run together and how a list entry is stored (one word in 8-pixel bins, two
// above), never which splats a pixel takes or its arithmetic: every shape draws the same bits.
// Validation layer on.
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "app/headless.h"
#include "engine/compute_renderer.h"
#include "engine/device_workarounds.h"
#include "engine_fixture.h"
#include "tests/common/lavapipe.h"
#include "tests/common/random_scenes.h"
#include "tests/common/run_psplat.h"
#include "tests/common/temp_folder.h"
#include "model/error.h"

using namespace psplat;
using namespace psplat::test;

namespace {

class ComputeBinShapes : public RenderTest {};

std::string shapeName(const BinShape& s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }

TEST(ComputeBins, TheDefaultBinIsTheSubgroupSizeClampedToEightToSixtyFour) {
  struct Case {
    std::uint32_t subgroup;
    BinShape bin;
  };
  for (const Case& c : {Case{4, {4, 2}}, Case{8, {4, 2}}, Case{16, {4, 4}}, Case{32, {8, 4}}, Case{64, {8, 8}},
                        Case{128, {8, 8}}, Case{0, {4, 2}}, Case{1, {4, 2}}, Case{48, {8, 4}}})
    EXPECT_EQ(shapeName(binShapeForSubgroup(c.subgroup)), shapeName(c.bin)) << "subgroup size " << c.subgroup;
}

TEST(ComputeBins, SettingsForceTheSizeAndTheWidth) {
  struct Case {
    int pixels, width;
    std::uint32_t subgroup;
    BinShape bin;
  };
  for (const Case& c : {Case{0, 0, 32, {8, 4}}, Case{8, 0, 32, {4, 2}}, Case{16, 0, 8, {4, 4}}, Case{64, 0, 8, {8, 8}},
                        Case{8, 8, 8, {8, 1}}, Case{8, 2, 64, {2, 4}}, Case{16, 8, 8, {8, 2}}, Case{64, 2, 8, {2, 32}},
                        Case{0, 2, 32, {2, 16}}}) {
    RenderSettings settings;
    settings.binPixels = c.pixels;
    settings.binWidth = c.width;
    EXPECT_EQ(shapeName(binShapeFor(settings, c.subgroup)), shapeName(c.bin))
        << "binPixels " << c.pixels << ", binWidth " << c.width << ", subgroup size " << c.subgroup;
  }
}

// The device's subgroup size as Context reads it (Vulkan 1.1's VkPhysicalDeviceSubgroupProperties),
// and the bins a frame then draws with, as FrameStats reports them.
TEST_F(ComputeBinShapes, AFrameDrawsWithTheDevicesBinsAndSaysWhich) {
  const std::uint32_t subgroup = sharedContext().subgroupSize();
  EXPECT_GE(subgroup, 1u);
  EXPECT_EQ(subgroup & (subgroup - 1), 0u) << subgroup << " is not a power of two";
  if (isLavapipe(sharedContext().deviceName())) {  // one SIMD vector of 32-bit lanes: 8 at 256 bits, 4 at 128
    EXPECT_EQ(subgroup, llvmpipeVectorBits(sharedContext().deviceName()) / 32) << sharedContext().deviceName();
  }
  RenderOptions options;
  options.backend = Backend::Compute;
  const Scene scene = randomSplats({.seed = 2, .count = 50, .image = {40, 30}});
  const FrameStats stats = render(scene, options).stats;
  const BinShape expected = binShapeForSubgroup(subgroup);
  EXPECT_EQ(stats.binWidth, expected.width);
  EXPECT_EQ(stats.binHeight, expected.height);
  options.binPixels = 32;
  const FrameStats forced = render(scene, options).stats;
  EXPECT_EQ(shapeName({forced.binWidth, forced.binHeight}), "8x4");
}

// Bin sizes and widths (0: the size's default shape): every default shape, the 8-pixel ones
// --bin-width selects, and two more shapes of larger bins.
struct BinCase {
  int pixels, width;
  const char* name;
};
constexpr BinCase kBinCases[] = {{8, 8, "8x1"},  {8, 4, "4x2"},  {8, 2, "2x4"},  {16, 0, "4x4"},
                                 {32, 0, "8x4"}, {64, 0, "8x8"}, {16, 8, "8x2"}, {64, 2, "2x32"}};

// Every shape draws the same bits in rgba32f, and the raster backend's image within 1e-4, for
// spheres and ellipsoids in the plane mapping and the whitened (ray, exact) ones, in every
// composite, at the default tile and at one of 5 px (rounded up to whole bins), on an image a
// multiple of no bin or tile side.
TEST_F(ComputeBinShapes, EveryBinShapeDrawsTheSameImage) {
  PSPLAT_SKIP_UNLESS_LAVAPIPE();
  struct SceneCase {
    bool ellipsoids;
    FootprintMode mapping;
  };
  for (const SceneCase& sc : {SceneCase{false, FootprintMode::Plane}, SceneCase{false, FootprintMode::Ray},
                              SceneCase{true, FootprintMode::Plane}, SceneCase{true, FootprintMode::Exact}}) {
    Scene scene = randomSplats({.seed = 3, .count = sc.ellipsoids ? 600 : 1500, .image = {45, 37}, .depth = {0.5, 400.0}});
    if (sc.ellipsoids) scene = withRandomShapes(scene, 103);
    for (Composite composite : {Composite::Over, Composite::Under, Composite::Xray}) {
      RenderOptions options;
      options.format = TargetFormat::Rgba32f;
      options.footprint = sc.mapping;
      options.composite = composite;
      options.backend = Backend::Raster;
      const ImageData raster = render(scene, options).image;
      std::optional<ImageData> first;
      for (const BinCase& bin : kBinCases)
        for (int tile : {0, 5}) {
          options.backend = Backend::Compute;
          options.binPixels = bin.pixels;
          options.binWidth = bin.width;
          options.tileSize = tile;
          const std::string what = std::string(sc.ellipsoids ? "ellipsoids " : "spheres ") + toString(sc.mapping) + " " +
                                   toString(composite) + " bins " + bin.name + " tile " + std::to_string(tile);
          const RenderResult drawn = render(scene, options);
          EXPECT_EQ(shapeName({drawn.stats.binWidth, drawn.stats.binHeight}), bin.name) << what;
          // Under stops a pixel below 2^-10 transmittance, the raster backend does not.
          EXPECT_LE(maxAbsDifference(raster, drawn.image), composite == Composite::Under ? PSPLAT_UNDER_TERMINATION : 1e-4)
              << what;
          if (!first) {
            first = drawn.image;
            EXPECT_GT(channelSum(drawn.image, 3), 1.0) << what;
          }
          EXPECT_TRUE(drawn.image.raw == first->raw) << what << ": max abs difference "
                                                     << maxAbsDifference(drawn.image, *first);
        }
    }
  }
}

// One renderer drawing at one bin size, then another, then the first again: a changed bin
// prepares again (the frame key holds it) and re-points the list's texel view at the entries'
// new size (one word or two), and each frame is a fresh renderer's, bit for bit.
TEST_F(ComputeBinShapes, ARendererSwitchesBinSizesBetweenFrames) {
  PSPLAT_SKIP_UNLESS_LAVAPIPE();
  const Scene scene = randomSplats({.seed = 5, .count = 800, .image = {45, 37}});
  HeadlessTarget target(sharedContext(), TargetFormat::Rgba32f, {scene.image.width, scene.image.height});
  ComputeSplatRenderer renderer(sharedContext(), VK_FORMAT_R32G32B32A32_SFLOAT);
  RenderSettings settings;
  settings.backend = Backend::Compute;
  std::optional<ImageData> first;
  for (int pixels : {8, 64, 8, 16, 32, 8}) {
    settings.binPixels = pixels;
    EXPECT_FALSE(renderer.prepare(scene, settings).reusedPrepare) << pixels;
    target.draw(renderer);
    const ImageData switched = target.readback();
    ComputeSplatRenderer fresh(sharedContext(), VK_FORMAT_R32G32B32A32_SFLOAT);
    fresh.prepare(scene, settings);
    target.draw(fresh);
    const ImageData fromFresh = target.readback();
    EXPECT_TRUE(switched.raw == fromFresh.raw) << "bins of " << pixels << " pixels after a switch: max abs difference "
                                               << maxAbsDifference(switched, fromFresh);
    if (!first) first = switched;
    EXPECT_TRUE(switched.raw == first->raw) << "bins of " << pixels << " pixels";
  }
  EXPECT_GT(channelSum(*first, 3), 1.0);
}

// A list longer than PSPLAT_LIST_WINDOW takes several tile passes, each continuing from the
// last one's float32 accumulation: 100,000 splats on one pixel draw the same bits in every bin
// shape, and the raster backend's pixel.
TEST_F(ComputeBinShapes, EveryBinShapeDrawsListsOfSeveralPassesTheSame) {
  PSPLAT_SKIP_UNLESS_LAVAPIPE();
  Scene scene = hundredThousandOnOnePixel();
  RenderOptions options;
  options.format = TargetFormat::Rgba32f;
  options.composite = Composite::Over;
  const ImageData raster = render(scene, options).image;
  options.backend = Backend::Compute;
  for (const BinCase& bin : kBinCases) {
    options.binPixels = bin.pixels;
    options.binWidth = bin.width;
    const RenderResult drawn = render(scene, options);
    ASSERT_EQ(drawn.stats.tileEntries, 100000u) << bin.name;  // all in one bin's list
    ASSERT_GT(drawn.stats.tileEntries, PSPLAT_LIST_WINDOW) << bin.name;
    EXPECT_GT(pixel(drawn.image, 8, 8, 3), 0.5f) << bin.name;  // they all landed
    EXPECT_TRUE(drawn.image.raw == raster.raw) << bin.name << ": max abs difference "
                                               << maxAbsDifference(drawn.image, raster);
  }
}

TEST_F(ComputeBinShapes, RefusesABinItCannotDrawWithOneSentence) {
  const Scene scene = randomSplats({.seed = 1, .count = 20, .image = {32, 32}});
  auto refusal = [&](int pixels, int width) -> std::string {
    RenderOptions options;
    options.backend = Backend::Compute;
    options.binPixels = pixels;
    options.binWidth = width;
    try {
      render(scene, options);
    } catch (const Error& e) {
      return e.what();
    }
    return "(accepted)";
  };
  for (int pixels : {1, 4, 12, 128, -8}) {
    const std::string message = refusal(pixels, 0);
    EXPECT_NE(message.find("bin size is " + std::to_string(pixels) + " pixels; it must be 8, 16, 32 or 64"),
              std::string::npos)
        << message;
  }
  for (int width : {1, 3, 16, -4}) {
    const std::string message = refusal(0, width);
    EXPECT_NE(message.find("bin width is " + std::to_string(width) + " pixels; it must be 8, 4 or 2"), std::string::npos)
        << message;
  }
  for (const std::string& command : {std::string("bench --splats 10 --backend compute --bin-pixels 8,12"),
                                     "render checkerboard --backend compute --bin-pixels 12 -o " + tempPath("never.png")}) {
    const Outcome out = runPsplat(command);
    EXPECT_EQ(out.exitCode, 2) << command << "\n" << out.output;
    EXPECT_NE(out.output.find("--bin-pixels is 12; it must be 8, 16, 32 or 64"), std::string::npos) << out.output;
  }
  const Outcome out = runPsplat("bench --splats 10 --backend compute --bin-width 3");
  EXPECT_EQ(out.exitCode, 2) << out.output;
  EXPECT_NE(out.output.find("--bin-width is 3; it must be 8, 4 or 2"), std::string::npos) << out.output;
}

}  // namespace

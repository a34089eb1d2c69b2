// The hardware model's rasterizer at a given sub-pixel precision (SplatUnitConfig::subpixelBits,
// the device's under psplat hw --compare-gpu): its vertex stage snaps a point sprite's centre
// and size to that grid, and the pixels it covers are those core/raster_rules.h says.
#include <gtest/gtest.h>

#include "core/raster_rules.h"
#include "hwmodel/splat_unit.h"

namespace psplat::hw {
namespace {

// One point sprite whose left edge lies at 12.51 - 3.98 / 2 = 10.52 px: on the 1/16 grid the
// centre snaps to 12.5 and the size to 4, the edge to 10.5, pixel 10's centre (covered); on
// the 1/256 grid the edge is 10.521, past it; on whole pixels the centre snaps to 13 and the
// edge to 11.
Scene edgeScene() {
  Scene scene;
  scene.camera.eye = {0, 0, 0};
  scene.camera.target = {0, 0, 1};
  scene.camera.up = {0, -1, 0};
  scene.camera.fovYDeg = 90.0;  // 32 px: f = 16
  scene.image = {32, 32};
  scene.aa = AAMode::None;
  Splat s;
  s.position = {(12.51 - 16.0) * 10.0 / 16.0, (16.5 - 16.0) * 10.0 / 16.0, 10.0};  // centre (12.51, 16.5)
  s.radius = float(1.99 * 10.0 / 16.0);  // 1.99 px: a point of 3.98 px
  scene.splats = {s};
  return scene;
}

TEST(SubpixelBits, TheModelSnapsAPointToTheConfiguredGridAsTheRulesSay) {
  const Scene scene = edgeScene();
  const DrawList list = prepareDrawList(scene, false, 255.0);
  ASSERT_EQ(list.items.size(), 1u);
  ASSERT_EQ(list.items[0].path, DrawPath::Point);
  const FrameConstants frame = frameConstants(list, 4096);
  for (const auto& [bits, first] : {std::pair{4, 10}, {8, 11}, {0, 11}}) {
    SplatUnitConfig config;
    config.subpixelBits = bits;
    const VertexOutput v = shadeVertex(list.items[0], frame, config);
    const SpriteCoverage rules = spriteCoverage(v.setup, false, 32.0f, 32.0f, bits, 255.0f);
    EXPECT_EQ(v.loX, rules.loX) << bits << " bits";
    EXPECT_EQ(v.hiX, rules.hiX) << bits << " bits";
    EXPECT_EQ(v.loY, rules.loY) << bits << " bits";
    std::int64_t a = 0, b = 0;
    coveredRange(v.loX, v.hiX, bits, a, b);
    EXPECT_EQ(a, first) << bits << " bits: the first covered column";
    EXPECT_EQ(v.loX, 2 * snapToSubpixel(v.setup.center.x, bits) - snapToSubpixel(2.0f * v.setup.cover, bits))
        << bits << " bits";
  }
}

}  // namespace
}  // namespace psplat::hw

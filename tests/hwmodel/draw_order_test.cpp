// The draw order the engine and the model share: every visible splat once, back to front with
// equal depths in input order, whatever the number of threads that projected them.
#include <gtest/gtest.h>

#include <random>

#include "hwmodel/draw_list.h"

namespace psplat::hw {
namespace {

Scene manySplats(std::size_t count) {
  Scene scene;
  scene.camera.eye = {0, 0, 0};
  scene.camera.target = {0, 0, 1};
  scene.camera.nearDepth = 0.5;
  scene.image = {64, 64};
  std::mt19937 random(7);
  std::uniform_real_distribution<double> xy(-40.0, 40.0), z(-5.0, 60.0);
  scene.splats.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    // Every tenth splat repeats its predecessor's depth: ties must keep input order.
    const double depth = i % 10 == 9 ? scene.splats[i - 1].position.z : std::floor(z(random) * 8.0) / 8.0;
    scene.splats[i].position = {xy(random), xy(random), depth};
  }
  return scene;
}

TEST(DrawOrder, HoldsEveryVisibleSplatOnceBackToFrontWithTiesInInputOrder) {
  const Scene scene = manySplats(300000);  // several projection threads
  const PrimitiveSettings settings{AAMode::Swan, FootprintMode::Plane, KernelType::Gaussian};
  const DrawOrder order = prepareDrawOrder(scene, settings, Composite::Over, false, 255.0);
  std::size_t visible = 0;
  for (std::size_t i = 0; i < scene.splats.size(); ++i) visible += projectSplat(order.frame, scene, i).visible ? 1 : 0;
  ASSERT_EQ(order.entries.size(), visible);
  ASSERT_GT(visible, 50000u);
  std::vector<bool> seen(scene.splats.size(), false);
  for (std::size_t n = 0; n < order.entries.size(); ++n) {
    const DrawOrderEntry& e = order.entries[n];
    EXPECT_FALSE(seen[e.index]) << "splat " << e.index << " drawn twice";
    seen[e.index] = true;
    EXPECT_EQ(e.depth, glm::dot(scene.splats[e.index].position - order.frame.view.eye, order.frame.view.forward));
    if (n > 0) {
      const DrawOrderEntry& prev = order.entries[n - 1];
      ASSERT_TRUE(prev.depth > e.depth || (prev.depth == e.depth && prev.index < e.index)) << "at " << n;
    }
  }
}

TEST(DrawOrder, XrayKeepsInputOrderWithinEachPath) {
  const Scene scene = manySplats(120000);
  const DrawOrder order = prepareDrawOrder(scene, {AAMode::None, FootprintMode::Plane, KernelType::Gaussian}, Composite::Xray,
                                           false, 255.0);
  for (std::size_t n = 1; n < order.entries.size(); ++n) {
    const DrawOrderEntry &prev = order.entries[n - 1], &e = order.entries[n];
    if (prev.path == e.path) ASSERT_LT(prev.index, e.index) << "at " << n;
    else ASSERT_EQ(prev.path, DrawPath::Point) << "points come first";
  }
}

}  // namespace
}  // namespace psplat::hw

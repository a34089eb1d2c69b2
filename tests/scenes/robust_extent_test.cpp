// The rule that sets far-out points aside from framing and spacing estimates.
#include "scenes/robust_extent.h"

#include <cmath>

#include <gtest/gtest.h>

#include "scenes/scene_loader.h"
#include "tests/common/test_files.h"

using namespace psplat;
using namespace psplat::test;

namespace {

std::size_t countOf(const std::vector<bool>& flags) {
  std::size_t n = 0;
  for (const bool f : flags) n += f ? 1 : 0;
  return n;
}

}  // namespace

TEST(RobustExtent, FlagsOnlyTheGarbageOfAScan) {
  // A 20 x 20 grid of unit spacing, and three records of garbage.
  std::vector<glm::dvec3> points;
  for (int i = 0; i < 400; ++i) points.push_back({i % 20, i / 20, 0.0});
  points.push_back({1e30, 0, 0});
  points.push_back({5, 5, -3e33});
  points.push_back({0, 400, 0});  // 380 beyond the last row: 38 inter-quartile ranges
  const std::vector<bool> far = farOutFlags(points);
  EXPECT_EQ(countOf(far), 3u);
  EXPECT_TRUE(far[400] && far[401] && far[402]);
}

TEST(RobustExtent, AFlatScanKeepsItsPointsOffThePlane) {
  // Every z but a few is 0 (a zero range along z); the largest range, along x, sets the fence.
  std::vector<glm::dvec3> points;
  for (int i = 0; i < 100; ++i) points.push_back({i, i % 10, 0.0});
  points.push_back({50, 5, 30});
  points.push_back({50, 5, -40});
  EXPECT_EQ(countOf(farOutFlags(points)), 0u);
}

TEST(RobustExtent, FewOrCoincidentPointsAreNeverFar) {
  std::vector<glm::dvec3> few = {{0, 0, 0}, {1, 0, 0}, {1e30, 0, 0}};
  EXPECT_EQ(countOf(farOutFlags(few)), 0u);
  std::vector<glm::dvec3> same(40, glm::dvec3(2, 2, 2));
  same.push_back({1e30, 0, 0});
  EXPECT_EQ(countOf(farOutFlags(same)), 0u);  // no range to measure "far" by
}

TEST(RobustExtent, ExplicitSplatsAreFramedWithoutTheFarOnesAndSaySo) {
  std::string splats;
  for (int i = 0; i < 20; ++i) splats += R"({"position": [)" + std::to_string(i) + R"(, 0, 0]}, )";
  const std::string path = writeFile("far.json", R"({"splats": [)" + splats + R"({"position": [1e30, 0, 0]}]})");
  const Scene scene = loadScene(path);
  EXPECT_EQ(scene.splats.size(), 21u);
  EXPECT_NEAR(scene.camera.target.x, 9.5, 1e-12);
  ASSERT_EQ(scene.warnings.size(), 1u);
  EXPECT_TRUE(contains(scene.warnings[0], "far.json: 1 of 21 splats lie far outside the others"));
  EXPECT_TRUE(contains(scene.warnings[0], "the first, splat 20, is at (1e+30, 0, 0)"));
  EXPECT_TRUE(contains(scene.warnings[0], "the default camera frames the others"));
}

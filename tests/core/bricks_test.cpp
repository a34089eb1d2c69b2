// The brick split of sort-last rendering (core/bricks.h): every splat in exactly one brick, the
// counts balanced within one, the bricks a partition of space, the refusal of more bricks than
// splats, and the visibility order: any ray from the eye meets the bricks in the order given.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "core/bricks.h"
#include "model/error.h"

namespace psplat {
namespace {

std::vector<glm::dvec3> randomCentres(std::size_t n, unsigned seed, glm::dvec3 scale = {1, 1, 1}) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<glm::dvec3> c(n);
  for (auto& p : c) p = glm::dvec3(u(rng), u(rng), u(rng)) * scale;
  return c;
}

bool inside(const Brick& b, const glm::dvec3& p) {
  for (int a = 0; a < 3; ++a)
    if (p[a] < b.lo[a] || p[a] > b.hi[a]) return false;
  return true;
}

// Where the ray eye + t dir enters the box (0 when it starts inside); NaN when it misses.
double entry(const Brick& b, const glm::dvec3& eye, const glm::dvec3& dir) {
  double t0 = 0.0, t1 = INFINITY;
  for (int a = 0; a < 3; ++a) {
    if (dir[a] == 0.0) {
      if (eye[a] < b.lo[a] || eye[a] > b.hi[a]) return NAN;
      continue;
    }
    double ta = (b.lo[a] - eye[a]) / dir[a], tb = (b.hi[a] - eye[a]) / dir[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t0 < t1 ? t0 : NAN;
}

// Every ray of many from `eye` meets the bricks in the order brickOrder gives.
void expectRaysAgree(const BrickSplit& split, const glm::dvec3& eye, unsigned seed) {
  const std::vector<int> order = brickOrder(split, eye);
  ASSERT_EQ(order.size(), split.bricks.size());
  std::vector<int> rank(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) rank[std::size_t(order[i])] = int(i);
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  for (int r = 0; r < 400; ++r) {
    const glm::dvec3 dir = glm::normalize(glm::dvec3(g(rng), g(rng), g(rng)));
    std::vector<std::pair<double, int>> hits;
    for (std::size_t b = 0; b < split.bricks.size(); ++b) {
      const double t = entry(split.bricks[b], eye, dir);
      if (!std::isnan(t)) hits.push_back({t, int(b)});
    }
    std::sort(hits.begin(), hits.end());
    for (std::size_t i = 1; i < hits.size(); ++i)
      if (hits[i].first > hits[i - 1].first) {  // entered strictly later: must come later
        ASSERT_LT(rank[std::size_t(hits[i - 1].second)], rank[std::size_t(hits[i].second)])
            << "eye (" << eye.x << ", " << eye.y << ", " << eye.z << ") ray " << r;
      }
  }
}

TEST(Bricks, EverySplatInExactlyOneBrickAndCountsBalanced) {
  for (int count : {1, 2, 3, 5, 7, 8, 13}) {
    const auto centres = randomCentres(1001, unsigned(count), {3, 1, 0.5});
    const BrickSplit split = splitBricks(centres, count);
    ASSERT_EQ(split.bricks.size(), std::size_t(count));
    std::vector<int> seen(centres.size(), 0);
    for (const Brick& b : split.bricks) {
      const double balanced = double(centres.size()) / count;
      EXPECT_LE(std::abs(double(b.splats.size()) - balanced), 1.0) << count << " bricks";
      for (std::uint32_t i : b.splats) {
        ++seen[i];
        EXPECT_TRUE(inside(b, centres[i])) << "splat " << i << " outside its brick, " << count << " bricks";
      }
    }
    for (std::size_t i = 0; i < seen.size(); ++i) ASSERT_EQ(seen[i], 1) << "splat " << i << ", " << count << " bricks";
    EXPECT_EQ(split.nodes.size(), std::size_t(count - 1));
  }
}

TEST(Bricks, BricksPartitionSpaceWithOuterFacesAtInfinity) {
  const auto centres = randomCentres(300, 4);
  const BrickSplit split = splitBricks(centres, 6);
  // Points far outside the centres' box, and inside it, each in exactly one brick (up to the
  // shared faces, which random points miss).
  const auto probes = randomCentres(2000, 5, {50, 50, 50});
  for (const auto& p : probes) {
    int n = 0;
    for (const Brick& b : split.bricks) n += inside(b, p);
    EXPECT_EQ(n, 1);
  }
  int infinite = 0;
  for (const Brick& b : split.bricks)
    for (int a = 0; a < 3; ++a) infinite += std::isinf(b.lo[a]) + std::isinf(b.hi[a]);
  EXPECT_GT(infinite, 0);
}

TEST(Bricks, SplitsTheLongestExtent) {
  const auto centres = randomCentres(500, 6, {0.2, 5.0, 1.0});
  const BrickSplit split = splitBricks(centres, 2);
  ASSERT_EQ(split.nodes.size(), 1u);
  EXPECT_EQ(split.nodes[0].axis, 1);
}

TEST(Bricks, EqualCoordinatesAtTheCutAreDividedByIndex) {
  // Five splats at one point, two bricks: the first three and the last two.
  const std::vector<glm::dvec3> centres(5, glm::dvec3(1, 2, 3));
  const BrickSplit split = splitBricks(centres, 2);
  EXPECT_EQ(split.bricks[0].splats, (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_EQ(split.bricks[1].splats, (std::vector<std::uint32_t>{3, 4}));
}

TEST(Bricks, MoreBricksThanSplatsIsRefusedWithASentence) {
  const auto centres = randomCentres(3, 7);
  try {
    splitBricks(centres, 4);
    FAIL() << "4 bricks of 3 splats were accepted";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "cannot split 3 splats into 4 bricks: every brick (every rank) needs at least one splat; use at most 3 ranks");
  }
  EXPECT_THROW(splitBricks(centres, 0), Error);
  EXPECT_EQ(splitBricks(centres, 3).bricks.size(), 3u);
}

TEST(Bricks, OrderHasTheEyesSideOfEveryPlaneFirst) {
  for (int count : {2, 3, 4, 7}) {
    const auto centres = randomCentres(400, unsigned(10 + count), {2, 1.5, 1});
    const BrickSplit split = splitBricks(centres, count);
    unsigned seed = 100;
    // For each split plane, an eye just on each side of it, elsewhere at a brick's centre of
    // splats and far away.
    for (const auto& node : split.nodes) {
      for (const glm::dvec3 base : {glm::dvec3(0.3, -0.2, 0.1), glm::dvec3(-5, 7, 3), glm::dvec3(40, -30, 25)}) {
        for (double side : {-1e-6, 1e-6}) {
          glm::dvec3 eye = base;
          eye[node.axis] = node.plane + side;
          expectRaysAgree(split, eye, seed++);
          // The brick holding the eye is first.
          const std::vector<int> order = brickOrder(split, eye);
          EXPECT_TRUE(inside(split.bricks[std::size_t(order[0])], eye));
        }
      }
    }
  }
}

TEST(Bricks, OrderIsNotTheOrderOfBrickCentresWhereTheyMislead) {
  // Brick A: a line of splats at x = -0.1 from y = -50 to 50; brick B: splats near (1, 8) and
  // one far out at x = 200 (so x is the longest extent and the cut falls between them). The eye
  // at (-5, 8) looks along +x through A's splat at (-0.1, 8) to B's at (1, 8): A must be drawn
  // first. B's centre of splats (about (3, 8)) is nearer the eye than A's ((-0.1, 0)), so
  // sorting by centres would put B first: the k-d order does not.
  std::vector<glm::dvec3> centres;
  for (int i = 0; i <= 100; ++i) centres.push_back({-0.1, -50.0 + i, 0});
  for (int i = 0; i < 100; ++i) centres.push_back({1.0 + 0.001 * i, 8, 0});
  centres.push_back({200, 8, 0});
  const BrickSplit split = splitBricks(centres, 2);
  ASSERT_EQ(split.nodes[0].axis, 0);
  const int a = split.bricks[0].splats.front() == 0 ? 0 : 1;
  const glm::dvec3 eye(-5, 8, 0);
  expectRaysAgree(split, eye, 3);
  EXPECT_EQ(brickOrder(split, eye), (std::vector<int>{a, 1 - a}));
  auto centreDistance = [&](int b) {
    glm::dvec3 c(0);
    for (auto i : split.bricks[std::size_t(b)].splats) c += centres[i];
    return glm::length(c / double(split.bricks[std::size_t(b)].splats.size()) - eye);
  };
  EXPECT_LT(centreDistance(1 - a), centreDistance(a));  // the centres' order would be wrong
}

TEST(Bricks, OneBrickIsEverySplatInOrder) {
  const auto centres = randomCentres(10, 8);
  const BrickSplit split = splitBricks(centres, 1);
  EXPECT_EQ(split.bricks[0].splats.size(), 10u);
  EXPECT_EQ(brickOrder(split, {0, 0, 0}), std::vector<int>{0});
}

TEST(Bricks, SceneOfSplatsKeepsEachSplatsShapeAndColourCoefficients) {
  Scene scene;
  scene.name = "four";
  scene.spacing = 0.5;
  scene.shDegree = 1;  // 3 coefficients of 3 channels a splat
  for (int i = 0; i < 4; ++i) {
    Splat s;
    s.position = {double(i), 0, 0};
    scene.splats.push_back(s);
    SplatShape shape;
    shape.radii = glm::vec3(float(i + 1));
    scene.shapes.push_back(shape);
    for (int c = 0; c < 9; ++c) scene.sh.push_back(float(10 * i + c));
  }
  const Scene part = sceneOfSplats(scene, {3, 1});
  EXPECT_EQ(part.name, "four");
  EXPECT_EQ(part.spacing, 0.5);
  ASSERT_EQ(part.splats.size(), 2u);
  EXPECT_EQ(part.splats[0].position.x, 3.0);
  EXPECT_EQ(part.splats[1].position.x, 1.0);
  ASSERT_EQ(part.shapes.size(), 2u);
  EXPECT_EQ(part.shapes[0].radii.x, 4.0f);
  ASSERT_EQ(part.sh.size(), 18u);
  EXPECT_EQ(part.sh[0], 30.0f);
  EXPECT_EQ(part.sh[9], 10.0f);
  EXPECT_EQ(part.sh[17], 18.0f);
  EXPECT_TRUE(sceneOfSplats(Scene{}, {}).shapes.empty());
}

}  // namespace
}  // namespace psplat

namespace psplat {
namespace {

// An orthographic camera's rays are parallel and start anywhere on the eye's plane: every one
// meets the bricks in brickOrder(camera)'s order, also where the eye's plane crosses a split
// plane (where the eye's side, the perspective rule, would be wrong for some rays).
TEST(Bricks, AnOrthographicCamerasParallelRaysMeetTheBricksInItsOrder) {
  for (int count : {2, 3, 5}) {
    const auto centres = randomCentres(300, unsigned(30 + count), {2, 1.5, 1});
    const BrickSplit split = splitBricks(centres, count);
    std::mt19937 rng{unsigned(count)};
    std::normal_distribution<double> g;
    bool perspectiveRuleWrong = false;
    for (int c = 0; c < 40; ++c) {
      Camera camera;
      camera.projection = Projection::Orthographic;
      camera.orthoHeight = 4.0;
      camera.eye = {g(rng), g(rng), g(rng)};
      const glm::dvec3 d = glm::normalize(glm::dvec3(g(rng), g(rng), g(rng)));
      camera.target = camera.eye + d;
      const std::vector<int> order = brickOrder(split, camera);
      ASSERT_EQ(order.size(), split.bricks.size());
      std::vector<int> rank(order.size());
      for (std::size_t i = 0; i < order.size(); ++i) rank[std::size_t(order[i])] = int(i);
      perspectiveRuleWrong |= order != brickOrder(split, camera.eye);
      const glm::dvec3 u = glm::normalize(glm::cross(d, glm::dvec3(0.3, 1, 0.2))), v = glm::cross(d, u);
      for (int r = 0; r < 200; ++r) {
        const glm::dvec3 origin = camera.eye + 3.0 * g(rng) * u + 3.0 * g(rng) * v;
        std::vector<std::pair<double, int>> hits;
        for (std::size_t b = 0; b < split.bricks.size(); ++b) {
          const double t = entry(split.bricks[b], origin, d);
          if (!std::isnan(t)) hits.push_back({t, int(b)});
        }
        std::sort(hits.begin(), hits.end());
        for (std::size_t i = 1; i < hits.size(); ++i)
          if (hits[i].first > hits[i - 1].first) {
            ASSERT_LT(rank[std::size_t(hits[i - 1].second)], rank[std::size_t(hits[i].second)]) << "camera " << c;
          }
      }
    }
    EXPECT_TRUE(perspectiveRuleWrong) << count << " bricks: no camera told the two rules apart";
  }
}

}  // namespace
}  // namespace psplat

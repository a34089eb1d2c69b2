// The draw order the engine and the hardware model share: its radix sort equals a stable sort by
// descending depth (what the GPU and hardware-model comparisons rely on); prepareDrawOrder holds
// every visible splat once at its eye-space depth, back to front with ties in input order (x-ray:
// points first, each path in input order), whatever the number of threads that projected them;
// and the cache prepares again exactly when an input changed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "core/draw_order.h"
#include "core/draw_order_cache.h"
#include "core/radix_sort.h"
#include "tests/common/random_scenes.h"
#include "model/error.h"

namespace psplat {
namespace {

std::vector<DrawOrderEntry> entriesWithDepths(const std::vector<double>& depths) {
  std::vector<DrawOrderEntry> entries(depths.size());
  for (std::size_t i = 0; i < depths.size(); ++i) {
    entries[i].depth = depths[i];
    entries[i].index = std::uint32_t(i);
    entries[i].path = i % 3 ? DrawPath::Point : DrawPath::Quad;
    entries[i].atK = i % 7 == 0;
  }
  return entries;
}

// The definition: std::stable_sort, greater depth first.
std::vector<DrawOrderEntry> stableSorted(std::vector<DrawOrderEntry> entries) {
  std::stable_sort(entries.begin(), entries.end(), [](const DrawOrderEntry& a, const DrawOrderEntry& b) { return a.depth > b.depth; });
  return entries;
}

void expectSameOrder(const std::vector<DrawOrderEntry>& got, const std::vector<DrawOrderEntry>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    ASSERT_EQ(got[i].index, want[i].index) << "at " << i << " (depth " << got[i].depth << ")";
    ASSERT_EQ(std::bit_cast<std::uint64_t>(got[i].depth), std::bit_cast<std::uint64_t>(want[i].depth)) << "at " << i;
    ASSERT_EQ(got[i].path, want[i].path) << "at " << i;
    ASSERT_EQ(got[i].atK, want[i].atK) << "at " << i;
  }
}

void expectRadixEqualsStableSort(const std::vector<double>& depths) {
  std::vector<DrawOrderEntry> entries = entriesWithDepths(depths);
  const std::vector<DrawOrderEntry> want = stableSorted(entries);
  sortBackToFront(entries);
  expectSameOrder(entries, want);
}

TEST(SortBackToFront, EqualsStableSortOnRandomDepthsOfEveryMagnitudeAndSign) {
  std::mt19937_64 random(11);
  std::uniform_int_distribution<std::uint64_t> bits;
  std::vector<double> depths;
  while (depths.size() < 200000) {
    const double d = std::bit_cast<double>(bits(random));  // every exponent, sign, subnormals, infinities
    if (!std::isnan(d)) depths.push_back(d);
  }
  expectRadixEqualsStableSort(depths);
}

TEST(SortBackToFront, EqualsStableSortOnDepthsInANarrowBandWithTies) {
  // psplat bench's scene: one depth band 1e-3 wide, and every tenth depth a repeat.
  std::mt19937 random(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> depths(300000);
  for (std::size_t i = 0; i < depths.size(); ++i) depths[i] = i % 10 == 9 ? depths[i - 1] : 128.0 * (1.0 + 1e-3 * unit(random));
  expectRadixEqualsStableSort(depths);
}

TEST(SortBackToFront, KeepsInputOrderForOneHundredThousandEqualDepths) {
  std::vector<DrawOrderEntry> entries = entriesWithDepths(std::vector<double>(100000, 42.5));
  sortBackToFront(entries);
  for (std::size_t i = 0; i < entries.size(); ++i) ASSERT_EQ(entries[i].index, i);
}

TEST(SortBackToFront, EqualsStableSortOnFewDistinctDepthsAndSignedZeros) {
  // A volume seen along a grid axis: many splats per slice. -0 and +0 compare equal as depths,
  // so they keep their input order among themselves.
  std::mt19937 random(5);
  std::uniform_int_distribution<int> slice(-20, 20);
  std::vector<double> depths(150000);
  for (double& d : depths) d = slice(random) == 0 ? (random() % 2 ? -0.0 : 0.0) : 0.25 * slice(random);
  expectRadixEqualsStableSort(depths);
  expectRadixEqualsStableSort({});
  expectRadixEqualsStableSort({1.0});
  expectRadixEqualsStableSort({-0.0, 0.0, -0.0, 1e-310, -1e-310, std::numeric_limits<double>::infinity(), 0.0});
}

TEST(SortBackToFront, EqualsStableSortWhenAlreadySortedEitherWay) {
  std::vector<double> depths(100000);
  for (std::size_t i = 0; i < depths.size(); ++i) depths[i] = double(i / 3);
  expectRadixEqualsStableSort(depths);
  std::reverse(depths.begin(), depths.end());
  expectRadixEqualsStableSort(depths);
}

// The sort's result does not depend on the number of threads, nor on how the keys fill its
// first pass's buckets: spread evenly, all but a few in one bucket (which then does not fit the
// cache), and keys that differ only in their lowest bits.
TEST(RadixSortByKey, EqualsStableSortOnEveryThreadCountAndKeyDistribution) {
  struct Item {
    std::uint64_t key;
    std::uint32_t index;
  };
  std::mt19937_64 random(17);
  for (int distribution = 0; distribution < 3; ++distribution) {
    std::vector<Item> input(400000);
    for (std::size_t i = 0; i < input.size(); ++i) {
      const std::uint64_t r = random();
      const std::uint64_t key = distribution == 0   ? r
                                : distribution == 1 ? (i % 100 == 0 ? r : (std::uint64_t(7) << 40) | (r & 0xffff))
                                                    : (std::uint64_t(1) << 63) | (r & 0x3f);
      input[i] = {key, std::uint32_t(i)};
    }
    std::vector<Item> want = input;
    std::stable_sort(want.begin(), want.end(), [](const Item& a, const Item& b) { return a.key < b.key; });
    for (const int threads : {1, 2, 5}) {
      std::vector<Item> got = input, scratch(input.size());
      radixSortByKey(got.data(), scratch.data(), got.size(), [](const Item& e) { return e.key; }, threads);
      for (std::size_t i = 0; i < got.size(); ++i)
        ASSERT_EQ(got[i].index, want[i].index) << "distribution " << distribution << ", " << threads << " threads, at " << i;
    }
  }
}

// Random splats (tests/common/random_scenes.h) at depths -5 to 60 in steps of 1/8, some behind
// the eye: every tenth splat repeats its predecessor's depth, so ties must keep input order.
Scene randomScene(std::size_t count, std::uint32_t seed) {
  return test::randomSplats({.seed = seed, .count = int(count), .image = {96, 64}, .nearDepth = 0.5,
                             .depth = {-5.0, 65.0}, .depthStep = 0.125, .tieEvery = 10});
}

// What prepareDrawOrder returned before the radix sort: every visible splat in input order,
// std::sort with the index as the tie-break for `over`, stable partitions for the rest.
DrawOrder definition(const Scene& scene, const PrimitiveSettings& settings, Composite composite, bool showK, double maxPoint) {
  DrawOrder order;
  order.frame = makePrimitiveFrame(scene, settings);
  const View& view = order.frame.view;
  for (std::size_t i = 0; i < scene.splats.size(); ++i) {
    const ProjectedSplat p = projectSplat(order.frame, scene, i);
    if (!p.visible) continue;
    const bool centreOnScreen = p.centerPx.x >= kCentreMargin && p.centerPx.x <= view.width - kCentreMargin &&
                                p.centerPx.y >= kCentreMargin && p.centerPx.y <= view.height - kCentreMargin;
    order.entries.push_back({p.depth, std::uint32_t(i), centreOnScreen && 2.0 * p.coverPx <= maxPoint ? DrawPath::Point : DrawPath::Quad,
                             showK && atKDistance(p.depth, p.k, scene.spacing * p.k / order.frame.k)});
  }
  auto& e = order.entries;
  if (composite == Composite::Over)
    std::sort(e.begin(), e.end(), [](const DrawOrderEntry& a, const DrawOrderEntry& b) {
      return a.depth != b.depth ? a.depth > b.depth : a.index < b.index;
    });
  else
    std::stable_partition(e.begin(), e.end(), [](const DrawOrderEntry& a) { return a.path == DrawPath::Point; });
  if (showK) std::stable_partition(e.begin(), e.end(), [](const DrawOrderEntry& a) { return !a.atK; });
  return order;
}

TEST(PrepareDrawOrder, EqualsTheDefinitionForEveryCompositeWithAndWithoutK) {
  Scene scene = randomScene(250000, 7);  // several projection threads
  scene.spacing = 0.05;                  // k near the middle of the depth range
  const PrimitiveSettings settings{AAMode::Swan, FootprintMode::Plane, KernelType::Gaussian};
  DrawOrder reused;
  DrawOrderScratch scratch;
  for (Composite composite : {Composite::Over, Composite::Xray})
    for (bool showK : {false, true}) {
      SCOPED_TRACE(std::string(toString(composite)) + (showK ? ", show k" : ""));
      // 12 px: some splats take the quad path for their size, and the border for their centre.
      const DrawOrder want = definition(scene, settings, composite, showK, 12.0);
      ASSERT_GT(want.entries.size(), 50000u);
      // Each depth is the splat's distance along the view direction, as computed here.
      for (const DrawOrderEntry& e : want.entries)
        ASSERT_EQ(e.depth, glm::dot(scene.splats[e.index].position - want.frame.view.eye, want.frame.view.forward))
            << "splat " << e.index;
      if (showK) {
        ASSERT_TRUE(std::any_of(want.entries.begin(), want.entries.end(), [](auto& e) { return e.atK; }));
      }
      expectSameOrder(prepareDrawOrder(scene, settings, composite, showK, 12.0).entries, want.entries);
      prepareDrawOrder(scene, settings, composite, showK, 12.0, reused, scratch);
      expectSameOrder(reused.entries, want.entries);
    }
  // An empty scene, and one whose splats are all behind the eye, draw nothing.
  Scene empty = randomScene(0, 1);
  for (Composite composite : {Composite::Over, Composite::Xray}) {
    EXPECT_TRUE(prepareDrawOrder(empty, settings, composite, true, 12.0).entries.empty());
    Scene behind = randomScene(1000, 2);
    for (Splat& splat : behind.splats) splat.position.z = -1.0;
    prepareDrawOrder(behind, settings, composite, false, 12.0, reused, scratch);
    EXPECT_TRUE(reused.entries.empty());
  }
  // Storage left from a larger scene serves a smaller one.
  const Scene small = randomScene(1000, 8);
  prepareDrawOrder(small, settings, Composite::Over, false, 255.0, reused, scratch);
  expectSameOrder(reused.entries, definition(small, settings, Composite::Over, false, 255.0).entries);
}

TEST(DrawOrderCache, HitsOnAnUnchangedCameraAndMissesWhenAnInputChanges) {
  Scene scene = randomScene(60000, 9);
  PrimitiveSettings settings{AAMode::Swan, FootprintMode::Plane, KernelType::Gaussian};
  DrawOrderCache cache;
  EXPECT_FALSE(cache.lastWasHit());
  auto get = [&] { return cache.get(scene, settings, Composite::Over, false, 255.0); };
  auto expectCurrent = [&](const DrawOrder& got) {
    expectSameOrder(got.entries, prepareDrawOrder(scene, settings, Composite::Over, false, 255.0).entries);
  };
  expectCurrent(get());
  EXPECT_FALSE(cache.lastWasHit()) << "the first call prepares";
  expectCurrent(get());
  EXPECT_TRUE(cache.lastWasHit()) << "an unchanged camera and scene";

  scene.camera.eye.x += 0.5;  // the camera moves: the order changes
  const DrawOrder& moved = get();
  EXPECT_FALSE(cache.lastWasHit()) << "after a camera move";
  expectCurrent(moved);
  get();
  EXPECT_TRUE(cache.lastWasHit());

  settings.aa = AAMode::None;
  get();
  EXPECT_FALSE(cache.lastWasHit()) << "after a settings change";
  settings.filterScale = 2.0;
  get();
  EXPECT_FALSE(cache.lastWasHit()) << "after a filter scale change";

  cache.get(scene, settings, Composite::Xray, false, 255.0);
  EXPECT_FALSE(cache.lastWasHit()) << "after a composite change";
  cache.get(scene, settings, Composite::Xray, true, 255.0);
  EXPECT_FALSE(cache.lastWasHit()) << "after --show-k";
  cache.get(scene, settings, Composite::Xray, true, 64.0);
  EXPECT_FALSE(cache.lastWasHit()) << "after a point-size limit change";
  get();
  EXPECT_FALSE(cache.lastWasHit());

  scene.image = {64, 96};
  get();
  EXPECT_FALSE(cache.lastWasHit()) << "after an image size change";
  scene.camera.fovYDeg = 50.0;
  get();
  EXPECT_FALSE(cache.lastWasHit()) << "after a field-of-view change";
  scene.spacing = 0.25;
  get();
  EXPECT_FALSE(cache.lastWasHit()) << "after a spacing change (k moves)";

  scene.splats.pop_back();
  get();
  EXPECT_FALSE(cache.lastWasHit()) << "after a splat count change";
  scene.splats.back().position.z += 1.0;  // the last splat is among the sampled ones
  get();
  EXPECT_FALSE(cache.lastWasHit()) << "after moving a sampled splat";

  scene.splats[1].position.z += 7.0;  // not sampled: the documented case for invalidate()
  cache.invalidate();
  expectCurrent(get());
  EXPECT_FALSE(cache.lastWasHit()) << "after invalidate()";
  expectCurrent(get());
  EXPECT_TRUE(cache.lastWasHit());
}

TEST(DrawOrderCache, ADegenerateCameraThrowsAndLeavesNothingStale) {
  Scene scene = randomScene(1000, 10);
  const PrimitiveSettings settings{AAMode::Swan, FootprintMode::Plane, KernelType::Gaussian};
  DrawOrderCache cache;
  cache.get(scene, settings, Composite::Over, false, 255.0);
  const Camera good = scene.camera;
  scene.camera.target = scene.camera.eye;
  EXPECT_THROW(cache.get(scene, settings, Composite::Over, false, 255.0), Error);
  scene.camera = good;
  cache.get(scene, settings, Composite::Over, false, 255.0);
  EXPECT_FALSE(cache.lastWasHit()) << "a failed prepare must not leave the old order to hit on";
}

}  // namespace
}  // namespace psplat

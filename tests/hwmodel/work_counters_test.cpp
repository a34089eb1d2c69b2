// The work counters (hwmodel/work_counters.h) on the CPU: the counts against the trace's
// fragment stream and the simulation's own blend count, the compute policy's split into shaded
// and killed, the bytes from their documented record sizes, the per-tile statistics, the cost
// estimate, and the refusals. Their agreement with the devices is tests/engine/
// work_counters_device_test.cpp's.
#include <gtest/gtest.h>

#include <numeric>

#include "hwmodel/compute_model.h"
#include "hwmodel/work_counters.h"
#include "model/error.h"
#include "tests/common/random_scenes.h"
#include "tests/common/small_checkerboard.h"

namespace psplat::test {
namespace {

hw::SplatUnitConfig modelOnly() {
  hw::SplatUnitConfig config;
  config.reference = false;
  return config;
}

std::vector<std::pair<Scene, std::string>> scenes() {
  Scene xray = smallCheckerboard();
  xray.composite = Composite::Xray;
  return {{smallCheckerboard(), "small checkerboard"},
          {xray, "xray"},
          {randomSplats({.seed = 5, .count = 300}), "random spheres"},
          {randomSplats({.seed = 6, .count = 200, .ellipsoids = true}), "random ellipsoids"}};
}

TEST(WorkCounters, RasterCountsAreTheTracesFragmentsAndTheSimulationsBlends) {
  for (const auto& [scene, what] : scenes()) {
    const hw::SplatUnitConfig config = modelOnly();
    const hw::DrawList list = hw::prepareDrawList(scene, false, config.maxPointSize);
    const hw::SimulationResult result = hw::simulate(list, scene.kernel.type, hw::blendOperatorFor(scene.composite), config);
    hw::WorkCounterOptions options;
    options.tileSize = 8;
    const hw::WorkCounters c = hw::countWork(list, config, options, {result.modelFragments, 0});
    std::uint64_t traced = 0, kept = 0, pairs = 0;
    std::vector<std::uint64_t> perTile(c.perTile.fragments.size(), 0);
    hw::traceFragments(list, scene.kernel.type, config, 8,
                       [&](std::uint32_t tx, std::uint32_t ty, const std::vector<hw::TraceFragment>& fragments) {
                         perTile[ty * c.perTile.tilesX + tx] = fragments.size();
                         traced += fragments.size();
                         std::uint32_t last = ~0u;
                         for (const hw::TraceFragment& f : fragments) {
                           kept += f.alpha >= 0.0f;
                           pairs += f.drawIndex != last;
                           last = f.drawIndex;
                           EXPECT_EQ(f.x / 8, tx);
                           EXPECT_EQ(f.y / 8, ty);
                         }
                       });
    EXPECT_GT(c.fragmentsGenerated, 0u) << what;
    EXPECT_EQ(c.fragmentsGenerated, traced) << what;
    EXPECT_EQ(c.fragmentsShaded, c.fragmentsGenerated) << what;  // no early termination in a blend unit
    EXPECT_EQ(c.fragmentsKilledEt, 0u) << what;
    EXPECT_EQ(c.fragmentsBlended, kept) << what;  // the trace's undiscarded fragments are the ones the model blended
    EXPECT_EQ(c.tilePairs, pairs) << what;
    EXPECT_EQ(c.perTile.fragments, perTile) << what;
    EXPECT_EQ(c.splatsSetUp, list.items.size()) << what;
    EXPECT_EQ(std::accumulate(c.perTile.histogram.begin(), c.perTile.histogram.end(), std::uint64_t(0)),
              c.perTile.fragments.size()) << what;
    EXPECT_EQ(c.perTile.max, *std::max_element(perTile.begin(), perTile.end())) << what;
    EXPECT_DOUBLE_EQ(c.perTile.mean, double(traced) / double(perTile.size())) << what;
  }
}

TEST(WorkCounters, ComputeFragmentsSplitIntoShadedAndWhatEarlyTerminationKilled) {
  Scene scene = randomSplats({.seed = 7, .count = 400});
  for (auto& s : scene.splats) s.alpha = 1.0f;
  for (Composite composite : {Composite::Under, Composite::Over}) {
    scene.composite = composite;
    const hw::SplatUnitConfig config = modelOnly();
    const hw::DrawList list = hw::prepareDrawList(scene, false, config.maxPointSize);
    hw::ComputeCounters device;
    const hw::SimulationResult r = hw::simulateCompute(list, scene.kernel.type, hw::binary32Format(), config, &device);
    hw::WorkCounterOptions options;
    options.compute = true;
    const hw::WorkCounters c = hw::countWork(list, config, options, {r.modelFragments, device.skippedEvaluations});
    const hw::WorkCounters raster = hw::countWork(list, config, {}, {r.modelFragments, 0});
    EXPECT_EQ(c.fragmentsKilledEt, device.skippedEvaluations) << toString(composite);
    EXPECT_EQ(c.fragmentsShaded + c.fragmentsKilledEt, c.fragmentsGenerated) << toString(composite);
    // Every pixel of a touched bin evaluates the entry: more than the coverage holds.
    EXPECT_GT(c.fragmentsGenerated, raster.fragmentsGenerated) << toString(composite);
    EXPECT_GE(c.binEntries, c.tilePairs) << toString(composite);
    EXPECT_EQ(c.bytes.blend, 0u);  // the compute backend accumulates in registers
    if (composite == Composite::Under) {
      EXPECT_GT(c.fragmentsKilledEt, c.fragmentsGenerated / 10);
    } else {
      EXPECT_EQ(c.fragmentsKilledEt, 0u);
    }
  }
}

// One splat of 4x4 pixels inside one 16x16 tile: every byte from the documented record sizes.
TEST(WorkCounters, BytesFetchedFollowTheDocumentedRecordSizes) {
  Scene scene = smallCheckerboard();
  scene.splats.resize(1);
  scene.splats[0].position = {0.0, 0.0, 5.0};
  scene.splats[0].radius = 0.05f;
  scene.camera.eye = {0, 0, 0}, scene.camera.target = {0, 0, 1}, scene.camera.up = {0, 1, 0};
  hw::SplatUnitConfig config = modelOnly();
  config.formats = {hw::unormFormat(8), hw::unormFormat(8), hw::unormFormat(8), hw::unormFormat(16)};
  const hw::DrawList list = hw::prepareDrawList(scene, false, config.maxPointSize);
  hw::WorkCounterOptions options;
  options.sortKeyBits = 12;
  options.tileSize = 64;
  const hw::WorkCounters c = hw::countWork(list, config, options, {10, 0});
  ASSERT_EQ(c.fragmentsGenerated, 16u);
  EXPECT_EQ(c.tilePairs, 1u);
  EXPECT_EQ(c.sortPasses, 2);
  EXPECT_EQ(c.bytes.vertex, 32u);                  // one GpuSplat
  EXPECT_EQ(c.bytes.sort, 2u * (2 + 4));           // two 8-bit digit passes over a 2-byte key and its index
  EXPECT_EQ(c.bytes.binning, 4u);                  // one tile entry
  EXPECT_EQ(c.bytes.fragment, 32u + 16u * 2 * 4);  // the set-up record, two fp32 table entries a fragment
  EXPECT_EQ(c.bytes.blend, 10u * 5);               // three unorm8 channels and a unorm16 alpha per blend
  EXPECT_EQ(c.bytes.total(), 32u + 12 + 4 + 160 + 50);
}

TEST(WorkCounters, TheCostEstimateIsTheCountsTimesTheTable) {
  hw::WorkCounters c;
  c.splatsSetUp = 10, c.sortPasses = 3, c.fragmentsGenerated = 100, c.fragmentsShaded = 90, c.fragmentsBlended = 50;
  c.bytes.vertex = 1000;
  hw::CostTable t;
  t.setup = {1, 10}, t.sortKey = {2, 20}, t.alphaEval = {3, 30}, t.blend = {4, 40}, t.compare = {5, 50},
  t.byteFetched = {0.5, 1};
  const hw::CostEstimate e = hw::estimateCost(c, t);
  EXPECT_EQ(e.sortKeys, 30u);
  EXPECT_DOUBLE_EQ(e.timeNs, 10 * 1 + 30 * 2 + 90 * 3 + 50 * 4 + 100 * 5 + 1000 * 0.5);
  EXPECT_DOUBLE_EQ(e.energyPj, 10 * 10 + 30 * 20 + 90 * 30 + 50 * 40 + 100 * 50 + 1000 * 1);
  const hw::CostTable d = hw::defaultCostTable();
  EXPECT_DOUBLE_EQ(d.byteFetched.pj, 162.5);  // Horowitz's 1.3 nJ per 64-bit DRAM read
  EXPECT_NE(d.source.find("Horowitz"), std::string::npos);
}

TEST(WorkCounters, ATileSizeOrBinWidthOutOfRangeIsRefusedNamingIt) {
  const hw::DrawList list = hw::prepareDrawList(smallCheckerboard(), false, 255.0);
  hw::WorkCounterOptions options;
  options.tileSize = 0;
  try {
    hw::countWork(list, modelOnly(), options, {});
    FAIL() << "tile size 0 was accepted";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "the counters' tile size is 0 pixels; it must be 1 to 4096");
  }
  options.tileSize = 16;
  options.compute = true;
  options.binWidth = 3;
  try {
    hw::countWork(list, modelOnly(), options, {});
    FAIL() << "bin width 3 was accepted";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "the counters' bin width is 3; the compute backend's bins are 8, 4 or 2 wide");
  }
}

}  // namespace
}  // namespace psplat::test

// Early termination as hardware does it (threshold, transmittance format, granularity,
// latency) and split-and-merge compositing, on the small checkerboard composited front to back
// (alpha 0.7 squares seen at a grazing angle: most pixels become opaque, at different depths):
// what each knob does to the image against the float64 reference and to the counts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "hwmodel/compute_model.h"
#include "hwmodel/error_metrics.h"
#include "hwmodel/splat_unit.h"
#include "model/error.h"
#include "tests/common/small_checkerboard.h"

namespace psplat::hw {
namespace {

ChannelFormats all(const NumberFormat& f) { return {f, f, f, f}; }

Scene underScene() {
  Scene scene = test::smallCheckerboard();
  scene.composite = Composite::Under;
  return scene;
}

SimulationResult raster(const Scene& scene, const SplatUnitConfig& config) {
  const DrawList list = prepareDrawList(scene, false, config.maxPointSize);
  return simulate(list, scene.kernel.type, blendOperatorFor(scene.composite), config);
}

SimulationResult compute(const Scene& scene, const SplatUnitConfig& config) {
  const DrawList list = prepareDrawList(scene, false, config.maxPointSize);
  return simulateCompute(list, scene.kernel.type, binary32Format(), config);
}

double maxDifference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

SplatUnitConfig exactFp32() {
  SplatUnitConfig config;
  config.formats = all(binary32Format());
  return config;
}

// What termination leaves out of an `under` pixel is at most its transmittance at the stop times
// the brightest colour (1): below the threshold. float32 accumulation adds ~1e-6.
TEST(EarlyTermination, TheComputePolicysDefaultIsTheBackends2ToTheMinus10PerPixel) {
  const Scene scene = underScene();
  const SplatUnitConfig defaults;
  SplatUnitConfig spelled;
  spelled.earlyTermination.threshold = 0x1p-10;
  SplatUnitConfig off;
  off.earlyTermination.threshold = 0.0;
  const SimulationResult d = compute(scene, defaults), s = compute(scene, spelled), o = compute(scene, off);
  EXPECT_EQ(d.codes, s.codes);
  EXPECT_TRUE(d.et.terminates);
  EXPECT_GT(d.et.fragmentsKilledEt, 300u);
  EXPECT_EQ(d.et.fragmentsInFlightAfterStop, 0u);
  EXPECT_EQ(d.et.fragmentsBlended, d.modelFragments);
  // Termination only keeps fragments from the blend: together they are every fragment.
  EXPECT_FALSE(o.et.terminates);
  EXPECT_EQ(o.et.fragmentsKilledEt, 0u);
  EXPECT_EQ(d.et.fragmentsKilledEt + d.et.fragmentsBlended, o.et.fragmentsBlended);
  const double left = maxDifference(d.model, o.model);
  EXPECT_GT(left, 0.0);
  EXPECT_LE(left, 0x1p-10 + 1e-5);
}

TEST(EarlyTermination, TheBlendUnitTerminatesOnlyWhenGivenAThreshold) {
  const Scene scene = underScene();
  SplatUnitConfig config = exactFp32();
  const SimulationResult plain = raster(scene, config);
  EXPECT_FALSE(plain.et.terminates);
  EXPECT_EQ(plain.et.fragmentsKilledEt, 0u);
  EXPECT_EQ(plain.et.fragmentsBlended, plain.modelFragments);
  config.earlyTermination.threshold = 0x1p-10;
  const SimulationResult et = raster(scene, config);
  EXPECT_TRUE(et.et.terminates);
  EXPECT_GT(et.et.fragmentsKilledEt, 300u);
  EXPECT_EQ(et.et.fragmentsKilledEt + et.et.fragmentsBlended, plain.modelFragments);
  EXPECT_LE(maxDifference(et.model, plain.model), 0x1p-10 + 1e-5);
  // The blend unit's own arithmetic decides too: lavapipe's unorm16 blend behind the same test.
  SplatUnitConfig lavapipe;
  lavapipe.formats = all(unormFormat(16));
  lavapipe.policy = ArithmeticPolicy::Lavapipe;
  const SimulationResult l0 = raster(scene, lavapipe);
  lavapipe.earlyTermination.threshold = 0x1p-10;
  const SimulationResult l1 = raster(scene, lavapipe);
  EXPECT_GT(l1.et.fragmentsKilledEt, 0u);
  EXPECT_EQ(l1.et.fragmentsKilledEt + l1.et.fragmentsBlended, l0.modelFragments);
}

// A region stops when all of its pixels are done, so a coarser one stops later: it kills fewer
// fragments and stays nearer the reference (latency 0; every region nests in the next).
TEST(EarlyTermination, CoarserGranularityKillsFewerFragmentsAndErrsLess) {
  const Scene scene = underScene();
  SplatUnitConfig config = exactFp32();
  config.earlyTermination.threshold = 1.0 / 64;  // coarse, so that the granularities differ widely
  std::uint64_t killed = ~std::uint64_t(0);
  double error = 1.0;
  for (EtGranularity g : {EtGranularity::Pixel, EtGranularity::Quad, EtGranularity::Bin, EtGranularity::Tile}) {
    config.earlyTermination.granularity = g;
    const SimulationResult r = raster(scene, config);
    const double e = measureError(r).rmsError;
    EXPECT_LE(r.et.fragmentsKilledEt, killed) << toString(g);
    EXPECT_LE(e, error) << toString(g);
    error = e;
    killed = r.et.fragmentsKilledEt;
    if (g == EtGranularity::Quad) {
      EXPECT_GT(killed, 0u);
    }
  }
  config.earlyTermination.granularity = EtGranularity::Pixel;
  const std::uint64_t pixelKilled = raster(scene, config).et.fragmentsKilledEt;
  EXPECT_LT(killed, pixelKilled);  // tile < pixel
}

// Fragments in flight when the stop bit is set still blend: latency N lets through up to N of
// the tile's blends after each stop, so modelled savings without latency are an upper bound.
TEST(EarlyTermination, LatencyLetsFragmentsInFlightBlendAndCountsThem) {
  const Scene scene = underScene();
  SplatUnitConfig config = exactFp32();
  config.earlyTermination.threshold = 0x1p-10;
  const SimulationResult none = raster(scene, config);
  EXPECT_EQ(none.et.fragmentsInFlightAfterStop, 0u);
  std::uint64_t killed = none.et.fragmentsKilledEt;
  for (int latency : {8, 64, 512}) {
    config.earlyTermination.latency = latency;
    const SimulationResult r = raster(scene, config);
    EXPECT_GT(r.et.fragmentsInFlightAfterStop, 0u) << latency;
    EXPECT_LT(r.et.fragmentsKilledEt, killed) << latency;
    EXPECT_EQ(r.et.fragmentsKilledEt + r.et.fragmentsBlended, none.et.fragmentsKilledEt + none.et.fragmentsBlended);
    EXPECT_LE(measureError(r).maxAbsError, measureError(none).maxAbsError + 1e-9) << latency;
    killed = r.et.fragmentsKilledEt;
  }
}

// The decision reads the transmittance in its own format: in unorm8 a transmittance below
// 0.5/255 rounds to 0, below 2^-10, so pixels stop earlier and leave out up to 1/510.
TEST(EarlyTermination, ANarrowTransmittanceFormatStopsEarlierAndLeavesOutMore) {
  const Scene scene = underScene();
  SplatUnitConfig config = exactFp32();
  const SimulationResult off = raster(scene, config);
  config.earlyTermination.threshold = 0x1p-10;
  const SimulationResult fp32 = raster(scene, config);
  config.earlyTermination.format = unormFormat(8);
  const SimulationResult u8 = raster(scene, config);
  EXPECT_GT(u8.et.fragmentsKilledEt, fp32.et.fragmentsKilledEt);
  const double fp32Left = maxDifference(fp32.model, off.model), u8Left = maxDifference(u8.model, off.model);
  EXPECT_GT(u8Left, fp32Left);
  EXPECT_GT(u8Left, 0x1p-10);
  EXPECT_LE(u8Left, 0.5 / 255 + 1e-5);
  config.earlyTermination.format = binary16Format();  // fp16 resolves 2^-10 to 2^-20: nearly fp32
  const SimulationResult h = raster(scene, config);
  EXPECT_LE(maxDifference(h.model, off.model), 0x1p-10 + 1e-5);
}

TEST(EarlyTermination, OverAndXrayRefuseItNamingTheOperator) {
  Scene scene = test::smallCheckerboard();
  SplatUnitConfig config = exactFp32();
  config.earlyTermination.threshold = 0x1p-10;
  for (Composite c : {Composite::Over, Composite::Xray}) {
    scene.composite = c;
    try {
      raster(scene, config);
      ADD_FAILURE() << toString(c) << " was accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("early termination applies to front-to-back compositing (under), not"),
                std::string::npos) << e.what();
    }
  }
  // The compute policy's own termination applies to under only, and is no error with over.
  scene.composite = Composite::Over;
  EXPECT_FALSE(compute(scene, SplatUnitConfig{}).et.terminates);
  EXPECT_THROW(compute(scene, config), Error);
}

// A batch as long as any pixel's list is one merge into an empty total: the plain image.
TEST(Merge, OneBatchPerPixelInTheAccumulatorsFormatIsThePlainImage) {
  for (Composite c : {Composite::Over, Composite::Under}) {
    Scene scene = test::smallCheckerboard();
    scene.composite = c;
    SplatUnitConfig config;
    config.formats = all(parseNumberFormat("e5m6", "test"));
    const SimulationResult plain = raster(scene, config);
    config.merge = {1 << 20, config.formats[0]};
    const SimulationResult merged = raster(scene, config);
    EXPECT_EQ(merged.codes, plain.codes) << toString(c);
    EXPECT_EQ(merged.et.fragmentsBlended, plain.modelFragments);
    std::size_t covered = 0;
    for (std::size_t p = 0; p < plain.codes.size() / 4; ++p) covered += plain.codes[p * 4 + 3] != 0;
    EXPECT_GE(merged.et.merges, covered);
    EXPECT_LE(merged.et.merges, merged.codes.size() / 4);
  }
}

// Batches of 4 in unorm8 merged in fp32: each batch rounds only its own few blends, and on this
// scene the image comes nearer the reference (not on every scene: docs/hwmodel.md's table).
TEST(Merge, Fp32MergesOfUnorm8BatchesComeNearerTheReferenceAndCountTheMerges) {
  Scene scene = test::smallCheckerboard();
  SplatUnitConfig config;
  const SimulationResult plain = raster(scene, config);
  config.merge = parseMerge("4:fp32", "test");
  const SimulationResult merged = raster(scene, config);
  EXPECT_LT(measureError(merged).rmsError, measureError(plain).rmsError);
  EXPECT_GE(merged.et.merges * 4, merged.et.fragmentsBlended);
  EXPECT_LT(merged.et.merges * 2, merged.et.fragmentsBlended);
  SplatUnitConfig computePolicy;
  computePolicy.merge = config.merge;
  EXPECT_THROW(compute(scene, computePolicy), Error);
}

TEST(EtKnobs, ParseTheirValuesOrSayWhatIsWrongInOneSentence) {
  EXPECT_EQ(parseEtThreshold("0.0009765625", "--et-threshold"), 0x1p-10);
  EXPECT_EQ(parseEtGranularity("quad", "--et-granularity"), EtGranularity::Quad);
  EXPECT_EQ(parseEtLatency("32", "--et-latency"), 32);
  const Merge m = parseMerge("4:fp16", "--merge");
  EXPECT_EQ(m.batch, 4);
  EXPECT_EQ(m.format, binary16Format());
  EXPECT_EQ(toString(m), "4:fp16");
  const std::pair<std::function<void()>, std::string> cases[] = {
      {[] { parseEtThreshold("2", "--et-threshold"); }, "--et-threshold \"2\" is not a transmittance threshold"},
      {[] { parseEtThreshold("x", "--et-threshold"); }, "--et-threshold \"x\" is not a transmittance threshold"},
      {[] { parseEtGranularity("warp", "--et-granularity"); }, "--et-granularity \"warp\" is not a granularity"},
      {[] { parseEtLatency("-1", "--et-latency"); }, "--et-latency \"-1\" is not a latency"},
      {[] { parseMerge("4", "--merge"); }, "--merge \"4\" is not K:FORMAT"},
      {[] { parseMerge("0:fp16", "--merge"); }, "--merge \"0:fp16\" is not K:FORMAT"},
      {[] { parseMerge("4:fp99", "--merge"); }, "--merge's FORMAT \"fp99\" is not a number format"},
  };
  for (const auto& [call, message] : cases) {
    try {
      call();
      ADD_FAILURE() << message << ": accepted";
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()).rfind(message, 0), 0u) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    }
  }
}

}  // namespace
}  // namespace psplat::hw

// The pipeline's stages as knobs (hwmodel/stage_knobs.h): each default is today's image bit for
// bit, and each non-default value changes the image as the hardware it stands for would, judged
// against the float64 reference.
#include <gtest/gtest.h>

#include <cmath>

#include "core/footprint.h"
#include "hwmodel/compute_model.h"
#include "hwmodel/error_metrics.h"
#include "hwmodel/stage_model.h"
#include "tests/common/random_scenes.h"
#include "tests/common/small_checkerboard.h"

namespace psplat::hw {
namespace {

SplatUnitConfig fp32Config() {
  SplatUnitConfig c;
  c.formats = {binary32Format(), binary32Format(), binary32Format(), binary32Format()};
  return c;
}

SimulationResult run(const Scene& scene, const SplatUnitConfig& config) {
  const DrawList list = prepareDrawList(scene, false, config.maxPointSize);
  return simulate(list, scene.kernel.type, blendOperatorFor(scene.composite), config);
}

double errorLsb8(const Scene& scene, const SplatUnitConfig& config) { return measureError(run(scene, config)).maxErrorLsb8(); }

// Every knob spelled out at its default value draws today's codes, bit for bit, on the small
// checkerboard and on random ellipsoids (whose set-up is the conic's), in over, under and xray.
TEST(StageKnobs, EveryKnobAtItsDefaultValueDrawsTodaysCodesBitForBit) {
  std::vector<Scene> scenes;
  for (Composite c : {Composite::Over, Composite::Under, Composite::Xray}) {
    Scene board = test::smallCheckerboard();
    board.composite = c;
    scenes.push_back(board);
  }
  scenes.push_back(test::randomSplats({.seed = 6, .count = 200, .ellipsoids = true}));
  for (const Scene& scene : scenes) {
    SplatUnitConfig spelled;
    for (const auto& [key, value] : {std::pair<std::string, std::string>{"setup_format", "fp32"}, {"subpixel_bits", "8"},
                                     {"sort_key_bits", "64"}, {"sort_scope", "tile"}, {"alpha_eval", "table:4096"}})
      setStageKnob(spelled, key, value, key);
    EXPECT_EQ(run(scene, spelled).codes, run(scene, SplatUnitConfig{}).codes) << scene.name << " " << toString(scene.composite);
  }
}

// --setup-format: the vertex stage's centre is stored in the format (fp16 holds 1000.3 px as
// 1000.5, its spacing there being 0.5 px), and the image's error against the reference grows
// as the set-up loses bits: 16 fraction bits add nothing visible, fp16 and 2 fraction bits do.
TEST(StageKnobs, SetupFormatRoundsTheStoredCentreAndItsErrorGrowsAsBitsGo) {
  f32::SplatSetup s = f32::emptySetup();
  s.center = {1000.3f, -3.3f};
  s.radius = 2.3f;
  storeSetup(s, binary16Format());
  EXPECT_EQ(s.center.x, 1000.5f);
  EXPECT_EQ(s.center.y, float(-3.30078125));  // sign apart, to nearest in fp16
  storeSetup(s, parseSetupFormat("fixed2", "--setup-format"));
  EXPECT_EQ(s.center.y, -3.25f);
  EXPECT_EQ(s.radius, 2.25f);

  const Scene board = test::smallCheckerboard();
  SplatUnitConfig config = fp32Config();
  const double exact = errorLsb8(board, config);
  config.knobs.setupFormat = parseSetupFormat("fixed16", "--setup-format");
  EXPECT_LT(errorLsb8(board, config), exact + 0.05);
  config.knobs.setupFormat = parseSetupFormat("fixed2", "--setup-format");
  const double coarse = errorLsb8(board, config);
  EXPECT_GT(coarse, exact + 1.0);
  config.knobs.setupFormat = binary16Format();
  EXPECT_GT(errorLsb8(board, config), exact + 0.1);
}

// Two overlapping splats 0.5 apart in depth, green in front and red behind, with a third far
// splat in the next tile that stretches the frame's depth range to [10, 100]. A 2-bit global key
// puts the pair in one bucket, which keeps input order; a 2-bit key per tile (the tile's own
// range [10, 10.5]) tells them apart; the float64 key is the reference's order.
Scene sortScene(bool greenFirst) {
  Scene scene;
  scene.image = {64, 32};
  scene.camera.eye = {0, 0, 0};
  scene.camera.target = {0, 0, 1};
  scene.camera.up = {0, -1, 0};
  scene.camera.fovYDeg = 90.0;  // f = 16 px
  scene.aa = AAMode::None;
  Splat green, red, far;
  green.position = {-10.0, 0.0, 10.0};  // window x = 32 + 16 * (-10 / 10) = 16, in tile 0
  green.color = {0, 1, 0};
  green.alpha = 0.8f;
  green.radius = 2.0f;  // 3.2 px
  red = green;
  red.position = {-10.5, 0.0, 10.5};
  red.color = {1, 0, 0};
  red.radius = 2.1f;
  far.position = {50.0, 0.0, 100.0};  // window x = 32 + 8 = 40, in tile 1
  far.radius = 3.0f;
  scene.splats = greenFirst ? std::vector<Splat>{green, red, far} : std::vector<Splat>{red, green, far};
  return scene;
}

TEST(StageKnobs, SortKeyBitsKeepInputOrderInABucketAndATileScopeSeparatesWhatTheFrameMerges) {
  for (bool greenFirst : {true, false}) {
    const Scene scene = sortScene(greenFirst);
    const std::size_t pixel = (std::size_t(16) * 64 + 16) * 4;
    SplatUnitConfig config = fp32Config();
    const SimulationResult exact = run(scene, config);
    ASSERT_GT(exact.reference[pixel + 1], exact.reference[pixel]) << "green in front";
    EXPECT_LT(measureError(exact).maxErrorLsb8(), 0.01);
    config.knobs.sortKeyBits = 2;
    const SimulationResult global = run(scene, config);
    // One bucket: input order. Green first means red drawn over it: a visible sort error.
    if (greenFirst) {
      EXPECT_GT(global.model[pixel], global.model[pixel + 1]);
      EXPECT_GT(measureError(global).maxErrorLsb8(), 50.0);
    } else {
      EXPECT_EQ(global.codes, exact.codes);
    }
    config.knobs.sortScope = SortScope::Tile;
    EXPECT_EQ(run(scene, config).codes, exact.codes);
    // The compute policy sorts by the same key.
    SplatUnitConfig compute = fp32Config();
    compute.knobs.sortKeyBits = 2;
    const DrawList list = prepareDrawList(scene, false, 255.0);
    const SimulationResult c = simulateCompute(list, scene.kernel.type, binary32Format(), compute);
    EXPECT_EQ(c.model[pixel] > c.model[pixel + 1], greenFirst);
  }
  // xray does not sort: the key changes nothing.
  Scene xray = sortScene(true);
  xray.composite = Composite::Xray;
  SplatUnitConfig config = fp32Config();
  const SimulationResult exact = run(xray, config);
  config.knobs.sortKeyBits = 1;
  EXPECT_EQ(run(xray, config).codes, exact.codes);
}

// Under draws over's order reversed, ties too, as the engine's 64-bit key does: the small
// checkerboard, whose rows lie at equal depths, drawn front to back with a 24-bit key is the
// 64-bit key's image to within a hundredth of an 8-bit step (keeping equal keys in input order
// put overlapping squares of one row in the other order: 42 steps off).
TEST(StageKnobs, UnderDrawsTheLinearKeysOverOrderReversedTiesToo) {
  Scene scene = test::smallCheckerboard();
  scene.composite = Composite::Under;
  SplatUnitConfig config = fp32Config();
  const double exact = errorLsb8(scene, config);
  config.knobs.sortKeyBits = 24;
  EXPECT_LT(errorLsb8(scene, config), exact + 0.01);
  config.knobs.sortKeyBits = 2;
  EXPECT_GT(errorLsb8(scene, config), 1.0) << "a 2-bit key must still be visibly wrong";
}

// --alpha-eval: the piecewise-linear function is exact at its knots (u^2 = j/N), and each
// evaluation's error against the reference falls as it gets finer; the exact footprint lies
// within a tenth of an 8-bit step of the reference (whose own table rounds the rim).
TEST(StageKnobs, AlphaEvaluationsMatchTheFootprintAtTheirKnotsAndConvergeToTheReference) {
  const Scene scene0 = test::smallCheckerboard();
  const DrawList list = prepareDrawList(scene0, false, 255.0);
  SplatUnitConfig config;
  config.knobs.alphaEval = {AlphaEvalMode::Pwl, 4};
  FrameConstants frame;
  std::vector<float> table;
  modelAlphaStage(list, KernelType::Gaussian, config, frame, table);
  ASSERT_EQ(table.size(), 5u);
  EXPECT_EQ(evaluateFootprint(frame, table, 0.5f), float(footprintValue(KernelType::Gaussian, 0.5)));
  EXPECT_EQ(evaluateFootprint(frame, table, 0.0f), 1.0f);
  config.knobs.alphaEval = {AlphaEvalMode::Exact, 0};
  modelAlphaStage(list, KernelType::Cubic, config, frame, table);
  EXPECT_EQ(evaluateFootprint(frame, table, 0.3f), float(footprintValue(KernelType::Cubic, 0.3)));

  for (KernelType kernel : {KernelType::Gaussian, KernelType::Cubic}) {
    Scene scene = test::smallCheckerboard();
    scene.kernel.type = kernel;
    SplatUnitConfig c = fp32Config();
    const double base = errorLsb8(scene, c);
    double previous = INFINITY;
    for (int n : {2, 8, 64}) {
      c.knobs.alphaEval = {AlphaEvalMode::Pwl, n};
      const double e = errorLsb8(scene, c);
      EXPECT_LT(e, previous) << toString(kernel) << " pwl:" << n;
      previous = e;
    }
    c.knobs.alphaEval = {AlphaEvalMode::Table, 8};
    const double table8 = errorLsb8(scene, c);
    c.knobs.alphaEval = {AlphaEvalMode::Table, 64};
    EXPECT_LT(errorLsb8(scene, c), table8) << toString(kernel);
    EXPECT_GT(table8, base + 0.5) << toString(kernel);
    c.knobs.alphaEval = {AlphaEvalMode::Exact, 0};
    EXPECT_LT(errorLsb8(scene, c), base + 0.1) << toString(kernel);
  }
}

// Early termination's and merging's knobs are in the registry too (psplat tradeoff's sweep keys):
// each value set by name reads back as given, the defaults read back as setStageKnob takes them,
// and they are not pipeline stages, so the stats file's per-stage errors leave them out.
TEST(StageKnobs, EarlyTerminationAndMergingAreNamedKnobsThatReadBackAsGiven) {
  SplatUnitConfig config;
  EXPECT_EQ(stageKnobValue(config, "et_threshold"), "default");
  EXPECT_EQ(stageKnobValue(config, "merge"), "none");
  const std::pair<const char*, const char*> values[] = {{"et_threshold", "0.0009765625"}, {"et_format", "fp16"},
                                                        {"et_granularity", "quad"}, {"et_latency", "32"},
                                                        {"merge", "4:fp16"}};
  for (const auto& [key, value] : values) {
    EXPECT_TRUE(isKnob(key)) << key;
    EXPECT_FALSE(isStageKnob(key)) << key;
    setStageKnob(config, key, value, key);
    EXPECT_EQ(stageKnobValue(config, key), value) << key;
  }
  EXPECT_EQ(*config.earlyTermination.threshold, 0.0009765625);
  EXPECT_EQ(config.earlyTermination.format, binary16Format());
  EXPECT_EQ(config.earlyTermination.granularity, EtGranularity::Quad);
  EXPECT_EQ(config.earlyTermination.latency, 32);
  EXPECT_EQ(config.merge.batch, 4);
  EXPECT_TRUE(changedStageKnobs(config).empty());
  setStageKnob(config, "et_threshold", "default", "x");
  setStageKnob(config, "merge", "none", "x");
  EXPECT_FALSE(config.earlyTermination.threshold.has_value());
  EXPECT_FALSE(config.merge.enabled());
  EXPECT_EQ(knobKeys().size(), stageKnobKeys().size() + etKnobKeys().size());
  try {
    setStageKnob(config, "et_latency", "-1", "--sweep et_latency=-1: et_latency");
    ADD_FAILURE() << "a negative latency was taken";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "--sweep et_latency=-1: et_latency \"-1\" is not a latency: give a whole number of "
                                     "fragments, 0 or more");
  }
}

TEST(StageKnobs, BadValuesAreRefusedInOneSentenceNamingTheOptionAndTheValue) {
  auto message = [](auto&& f) {
    try {
      f();
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message([] { parseSetupFormat("unorm8", "--setup-format"); }),
            "--setup-format \"unorm8\" is not a set-up format: set-up values are pixel positions and sizes, beyond "
            "unorm's [0, 1]; give a minifloat (fp16, bf16, eXmY) or fixed point (fixedN, fixedI.F)");
  EXPECT_EQ(message([] { parseSortKeyBits("40", "--sort-key-bits"); }),
            "--sort-key-bits is \"40\"; it must be 1 to 32 (a linear depth key of that many bits) or 64 (the engine's "
            "float64 key, the default)");
  EXPECT_EQ(message([] { parseAlphaEval("pwl:0", "--alpha-eval"); }),
            "--alpha-eval is \"pwl:0\"; pwl:N takes 1 to 1048576 segments, as in pwl:16");
  EXPECT_EQ(message([] { parseSortScope("row", "--sort-scope"); }),
            "--sort-scope is \"row\"; it must be global (one order for the frame) or tile (one order per tile)");
  SplatUnitConfig c;
  EXPECT_EQ(message([&] { setStageKnob(c, "raster_order", "3", "--sweep raster_order=3"); }),
            "--sweep raster_order=3: \"raster_order\" is not a stage knob; they are setup_format, subpixel_bits, "
            "sort_key_bits, sort_scope, alpha_eval, et_threshold, et_format, et_granularity, et_latency and merge");
}

}  // namespace
}  // namespace psplat::hw

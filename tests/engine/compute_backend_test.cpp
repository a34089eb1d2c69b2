// The compute backend against the raster backend: the same splat primitive, the same pixels,
// the same draw order, so its rgba32f image equals the raster backend's within 1e-4
// (premultiplied, max abs; in practice bit for bit, since both blend in the same float32
// arithmetic) on the checkerboard, random splat sets in every compositing mode, AA scheme,
// footprint mapping and kernel shape, and the three data scenes; and the cases a tile renderer
// can get wrong: splats larger than a tile, across tile and image borders, 1e5 splats on one
// pixel, an empty scene. Front-to-back compositing with early termination stays within its
// stated bound of over. Validation layer on.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "app/headless.h"
#include "engine/compute_renderer.h"
#include "engine_fixture.h"
#include "hwmodel/advisor.h"
#include "hwmodel/compute_model.h"
#include "tests/common/random_scenes.h"
#include "tests/common/lavapipe.h"
#include "tests/common/scene_data.h"
#include "tests/common/run_psplat.h"
#include "tests/common/temp_folder.h"
#include "scenes/scene_loader.h"
#include "model/error.h"

using namespace psplat;
using namespace psplat::test;

namespace {

// Random splats with both draw paths (quads for splats wider than 255 px or centred off screen),
// alphas from 1e-4 to 1, radii over three decades (tests/common/random_scenes.h), at 96 x 64.
Scene randomScene(unsigned seed, int count = 1500) {
  return randomSplats({.seed = seed, .count = count, .image = {96, 64}, .depth = {0.5, 400.0}});
}

Scene randomEllipsoids(unsigned seed, int count) { return withRandomShapes(randomScene(seed, count), seed + 100); }


class ComputeBackend : public RenderTest {
 protected:
  // Both backends' rgba32f images of `scene` with its own settings.
  struct Pair {
    RenderResult raster, compute;
  };
  Pair renderBoth(const Scene& scene, RenderOptions options = {}) {
    options.format = TargetFormat::Rgba32f;
    options.footprint = scene.footprint;
    Pair p;
    options.backend = Backend::Raster;
    p.raster = render(scene, options);
    options.backend = Backend::Compute;
    p.compute = render(scene, options);
    return p;
  }
  // The acceptance: within 1e-4, premultiplied, max abs.
  void expectSameImage(const Scene& scene, const std::string& what, RenderOptions options = {}) {
    const Pair p = renderBoth(scene, options);
    EXPECT_EQ(p.raster.stats.splatsDrawn, p.compute.stats.splatsDrawn) << what;
    EXPECT_LE(maxAbsDifference(p.raster.image, p.compute.image), 1e-4) << what;
  }
};

TEST_F(ComputeBackend, CheckerboardEqualsRaster) {
  PSPLAT_SKIP_UNLESS_LAVAPIPE();
  for (Composite composite : {Composite::Over, Composite::Under, Composite::Xray}) {
    Scene scene = loadScene("checkerboard");
    scene.image = {128, 96};
    scene.composite = composite;
    const Pair p = renderBoth(scene);
    EXPECT_GT(channelSum(p.compute.image, 3), 100.0);  // it drew something
    // Under terminates early; its own bound is tested below against a run that does not.
    EXPECT_LE(maxAbsDifference(p.raster.image, p.compute.image),
              composite == Composite::Under ? PSPLAT_UNDER_TERMINATION : 1e-4)
        << toString(composite);
  }
}

TEST_F(ComputeBackend, RandomSplatsEqualRasterInEveryCompositeSchemeAndMapping) {
  PSPLAT_SKIP_UNLESS_LAVAPIPE();
  for (bool ellipsoids : {false, true})
    for (FootprintMode mapping : {FootprintMode::Plane, FootprintMode::Ray, FootprintMode::Exact})
      for (AAMode aa : {AAMode::None, AAMode::Swan, AAMode::Ewa, AAMode::Mip}) {
        Scene scene = ellipsoids ? randomEllipsoids(4, 400) : randomScene(4, 600);
        scene.aa = aa;
        scene.footprint = mapping;
        for (Composite composite : {Composite::Over, Composite::Xray}) {
          scene.composite = composite;
          expectSameImage(scene, scene.name + " " + toString(mapping) + " " + toString(aa) + " " + toString(composite));
        }
      }
}

TEST_F(ComputeBackend, BothKernelsAndBothPathsEqualRaster) {
  PSPLAT_SKIP_UNLESS_LAVAPIPE();
  for (KernelType kernel : {KernelType::Gaussian, KernelType::Cubic}) {
    Scene scene = randomScene(7);
    scene.kernel.type = kernel;
    RenderOptions options;
    const Pair p = renderBoth(scene, options);
    EXPECT_GT(p.compute.stats.quadPath, 20u);
    EXPECT_GT(p.compute.stats.pointPath, 1000u);
    EXPECT_LE(maxAbsDifference(p.raster.image, p.compute.image), 1e-4) << toString(kernel);
  }
}

TEST_F(ComputeBackend, UnderWithoutTerminationEqualsRasterUnder) {
  PSPLAT_SKIP_UNLESS_LAVAPIPE();
  // Alphas of at most 0.01: no pixel of these 600 splats comes near opacity, so none
  // terminates, and the two backends' front-to-back blends agree term for term.
  Scene scene = randomScene(5, 600);
  for (Splat& s : scene.splats) s.alpha = std::min(s.alpha, 0.01f);
  scene.composite = Composite::Under;
  const Pair p = renderBoth(scene);
  EXPECT_EQ(p.compute.stats.skippedEvaluations, 0u);
  EXPECT_LE(maxAbsDifference(p.raster.image, p.compute.image), 1e-4);
}

TEST_F(ComputeBackend, UnderStaysWithinTheTerminationBoundOfOver) {
  // Opaque splats stacked deep: most pixels terminate, and what they leave out is bounded by
  // their transmittance at the stop, below PSPLAT_UNDER_TERMINATION.
  Scene scene = randomScene(6, 3000);
  for (Splat& s : scene.splats) s.alpha = 0.3f + 0.7f * s.alpha;
  RenderOptions options;
  options.format = TargetFormat::Rgba32f;
  options.backend = Backend::Compute;
  options.composite = Composite::Over;
  const RenderResult over = render(scene, options);
  options.composite = Composite::Under;
  const RenderResult under = render(scene, options);
  EXPECT_GT(under.stats.skippedEvaluations, under.stats.pixelEvaluations / 10);
  // The bound plus float32 rounding of two orders of summation.
  EXPECT_LE(maxAbsDifference(over.image, under.image), PSPLAT_UNDER_TERMINATION + 1e-5);
}

TEST_F(ComputeBackend, SplatsLargerThanATileAndAcrossTileAndImageBorders) {
  PSPLAT_SKIP_UNLESS_LAVAPIPE();
  // 70 x 45 is a multiple of no tile size. At depth 10 to 11 with focal 22.5 px, radius r
  // covers 2.25 r px: 1 to 45 px in radius, centres on and beyond every border.
  Scene scene = randomSplats({.seed = 11, .count = 300, .image = {70, 45}, .fovYDeg = 90.0, .depth = {10.0, 1.0},
                              .offAxis = {2.0, 1.3}, .log10Alpha = {std::log10(0.05), std::log10(11.0)},
                              .smallFraction = 1.0, .log10Radius = {std::log10(0.5), std::log10(40.0)}});
  scene.aa = AAMode::None;
  for (int tile : {0, 1, 4, 16, 32}) {
    RenderOptions options;
    options.tileSize = tile;
    expectSameImage(scene, "tile " + std::to_string(tile), options);
  }
}

TEST_F(ComputeBackend, HundredThousandSplatsOnOnePixel) {
  PSPLAT_SKIP_UNLESS_LAVAPIPE();
  Scene scene = hundredThousandOnOnePixel();
  for (Composite composite : {Composite::Over, Composite::Xray}) {
    scene.composite = composite;
    const Pair p = renderBoth(scene);
    EXPECT_GT(pixel(p.compute.image, 8, 8, 3), 0.5f) << toString(composite);  // they all landed
    EXPECT_EQ(pixel(p.compute.image, 8, 8, 3), pixel(p.raster.image, 8, 8, 3)) << toString(composite);
    EXPECT_EQ(pixel(p.compute.image, 8, 8, 0), pixel(p.raster.image, 8, 8, 0)) << toString(composite);
    EXPECT_LE(maxAbsDifference(p.raster.image, p.compute.image), 1e-4) << toString(composite);
  }
}

TEST_F(ComputeBackend, EmptySceneIsTransparentBlack) {
  Scene scene = axisScene(40, 30);
  RenderOptions options;
  options.format = TargetFormat::Rgba32f;
  options.backend = Backend::Compute;
  const RenderResult r = render(scene, options);
  EXPECT_EQ(r.stats.splatsDrawn, 0u);
  EXPECT_EQ(*std::max_element(r.image.rgba.begin(), r.image.rgba.end()), 0.0f);
  // And a scene whose every splat is culled (behind the eye).
  Splat behind;
  behind.position = {0, 0, -5};
  behind.radius = 1.0f;
  scene.splats.push_back(behind);
  const RenderResult culled = render(scene, options);
  EXPECT_EQ(culled.stats.splatsDrawn, 0u);
  EXPECT_EQ(*std::max_element(culled.image.rgba.begin(), culled.image.rgba.end()), 0.0f);
}

// A static camera redraws from the prepare it kept: the same image, bit for bit, as its first
// frame and as a fresh renderer's; a moved camera or changed settings prepare again.
TEST_F(ComputeBackend, StaticViewRedrawsWithoutPreparingAgain) {
  const Scene scene = randomScene(8);
  RenderSettings settings;
  settings.backend = Backend::Compute;
  HeadlessTarget target(sharedContext(), TargetFormat::Rgba32f, {scene.image.width, scene.image.height});
  ComputeSplatRenderer renderer(sharedContext(), VK_FORMAT_R32G32B32A32_SFLOAT);
  const FrameStats first = renderer.prepare(scene, settings);
  target.draw(renderer);
  const ImageData firstImage = target.readback();
  EXPECT_GT(channelSum(firstImage, 3), 10.0);

  const FrameStats again = renderer.prepare(scene, settings);
  target.draw(renderer);
  const ImageData redrawn = target.readback();
  EXPECT_FALSE(first.reusedPrepare);
  EXPECT_TRUE(again.reusedPrepare);
  EXPECT_EQ(again.splatsDrawn, first.splatsDrawn);
  EXPECT_EQ(redrawn.raw, firstImage.raw) << "the redrawn frame differs from the first";
  {
    ComputeSplatRenderer fresh(sharedContext(), VK_FORMAT_R32G32B32A32_SFLOAT);
    EXPECT_FALSE(fresh.prepare(scene, settings).reusedPrepare);
    target.draw(fresh);
    EXPECT_EQ(target.readback().raw, redrawn.raw) << "the redrawn frame differs from a fresh renderer's";
  }

  Scene moved = scene;
  moved.camera.eye.x += 0.01;
  EXPECT_FALSE(renderer.prepare(moved, settings).reusedPrepare);
  settings.aa = AAMode::None;
  EXPECT_FALSE(renderer.prepare(moved, settings).reusedPrepare);
}

TEST_F(ComputeBackend, DataScenesEqualRaster) {
  PSPLAT_SKIP_UNLESS_LAVAPIPE();
  std::string missing;
  for (const char* name : {"head_ct.json", "confocal_nuclei.json", "terrain.json"}) {
    if (const std::string file = missingSceneData(name); !file.empty()) {
      missing += (missing.empty() ? "" : ", ") + file;
      continue;
    }
    Scene scene = loadScene(std::string(PSPLAT_SOURCE_DIR) + "/scenes/" + name);
    scene.image = {96, 96};
    expectSameImage(scene, name);
  }
  if (!missing.empty()) GTEST_SKIP() << "data scenes not compared, their data not found: " << missing;
}

// The hardware model's compute policy: core/composite.glsl compiled as C++ reproduces the
// compute backend's read-back bit for bit, in every target format, for every composite.
hw::TargetComparison compareComputeModel(const Scene& scene, const char* format, TargetFormat target) {
  hw::SplatUnitConfig config;
  config.maxPointSize = sharedContext().maxPointSize();
  config.reference = false;
  const hw::DrawList list = hw::prepareDrawList(scene, false, config.maxPointSize);
  const hw::NumberFormat f = hw::parseNumberFormat(format, "test");
  const hw::SimulationResult model = hw::simulateCompute(list, scene.kernel.type, f, config);
  RenderOptions options;
  options.format = target;
  options.backend = Backend::Compute;
  const RenderResult gpu = renderScene(sharedContext(), scene, options);
  return hw::compareWithReadback(model, gpu.image.raw, int(bytesPerPixel(target) / 4), {f, f, f, f});
}

TEST_F(ComputeBackend, HardwareModelComputePolicyMatchesEveryBit) {
  PSPLAT_SKIP_UNLESS_LAVAPIPE();
  struct Target {
    const char* format;
    TargetFormat target;
  };
  for (const Target& t : {Target{"unorm8", TargetFormat::Rgba8}, Target{"unorm16", TargetFormat::Rgba16},
                          Target{"fp16", TargetFormat::Rgba16f}, Target{"fp32", TargetFormat::Rgba32f}}) {
    Scene checkerboard = loadScene("checkerboard");
    checkerboard.image = {128, 96};
    for (Composite composite : {Composite::Over, Composite::Under, Composite::Xray}) {
      checkerboard.composite = composite;
      const hw::TargetComparison cmp = compareComputeModel(checkerboard, t.format, t.target);
      EXPECT_EQ(cmp.mismatchedPixels, 0u) << t.format << " checkerboard " << toString(composite) << ": first at pixel "
                                          << cmp.firstMismatch << ", max diff " << cmp.maxLsbDiff;
    }
    Scene ellipsoids = randomEllipsoids(9, 400);
    ellipsoids.footprint = FootprintMode::Exact;
    ellipsoids.composite = Composite::Under;
    EXPECT_EQ(compareComputeModel(ellipsoids, t.format, t.target).mismatchedPixels, 0u) << t.format << " ellipsoids";
  }
}

TEST_F(ComputeBackend, ViewDependentColourMatchesTheComputePolicyEveryBit) {
  PSPLAT_SKIP_UNLESS_LAVAPIPE();
  // The CPU set-up's float32 harmonics (the records' colours) are the model's, capped or not.
  for (std::uint32_t cap : {3u, 2u, 0u}) {
    Scene scene = test::withRandomSh(randomEllipsoids(11, 400), 3, 23);
    scene.maxShDegree = cap;
    for (Composite composite : {Composite::Over, Composite::Under}) {
      scene.composite = composite;
      const hw::TargetComparison cmp = compareComputeModel(scene, "fp32", TargetFormat::Rgba32f);
      EXPECT_EQ(cmp.mismatchedPixels, 0u) << "degree " << cap << " " << toString(composite) << ": first at pixel "
                                           << cmp.firstMismatch << ", max diff " << cmp.maxLsbDiff;
    }
  }
}

TEST_F(ComputeBackend, HardwareModelComputePolicyCanFail) {
  // The comparison sees a difference: the raster backend's rgba8 image (blended in 8 bits at
  // every fragment) is not the compute backend's (rounded once).
  Scene scene = randomScene(3);
  hw::SplatUnitConfig config;
  config.maxPointSize = sharedContext().maxPointSize();
  config.reference = false;
  const hw::DrawList list = hw::prepareDrawList(scene, false, config.maxPointSize);
  const hw::SimulationResult model = hw::simulateCompute(list, scene.kernel.type, hw::unormFormat(8), config);
  RenderOptions options;
  options.format = TargetFormat::Rgba8;
  const RenderResult raster = renderScene(sharedContext(), scene, options);
  EXPECT_GT(hw::compareWithReadback(model, raster.image.raw, 1, {hw::unormFormat(8), hw::unormFormat(8),
                                                                   hw::unormFormat(8), hw::unormFormat(8)})
                .mismatchedPixels,
            100u);
}

TEST(ComputeBackendCli, BadBackendIsOneSentenceNamingOptionAndValue) {
  for (const std::string& command :
       {"render checkerboard -o " + tempPath("never.png"), std::string("bench --splats 10")}) {
    const Outcome out = runPsplat(command + " --backend bogus");
    EXPECT_EQ(out.exitCode, 2) << out.output;
    EXPECT_NE(out.output.find("--backend is \"bogus\"; it must be raster or compute"), std::string::npos) << out.output;
  }
}

TEST(ComputeBackendScene, RenderBackendFieldChoosesTheBackendAndRefusesOthers) {
  nlohmann::json doc = {{"generator", {{"type", "checkerboard"}}}, {"render", {{"backend", "compute"}}}};
  EXPECT_EQ(parseSceneJson(doc, "scene.json", ".").backend, Backend::Compute);
  doc["render"]["backend"] = "bogus";
  try {
    parseSceneJson(doc, "scene.json", ".");
    ADD_FAILURE() << "a bogus backend was accepted";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("render.backend"), std::string::npos) << message;
    EXPECT_NE(message.find("\"bogus\"; it must be raster or compute"), std::string::npos) << message;
  }
}

TEST(ComputeBackendCli, HwComparesTheComputeBackendBitForBit) {
  PSPLAT_SKIP_UNLESS_LAVAPIPE();
  for (const char* format : {"unorm8", "fp32"}) {
    const Outcome out =
        runPsplat(std::string("hw checkerboard --size 96x64 --policy compute --accum ") + format + " --compare-gpu");
    EXPECT_EQ(out.exitCode, 0) << out.output;
    EXPECT_NE(out.output.find("gpu_mismatched_pixels 0"), std::string::npos) << out.output;
  }
}

}  // namespace

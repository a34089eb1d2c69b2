// The hardware model against the Vulkan device's read-back, bit for bit: the acceptance of the
// lavapipe policy. Random splat sets exercise both draw paths (points, and quads for splats
// wider than 255 px or centred off screen), alphas down to 1e-4, both compositing modes and
// all four target formats; the checkerboard is the paper's Fig. 7. Validation layer on.
#include <gtest/gtest.h>

#include <filesystem>

#include "app/render.h"
#include "hwmodel/advisor.h"
#include "scenes/scene_loader.h"
#include "tests/common/lavapipe.h"
#include "tests/common/random_scenes.h"
#include "tests/common/scene_data.h"

namespace psplat::hw {
namespace {

Context& context() {
  static std::unique_ptr<Context> ctx = [] {
    ContextOptions options = contextOptionsFromEnvironment();  // PSPLAT_DEVICE: the device ctest pins
    options.validation = true;
    return Context::create(options);
  }();
  return *ctx;
}

// Random splats (tests/common/random_scenes.h) at 96 x 64, depths to 400.5. Centres up to 1.2x
// the half-width of the view: some lie off screen (the quad path).
Scene randomScene(unsigned seed) {
  return test::randomSplats({.seed = seed, .count = 1500, .image = {96, 64}, .depth = {0.5, 400.0}});
}

struct Case {
  const char* format;
  TargetFormat target;
};

class GpuCompare : public ::testing::TestWithParam<Case> {};

TargetComparison compare(const Scene& scene, const Case& c, ArithmeticPolicy policy = ArithmeticPolicy::Lavapipe) {
  SplatUnitConfig config;
  const NumberFormat f = parseNumberFormat(c.format, "test");
  config.formats = {f, f, f, f};
  config.policy = policy;
  config.maxPointSize = context().maxPointSize();
  const DrawList list = prepareDrawList(scene, false, config.maxPointSize);
  const SimulationResult model = simulate(list, scene.kernel.type, blendOperatorFor(scene.composite), config);
  RenderOptions options;
  options.format = c.target;
  options.footprint = scene.footprint;
  const RenderResult gpu = renderScene(context(), scene, options);
  EXPECT_TRUE(context().validationMessages().empty());
  return compareWithReadback(model, gpu.image.raw, int(bytesPerPixel(c.target) / 4), config.formats);
}

// The model of `modelScene` against the device's image of `gpuScene`.
TargetComparison compareModelOf(const Scene& modelScene, const Scene& gpuScene, const Case& c) {
  SplatUnitConfig config;
  const NumberFormat f = parseNumberFormat(c.format, "test");
  config.formats = {f, f, f, f};
  config.policy = ArithmeticPolicy::Lavapipe;
  config.maxPointSize = context().maxPointSize();
  config.reference = false;
  const SimulationResult model = simulate(prepareDrawList(modelScene, false, config.maxPointSize),
                                          modelScene.kernel.type, blendOperatorFor(modelScene.composite), config);
  RenderOptions options;
  options.format = c.target;
  options.footprint = gpuScene.footprint;
  const RenderResult gpu = renderScene(context(), gpuScene, options);
  return compareWithReadback(model, gpu.image.raw, int(bytesPerPixel(c.target) / 4), config.formats);
}

TEST_P(GpuCompare, RandomSplatsMatchEveryBit) {
  PSPLAT_SKIP_UNLESS_LAVAPIPE();
  for (unsigned seed : {1u, 2u})
    for (Composite composite : {Composite::Over, Composite::Xray})
      for (AAMode aa : {AAMode::Swan, AAMode::None}) {
        Scene scene = randomScene(seed);
        scene.composite = composite;
        scene.aa = aa;
        const DrawList list = prepareDrawList(scene, false, context().maxPointSize());
        const auto quads = std::count_if(list.items.begin(), list.items.end(),
                                         [](const DrawItem& item) { return item.path == DrawPath::Quad; });
        EXPECT_GT(quads, 50);  // both draw paths are compared
        const TargetComparison cmp = compare(scene, GetParam());
        EXPECT_EQ(cmp.mismatchedPixels, 0u) << scene.name << " " << toString(composite) << " " << toString(aa)
                                             << ": first at pixel " << cmp.firstMismatch << ", max diff "
                                             << cmp.maxLsbDiff;
      }
}

// randomScene's splats as ellipsoids: random rotations, semi-axes from 0.01 to 1.5 times the
// splat's radius (some a hundred times thinner than they are long).
Scene randomEllipsoids(unsigned seed) { return test::withRandomShapes(randomScene(seed), seed + 100); }

TEST_P(GpuCompare, EveryMappingAndSchemeMatchesEveryBitForSpheresAndEllipsoids) {
  PSPLAT_SKIP_UNLESS_LAVAPIPE();
  for (bool ellipsoids : {false, true})
    for (FootprintMode mapping : {FootprintMode::Plane, FootprintMode::Ray, FootprintMode::Exact})
      for (AAMode aa : {AAMode::None, AAMode::Swan, AAMode::Ewa, AAMode::Mip}) {
        Scene scene = ellipsoids ? randomEllipsoids(4) : randomScene(4);
        scene.splats.resize(500);
        if (ellipsoids) scene.shapes.resize(500);
        scene.aa = aa;
        scene.footprint = mapping;
        const TargetComparison cmp = compare(scene, GetParam());
        EXPECT_EQ(cmp.mismatchedPixels, 0u) << scene.name << " " << toString(mapping) << " " << toString(aa)
                                             << ": first at pixel " << cmp.firstMismatch << ", max diff "
                                             << cmp.maxLsbDiff;
      }
}

TEST_P(GpuCompare, ViewDependentColourMatchesEveryBit) {
  PSPLAT_SKIP_UNLESS_LAVAPIPE();
  // Degree 3 drawn in full and capped at 1 and 0 (the base colour clamped at 0), spheres and
  // ellipsoids: the vertex stage's float32 harmonics are the model's.
  for (bool ellipsoids : {false, true})
    for (std::uint32_t cap : {3u, 1u, 0u}) {
      Scene scene = test::withRandomSh(ellipsoids ? randomEllipsoids(6) : randomScene(6), 3, 17);
      scene.maxShDegree = cap;
      const TargetComparison cmp = compare(scene, GetParam());
      EXPECT_EQ(cmp.mismatchedPixels, 0u) << scene.name << " drawn to degree " << cap << ": first at pixel "
                                           << cmp.firstMismatch << ", max diff " << cmp.maxLsbDiff;
      if (cap == 3) {  // and the harmonics change the image: the model without them misses the device
        Scene plain = scene;
        plain.shDegree = 0;
        plain.sh.clear();
        EXPECT_GT(compareModelOf(plain, scene, GetParam()).mismatchedPixels, 200u) << scene.name;
      }
    }
}

TEST_P(GpuCompare, AnOrthographicViewMatchesEveryBit) {
  PSPLAT_SKIP_UNLESS_LAVAPIPE();
  // randomScene's splats seen with parallel rays, 150 world units high (m = 0.43 px a unit, so
  // m s = 0.21 and swan widens every splat): the shared mathematics' orthographic branch on the
  // device and in the model, spheres and ellipsoids.
  for (bool ellipsoids : {false, true})
    for (AAMode aa : {AAMode::Swan, AAMode::None}) {
      Scene scene = ellipsoids ? randomEllipsoids(5) : randomScene(5);
      scene.camera.projection = Projection::Orthographic;
      scene.camera.orthoHeight = 150.0;
      scene.aa = aa;
      scene.composite = ellipsoids ? Composite::Xray : Composite::Over;
      EXPECT_GT(prepareDrawList(scene, false, context().maxPointSize()).items.size(), 300u);
      const TargetComparison cmp = compare(scene, GetParam());
      EXPECT_EQ(cmp.mismatchedPixels, 0u) << scene.name << " orthographic " << toString(aa) << ": first at pixel "
                                           << cmp.firstMismatch << ", max diff " << cmp.maxLsbDiff;
    }
}

TEST_P(GpuCompare, CheckerboardMatchesEveryBit) {
  PSPLAT_SKIP_UNLESS_LAVAPIPE();
  for (Composite composite : {Composite::Over, Composite::Xray}) {
    Scene scene = loadScene("checkerboard");
    scene.composite = composite;
    scene.image = {128, 128};
    EXPECT_EQ(compare(scene, GetParam()).mismatchedPixels, 0u) << toString(composite);
  }
}

TEST(GpuCompareScenes, TerrainXrayMatchesEveryBitWithTiesSnappedAwayFromZero) {
  PSPLAT_SKIP_UNLESS_LAVAPIPE();
  // The terrain puts one splat centre exactly half a 1/256-pixel unit off the grid, with its
  // right edge on a pixel centre: lavapipe covers that pixel, so its snapping rounds ties up.
  // Only a machine without the terrain's data file skips; any other error loading it fails.
  if (const std::string missing = test::missingSceneData("terrain.json"); !missing.empty())
    GTEST_SKIP() << missing << " not found (Debian package python-matplotlib-data; ./setup.sh --data)";
  Scene scene = loadScene(std::string(PSPLAT_SOURCE_DIR) + "/scenes/terrain.json");
  scene.composite = Composite::Xray;
  EXPECT_EQ(compare(scene, Case{"fp32", TargetFormat::Rgba32f}).mismatchedPixels, 0u);
}

TEST(GpuCompareSensitivity, ExactRoundingDoesNotMatchLavapipesUnorm8Blend) {
  PSPLAT_SKIP_UNLESS_LAVAPIPE();
  // The comparison can fail: rounding each blend once misses lavapipe's per-product rounding.
  Scene scene = randomScene(3);
  EXPECT_GT(compare(scene, Case{"unorm8", TargetFormat::Rgba8}, ArithmeticPolicy::Exact).mismatchedPixels, 100u);
}

INSTANTIATE_TEST_SUITE_P(Lavapipe, GpuCompare,
                         ::testing::Values(Case{"unorm8", TargetFormat::Rgba8}, Case{"unorm16", TargetFormat::Rgba16},
                                           Case{"fp16", TargetFormat::Rgba16f}, Case{"fp32", TargetFormat::Rgba32f}),
                         [](const auto& info) { return std::string(info.param.format); });

}  // namespace
}  // namespace psplat::hw

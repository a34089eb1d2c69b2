// The raster backend's layers (engine/splat_layers.h) against the compute backend's, which
// compute_layers_test.cpp checks against closed forms and the reference: the same Z and N within
// 1e-4 and the same id on hand-built scenes and random ellipsoids, in each composite; its colour
// bit for bit the same with layers on; a host's own rendering (recordDraws, then recordLayers
// after it) gets the same layers as record(), and a host's device gets them when it says it
// enabled the extension they need. Validation layer on.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "core/layers.h"
#include "app/headless.h"
#include "engine/splat_renderer.h"
#include "engine_fixture.h"
#include "tests/common/axis_scenes.h"
#include "tests/common/error_of.h"
#include "tests/common/random_scenes.h"

using namespace psplat;
using namespace psplat::test;

namespace {

class RasterLayers : public RenderTest {
 protected:
  RenderResult draw(const Scene& scene, Backend backend, Composite composite, bool layers = true) {
    RenderOptions options;
    options.format = TargetFormat::Rgba32f;
    options.backend = backend;
    options.composite = composite;
    options.layers = layers;
    return render(scene, options);
  }
  // Both backends' layers of `scene`: Z and N within 1e-4 everywhere, and the fraction of lit
  // pixels whose id is the same.
  double compare(const Scene& scene, Composite composite) {
    const RenderResult raster = draw(scene, Backend::Raster, composite);
    const RenderResult compute = draw(scene, Backend::Compute, composite);
    const std::size_t pixels = std::size_t(scene.image.width) * scene.image.height;
    EXPECT_EQ(raster.layers.depth.size(), pixels);
    EXPECT_EQ(raster.layers.width, scene.image.width);
    std::size_t lit = 0, same = 0;
    for (std::size_t p = 0; p < pixels && p < raster.layers.depth.size(); ++p) {
      EXPECT_NEAR(raster.layers.depth[p], compute.layers.depth[p], 1e-4) << toString(composite) << " pixel " << p;
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(raster.layers.normal[3 * p + c], compute.layers.normal[3 * p + c], 1e-4) << p;
      if (compute.layers.id[p] == kNoSplat) {
        EXPECT_EQ(raster.layers.id[p], kNoSplat) << p;
        continue;
      }
      ++lit;
      same += raster.layers.id[p] == compute.layers.id[p];
    }
    return lit ? double(same) / double(lit) : 1.0;
  }
};

Scene axis(std::vector<Splat> splats) {
  Scene scene = test::axisScene(std::move(splats), 6.0);
  scene.aa = AAMode::None;
  return scene;
}

constexpr std::size_t kCentre = 2 * 5 + 2;

TEST_F(RasterLayers, OneOpaqueSplatGivesItsDepthIdAndNormal) {
  for (Composite composite : {Composite::Over, Composite::Under, Composite::Xray}) {
    const Scene scene = axis({test::axisSplat(10.0, 1.0f, {0, 0, 1})});
    const RenderResult r = draw(scene, Backend::Raster, composite);
    const float a = r.image.rgba[kCentre * 4 + 3];
    ASSERT_GT(a, 0.9f) << toString(composite);
    EXPECT_EQ(r.layers.depth[kCentre], 10.0f) << toString(composite);
    EXPECT_EQ(r.layers.id[kCentre], 0u);
    EXPECT_EQ(r.layers.normal[kCentre * 3 + 2], -a);  // facing the eye, times alpha
    for (std::size_t p = 0; p < 25; ++p)
      if (!(r.image.rgba[p * 4 + 3] > 0.0f)) {
        EXPECT_EQ(r.layers.depth[p], 0.0f) << p;
        EXPECT_EQ(r.layers.id[p], kNoSplat) << p;
      }
    EXPECT_EQ(compare(scene, composite), 1.0) << toString(composite);
  }
}

TEST_F(RasterLayers, TwoSplatsOnOneRayMatchTheComputeBackend) {
  // Front (index 1) 0.75 at depth 8, back 0.5 at 12: the front contributes most; then a back
  // splat that contributes most; then the tie both backends give to the nearer splat.
  for (Composite composite : {Composite::Over, Composite::Under}) {
    const RenderResult r = draw(axis({test::axisSplat(12.0, 0.5f), test::axisSplat(8.0, 0.75f)}), Backend::Raster, composite);
    EXPECT_NEAR(r.layers.depth[kCentre], (8.0 * 0.75 + 12.0 * 0.125) / 0.875, 1e-5) << toString(composite);
    EXPECT_EQ(r.layers.id[kCentre], 1u) << toString(composite);
    EXPECT_EQ(draw(axis({test::axisSplat(12.0, 1.0f), test::axisSplat(8.0, 0.25f)}), Backend::Raster, composite)
                  .layers.id[kCentre],
              0u);
    EXPECT_EQ(draw(axis({test::axisSplat(12.0, 1.0f), test::axisSplat(8.0, 0.5f)}), Backend::Raster, composite)
                  .layers.id[kCentre],
              1u);
    EXPECT_EQ(compare(axis({test::axisSplat(12.0, 0.5f, {1, 0, 0}), test::axisSplat(8.0, 0.75f, {0, 1, 1})}), composite), 1.0);
  }
}

TEST_F(RasterLayers, RandomEllipsoidsMatchTheComputeBackend) {
  Scene scene = withRandomShapes(randomSplats({.seed = 11, .count = 600, .image = {64, 48}, .depth = {2.0, 60.0},
                                               .log10Alpha = {0.0, -1.5}}),
                                 8);
  for (Composite composite : {Composite::Over, Composite::Under, Composite::Xray}) {
    scene.composite = composite;
    // Every id the compute backend's but where two splats' a T tie in float32 (none measured here).
    EXPECT_EQ(compare(scene, composite), 1.0) << toString(composite);
  }
}

TEST_F(RasterLayers, ColourIsBitForBitTheSameWithLayers) {
  const Scene scene = withRandomShapes(randomSplats({.seed = 7, .count = 800, .image = {64, 48}}), 8);
  for (Composite composite : {Composite::Over, Composite::Under, Composite::Xray}) {
    const RenderResult plain = draw(scene, Backend::Raster, composite, false);
    const RenderResult layered = draw(scene, Backend::Raster, composite);
    EXPECT_EQ(plain.image.raw, layered.image.raw) << toString(composite);
    EXPECT_TRUE(plain.layers.depth.empty());
  }
}

TEST_F(RasterLayers, ARecordDrawsHostCallsRecordLayersAfterItsRenderingAndGetsTheSameLayers) {
  Scene scene = withRandomShapes(randomSplats({.seed = 5, .count = 300, .image = {40, 32}}), 4);
  const RenderResult viaRecord = draw(scene, Backend::Raster, Composite::Over);
  // HeadlessTarget::draw records the draws inside its own rendering and recordLayers after it.
  HeadlessTarget target(sharedContext(), TargetFormat::Rgba32f, {40, 32});
  SplatRenderer renderer(sharedContext(), vkFormat(TargetFormat::Rgba32f));
  RenderSettings settings = resolveSettings(scene, RenderOptions{});
  settings.layers = true;
  renderer.setScene(scene);
  renderer.prepare(settings);
  target.draw(renderer);
  const PixelLayers own = renderer.readLayers();
  EXPECT_EQ(own.depth, viaRecord.layers.depth);
  EXPECT_EQ(own.normal, viaRecord.layers.normal);
  EXPECT_EQ(own.id, viaRecord.layers.id);
  EXPECT_GT(std::count_if(own.id.begin(), own.id.end(), [](std::uint32_t id) { return id != kNoSplat; }), 100);
}

}  // namespace

namespace {

// A host's device (Context::wrap) gets the raster backend's layers when HostDevice says it
// enabled the rasterization-order extension, the same as psplat's own context draws; when it
// does not say so they are refused with a sentence naming the extension and the way out.
TEST_F(RasterLayers, AHostsDeviceDrawsThemWhenItSaysItEnabledRasterizationOrderAccess) {
  Context& shared = sharedContext();
  ASSERT_TRUE(shared.rasterOrderAttachments()) << "lavapipe has the extension; psplat's context enables it";
  const Scene scene = axis({test::axisSplat(10.0, 1.0f)});
  const RenderResult own = draw(scene, Backend::Raster, Composite::Over);
  for (bool enabled : {true, false}) {
    psplat::HostDevice host;
    host.getInstanceProcAddr = shared.vk().GetInstanceProcAddr;
    host.instance = shared.instance();
    host.physicalDevice = shared.physicalDevice();
    host.device = shared.device();
    host.queue = shared.queue();
    host.queueFamily = shared.queueFamily();
    host.rasterOrderAttachmentsEnabled = enabled;
    const std::unique_ptr<Context> wrapped = Context::wrap(host);
    EXPECT_EQ(wrapped->rasterOrderAttachments(), enabled);
    HeadlessTarget target(*wrapped, TargetFormat::Rgba32f, {scene.image.width, scene.image.height});
    SplatRenderer renderer(*wrapped, vkFormat(TargetFormat::Rgba32f));
    RenderSettings settings = resolveSettings(scene, RenderOptions{});
    settings.layers = true;
    renderer.setScene(scene);
    if (!enabled) {
      EXPECT_TRUE(throwsOneSentence([&] { renderer.prepare(settings); target.draw(renderer); },
                                    "VK_EXT_rasterization_order_attachment_access"));
      continue;
    }
    renderer.prepare(settings);
    target.draw(renderer);
    const PixelLayers layers = renderer.readLayers();
    EXPECT_EQ(layers.depth, own.layers.depth);
    EXPECT_EQ(layers.id, own.layers.id);
    EXPECT_EQ(layers.id[kCentre], 0u);
  }
}

}  // namespace

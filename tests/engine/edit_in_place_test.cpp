// A renderer that drew a scene, asked to draw it again after an edit in place (the same Scene
// object, its arrays not reallocated), draws what a fresh renderer draws of the edited scene:
// the frame key both backends keep (core/draw_order_cache.h's FrameKey) sees the spacing, the
// kernel, every shape and every splat's colour. Validation layer on.
#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <string>

#include "engine/compute_renderer.h"
#include "engine_fixture.h"
#include "model/ellipsoid.h"

namespace psplat::test {
namespace {

enum class Edit { Spacing, KernelRadius, Shape, Colour };

const char* name(Edit e) {
  switch (e) {
    case Edit::Spacing: return "spacing";
    case Edit::KernelRadius: return "kernel radius";
    case Edit::Shape: return "shape";
    case Edit::Colour: return "colour";
  }
  return "?";
}

// 200 ellipsoids (more than the 64 splats a sampled key would look at), many beyond k, so that
// the spacing and the kernel radius change their attenuation; splat 1 (which 64 evenly spaced
// samples of 200 miss) lies just left of the image with a shape too small to reach into it.
Scene editableScene() {
  Scene scene = axisScene(64, 48);  // f = 24 px, k = 24 spacing
  scene.spacing = 0.25;             // k = 6: most splats lie beyond it
  scene.kernel = {KernelType::Gaussian, 0.5};
  std::mt19937 random(21);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    Splat s;
    const double z = 3.0 + 20.0 * unit(random);
    s.position = {(unit(random) - 0.5) * 2.4 * z, (unit(random) - 0.5) * 1.8 * z, z};
    s.color = {float(unit(random)), float(unit(random)), float(unit(random))};
    s.alpha = float(0.2 + 0.6 * unit(random));
    const glm::dquat q(unit(random) - 0.5, unit(random) - 0.5, unit(random) - 0.5, unit(random) - 0.5);
    const glm::dvec3 sigma(0.1 + 0.1 * unit(random), 0.1 + 0.1 * unit(random), 0.15);
    const SplatShape shape = *shapeFromScaleRotation(sigma, q, nullptr);
    s.radius = float(largestRadius(shape));
    scene.splats.push_back(s);
    scene.shapes.push_back(shape);
  }
  // Splat 1: centre 5 px left of the image at depth 10 (x = -5 px), semi-axes 0.02 (0.05 px):
  // culled. Grown to 3 (7.2 px) it reaches 2 px into the image.
  Splat& off = scene.splats[1];
  off.position = {(-5.0 - 32.0) * 10.0 / 24.0, 0.0, 10.0};
  off.alpha = 1.0f;
  off.color = {1, 1, 1};
  scene.shapes[1] = SplatShape{};
  scene.shapes[1].radii = glm::vec3(0.02f);
  off.radius = 0.02f;
  return scene;
}

void apply(Edit edit, Scene& scene) {
  switch (edit) {
    case Edit::Spacing: scene.spacing *= 1.7; break;
    case Edit::KernelRadius: scene.kernel.radius *= 0.6; break;
    case Edit::Shape: scene.shapes[1].radii = glm::vec3(3.0f); break;
    case Edit::Colour: {
      // The splat nearest the eye among those on screen: nothing hides it.
      std::size_t nearest = 0;
      for (std::size_t i = 0; i < scene.splats.size(); ++i) {
        const glm::dvec3 p = scene.splats[i].position;
        const bool onScreen = std::abs(p.x / p.z) < 1.0 && std::abs(p.y / p.z) < 0.7;
        if (onScreen && (nearest == 0 || p.z < scene.splats[nearest].position.z)) nearest = i;
      }
      scene.splats[nearest].color = glm::vec3(1.0f) - scene.splats[nearest].color;
      break;
    }
  }
}

template <class Renderer>
ImageData draw(Renderer& renderer, const Scene& scene, const RenderSettings& settings, FrameStats* stats = nullptr) {
  HeadlessTarget target(sharedContext(), TargetFormat::Rgba32f, {scene.image.width, scene.image.height});
  const FrameStats prepared = renderer.prepare(scene, settings);
  if (stats) *stats = prepared;
  target.draw(renderer);
  return target.readback();
}

template <class Renderer>
void expectEditsInPlaceRedrawTheFreshImage(Backend backend) {
  RenderSettings settings;
  settings.aa = AAMode::Swan;
  settings.backend = backend;
  for (Edit edit : {Edit::Spacing, Edit::KernelRadius, Edit::Shape, Edit::Colour}) {
    const std::string what = std::string(toString(backend)) + ", " + name(edit);
    Scene scene = editableScene();
    Renderer renderer(sharedContext(), vkFormat(TargetFormat::Rgba32f));
    const ImageData first = draw(renderer, scene, settings);
    EXPECT_GT(channelSum(first, 3), 1.0) << what;
    const Splat* splats = scene.splats.data();
    const SplatShape* shapes = scene.shapes.data();
    apply(edit, scene);
    ASSERT_EQ(scene.splats.data(), splats) << what;  // in place
    ASSERT_EQ(scene.shapes.data(), shapes) << what;
    FrameStats stats;
    const ImageData again = draw(renderer, scene, settings, &stats);
    EXPECT_FALSE(stats.reusedPrepare) << what;
    Renderer freshRenderer(sharedContext(), vkFormat(TargetFormat::Rgba32f));
    const ImageData fresh = draw(freshRenderer, scene, settings);
    EXPECT_LE(maxAbsDifference(again, fresh), 1e-6) << what << ": alpha summed " << channelSum(again, 3)
                                                    << " where a fresh renderer draws " << channelSum(fresh, 3);
    EXPECT_GT(maxAbsDifference(first, fresh), 1e-3) << what << ": the edit changes the image";
  }
}

TEST_F(RenderTest, RasterRedrawsAnEditInPlaceAsAFreshRendererDraws) {
  expectEditsInPlaceRedrawTheFreshImage<SplatRenderer>(Backend::Raster);
}

TEST_F(RenderTest, ComputeRedrawsAnEditInPlaceAsAFreshRendererDraws) {
  expectEditsInPlaceRedrawTheFreshImage<ComputeSplatRenderer>(Backend::Compute);
}

// An unedited scene is still recognised: the second prepare of the same inputs reuses the first.
TEST_F(RenderTest, BothBackendsStillReuseAnUnchangedFrame) {
  const Scene scene = editableScene();
  RenderSettings settings;
  SplatRenderer raster(sharedContext(), vkFormat(TargetFormat::Rgba32f));
  EXPECT_FALSE(raster.prepare(scene, settings).reusedPrepare);
  EXPECT_TRUE(raster.prepare(scene, settings).reusedPrepare);
  settings.backend = Backend::Compute;
  ComputeSplatRenderer compute(sharedContext(), vkFormat(TargetFormat::Rgba32f));
  EXPECT_FALSE(compute.prepare(scene, settings).reusedPrepare);
  EXPECT_TRUE(compute.prepare(scene, settings).reusedPrepare);
  const Scene copy = scene;  // other arrays, the same contents: the same frame
  EXPECT_TRUE(compute.prepare(copy, settings).reusedPrepare);
}

// A reused frame writes nothing (FrameStats::bytesUploaded 0), where the first frame wrote its
// draw order (raster: 4 bytes a drawn splat) or its set-up (compute).
TEST_F(RenderTest, AReusedFrameUploadsNoBytes) {
  const Scene scene = editableScene();
  RenderSettings settings;
  SplatRenderer raster(sharedContext(), vkFormat(TargetFormat::Rgba32f));
  raster.setScene(scene);
  const FrameStats first = raster.prepare(settings);
  EXPECT_GT(first.splatsDrawn, 0u);
  EXPECT_EQ(first.bytesUploaded, first.splatsDrawn * sizeof(std::uint32_t));
  const FrameStats again = raster.prepare(settings);
  EXPECT_TRUE(again.reusedPrepare);
  EXPECT_EQ(again.bytesUploaded, 0u);
  settings.backend = Backend::Compute;
  ComputeSplatRenderer compute(sharedContext(), vkFormat(TargetFormat::Rgba32f));
  compute.setScene(scene);
  EXPECT_GT(compute.prepare(settings).bytesUploaded, 0u);
  const FrameStats reused = compute.prepare(settings);
  EXPECT_TRUE(reused.reusedPrepare);
  EXPECT_EQ(reused.bytesUploaded, 0u) << "a reused compute frame reported the bytes of the frame it reused";
}

}  // namespace
}  // namespace psplat::test

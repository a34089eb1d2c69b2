// The orthographic camera (Camera::projection, orthoHeight) wherever psplat projects to the
// screen: the float64 projection the draw order culls and sorts with, the float32 set-up the
// vertex stage and the compute backend compute, the footprint mappings (one mapping under
// parallel rays), the paper's rule as it becomes under orthographic projection, and refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/draw_order.h"
#include "core/primitive.h"
#include "model/error.h"
#include "model/scene_checks.h"
#include "tests/common/error_of.h"

namespace psplat {
namespace {

using test::errorOf;

constexpr double kHeightWorld = 4.0;  // world units the 200 rows cover: m = 50 px a unit

// From the origin down +z, image +x = world +x, image +y = world +y; 320 x 200.
Scene orthoScene(glm::dvec2 offset = {0.0, 0.0}) {
  Scene scene;
  scene.camera.eye = {0, 0, 0};
  scene.camera.target = {0, 0, 1};
  scene.camera.up = {0, -1, 0};
  scene.camera.projection = Projection::Orthographic;
  scene.camera.orthoHeight = kHeightWorld;
  scene.camera.nearDepth = 0.01;
  scene.camera.principalOffset = offset;
  scene.image = {320, 200};
  scene.kernel = {KernelType::Gaussian, 0.3};
  return scene;
}

// The parallel projection's pixel of a point: the principal point plus m (x, y), whatever z.
glm::dvec2 parallel(const Scene& scene, glm::dvec3 p) {
  const double m = scene.image.height / kHeightWorld;
  return glm::dvec2(0.5 * scene.image.width, 0.5 * scene.image.height) + scene.camera.principalOffset +
         m * glm::dvec2(p.x, p.y);
}

TEST(Orthographic, EveryCentreLandsAtMTimesItsOffsetInDoubleAndFloat32) {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> lateral(-3.0, 3.0), depth(0.5, 80.0);
  for (const glm::dvec2 offset : {glm::dvec2(0.0, 0.0), glm::dvec2(0.37, -0.21), glm::dvec2(-40.0, 12.5)}) {
    Scene scene = orthoScene(offset);
    for (int i = 0; i < 200; ++i) {
      Splat s;
      s.position = {lateral(random), lateral(random), depth(random)};
      scene.splats.push_back(s);
    }
    const PrimitiveFrame frame = makePrimitiveFrame(scene, {AAMode::None});
    EXPECT_DOUBLE_EQ(frame.view.focalPx, 50.0);
    const f32::SplatFrame f32 = splatFrame32(frameParams(frame, 4096));
    double worst64 = 0.0, worst32 = 0.0;
    for (std::size_t i = 0; i < scene.splats.size(); ++i) {
      const glm::dvec2 expected = parallel(scene, scene.splats[i].position);
      const ProjectedSplat p = projectSplat(frame, scene, i);
      worst64 = std::max({worst64, std::abs(p.centerPx.x - expected.x), std::abs(p.centerPx.y - expected.y)});
      // The screen size does not depend on depth: r m pixels.
      EXPECT_NEAR(p.radiusPx, 0.3 * 50.0, 1e-12);
      const gpu::GpuSplat g = gpuSplat(scene, i, frame.view);
      const f32::SplatSetup setup = f32::setupSphere(glm::vec3(g.relPosition), g.relPosition.w, f32, PSPLAT_AA_NONE,
                                                     PSPLAT_FOOTPRINT_PLANE);
      worst32 = std::max({worst32, std::abs(setup.center.x - expected.x), std::abs(setup.center.y - expected.y)});
    }
    EXPECT_LT(worst64, 1e-9);
    EXPECT_LT(worst32, 1e-4);
  }
}

TEST(Orthographic, SwanHoldsOnePixelASpacingAndAttenuatesByMsSquared) {
  // m s pixels a spacing: at m s >= 1 nothing changes; below, the footprint is held at r / s
  // pixels (one spacing one pixel) and alpha scaled by (m s)^2, so alpha R^2 is (r m)^2 again.
  // 200 rows over 3.125 units: m = 64, and every m s below exact in binary.
  for (const double spacing : {1.0 / 32.0, 1.0 / 64.0, 1.0 / 256.0, 1.0 / 2048.0}) {
    Scene scene = orthoScene();
    scene.camera.orthoHeight = 3.125;
    scene.spacing = spacing;
    Splat s;
    s.position = {0.1, -0.2, 7.0};
    scene.splats = {s};
    scene.kernel.radius = 2.0 * spacing;  // the splat's: radius 0
    const double m = 64.0, ms = m * spacing, r = scene.kernel.radius;
    const ProjectedSplat none = projectSplat(makePrimitiveFrame(scene, {AAMode::None}), scene, 0);
    const ProjectedSplat swan = projectSplat(makePrimitiveFrame(scene, {AAMode::Swan}), scene, 0);
    SCOPED_TRACE(testing::Message() << "m s = " << ms);
    EXPECT_NEAR(none.radiusPx, r * m, 1e-12 * r * m);
    EXPECT_DOUBLE_EQ(none.alphaScale, 1.0);
    if (ms >= 1.0) {
      EXPECT_DOUBLE_EQ(swan.radiusPx, none.radiusPx);
      EXPECT_DOUBLE_EQ(swan.alphaScale, 1.0);
    } else {
      EXPECT_NEAR(swan.radiusPx, r / spacing, 1e-12);
      EXPECT_NEAR(swan.alphaScale, ms * ms, 1e-12 * ms * ms);
    }
    EXPECT_NEAR(swan.alphaScale * swan.radiusPx * swan.radiusPx, none.radiusPx * none.radiusPx,
                1e-9 * none.radiusPx * none.radiusPx);
    // The limit of the perspective rule: a pinhole whose f / d at this splat is m draws it alike
    // (f s / d = k / d is the pixels a spacing covers there).
    Scene pinhole = scene;
    pinhole.camera.projection = Projection::Perspective;
    pinhole.camera.fovYDeg = 90.0;  // f = 100 px: d = 100 / 64 puts m = 64 px a unit at the centre
    pinhole.splats[0].position = {0.0, 0.0, 100.0 / 64.0};
    const ProjectedSplat limit = projectSplat(makePrimitiveFrame(pinhole, {AAMode::Swan}), pinhole, 0);
    EXPECT_NEAR(limit.radiusPx, swan.radiusPx, 1e-9 * swan.radiusPx);
    EXPECT_NEAR(limit.alphaScale, swan.alphaScale, 1e-9);
  }
}

TEST(Orthographic, TheRayAndExactMappingsAreThePlaneMappingUnderParallelRays) {
  Scene scene = orthoScene({3.0, -2.0});
  Splat s;
  s.position = {1.2, -0.8, 5.0};
  scene.splats = {s};
  scene.shapes = {SplatShape{{glm::normalize(glm::vec3(1, 1, 0)), glm::normalize(glm::vec3(-1, 1, 1)),
                              glm::normalize(glm::cross(glm::vec3(1, 1, 0), glm::vec3(-1, 1, 1)))},
                             {0.6f, 0.2f, 0.35f}}};
  for (bool ellipsoids : {false, true}) {
    Scene sc = scene;
    if (!ellipsoids) sc.shapes.clear();
    const PrimitiveFrame plane = makePrimitiveFrame(sc, {AAMode::None, FootprintMode::Plane});
    const ProjectedSplat p = projectSplat(plane, sc, 0);
    for (FootprintMode mapping : {FootprintMode::Ray, FootprintMode::Exact}) {
      const PrimitiveFrame other = makePrimitiveFrame(sc, {AAMode::None, mapping});
      const ProjectedSplat q = projectSplat(other, sc, 0);
      EXPECT_EQ(q.coverPx, p.coverPx);
      for (double dx = -30.5; dx <= 30.5; dx += 3.0)
        for (double dy = -30.5; dy <= 30.5; dy += 3.0) {
          const glm::dvec2 pixel = p.centerPx + glm::dvec2(dx, dy);
          EXPECT_EQ(footprintCoordinate64(other, q.setup, pixel), footprintCoordinate64(plane, p.setup, pixel));
        }
    }
  }
  // The ellipsoid's plane footprint is its shadow along the view axis: a point q of the image
  // plane inside the conic iff the line through q along +z meets the ellipsoid.
  const PrimitiveFrame frame = makePrimitiveFrame(scene, {AAMode::None, FootprintMode::Exact});
  const ProjectedSplat p = projectSplat(frame, scene, 0);
  glm::dmat3 a;
  for (int i = 0; i < 3; ++i)
    for (int c = 0; c < 3; ++c) a[c][i] = double(scene.shapes[0].axes[i][c]) / double(scene.shapes[0].radii[i]);
  const double m = 50.0;
  const glm::dvec2 principal = glm::dvec2(160.0, 100.0) + scene.camera.principalOffset;
  for (double dx = -40.5; dx <= 40.5; dx += 1.0)
    for (double dy = -40.5; dy <= 40.5; dy += 1.0) {
      const glm::dvec2 pixel = p.centerPx + glm::dvec2(dx, dy);
      const glm::dvec3 q((pixel.x - principal.x) / m, (pixel.y - principal.y) / m, 0.0);
      const glm::dvec3 an = a * glm::dvec3(0, 0, 1);
      const double u = glm::length(glm::cross(a * (q - s.position), an)) / glm::length(an);
      const glm::dvec2 got = footprintCoordinate64(frame, p.setup, pixel);
      EXPECT_NEAR(got.x, u, 1e-6);  // the float32 axes are orthonormal to 1e-7
      EXPECT_EQ(got.y, 1.0);
    }
}

TEST(Orthographic, TheDrawOrderIsBackToFrontByDepthAndMarksNoLineAtK) {
  Scene scene = orthoScene();
  scene.spacing = 1.0 / 50.0;  // m s = 1: k's place, at every depth
  for (double z : {3.0, 9.0, 1.0, 5.0}) {
    Splat s;
    s.position = {0.1 * z, 0.0, z};
    scene.splats.push_back(s);
  }
  const DrawOrder order = prepareDrawOrder(scene, {AAMode::Swan}, Composite::Over, true, 255.0);
  ASSERT_EQ(order.entries.size(), 4u);
  const std::uint32_t expected[] = {1, 3, 0, 2};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(order.entries[i].index, expected[i]);
    EXPECT_FALSE(order.entries[i].atK);
  }
}

TEST(Orthographic, RefusesAHeightThatIsNotPositiveAndTheProjectionsNotDrawnYet) {
  Scene scene = orthoScene();
  scene.camera.orthoHeight = 0.0;
  EXPECT_EQ(errorOf([&] { makeView(scene.camera, scene.image); }),
            "camera.ortho_height is 0.000000; an orthographic camera needs a positive finite height in world units");
  EXPECT_EQ(errorOf([&] { validateScene(scene, "s.json"); }),
            "s.json: camera.ortho_height is 0.000000; an orthographic camera needs a positive finite height in world "
            "units");
  EXPECT_EQ(errorOf([&] { parseProjection("fisheye", "camera.projection"); }),
            "camera.projection is \"fisheye\"; psplat does not draw fisheye projections yet, only perspective or "
            "orthographic");
  EXPECT_EQ(errorOf([&] { parseProjection("pinhole", "camera.projection"); }),
            "camera.projection is \"pinhole\"; it must be perspective or orthographic");
}

}  // namespace
}  // namespace psplat

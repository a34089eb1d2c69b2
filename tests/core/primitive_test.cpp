// The paper's Section 4 formulas as the engine and the hardware model use them.
#include <gtest/gtest.h>

#include "core/primitive.h"
#include "model/error.h"

namespace psplat {
namespace {

TEST(KDistance, IsFocalLengthTimesSpacing) {
  // Eq. 3, k = D*s/p: 256 rows at 60 degrees give D/p = 128/tan(30 deg) = 221.70 px.
  Camera camera;
  camera.fovYDeg = 60.0;
  const View view = makeView(camera, {256, 256});
  EXPECT_NEAR(view.focalPx, 128.0 / std::tan(M_PI / 6.0), 1e-12);
  EXPECT_NEAR(kDistance(view.focalPx, 1.0), 221.7025033688163, 1e-9);
  EXPECT_NEAR(kDistance(view.focalPx, 0.5), 110.85125168440815, 1e-9);
}

TEST(ScreenRadius, ShrinksAsOneOverDepthBeforeK) {
  const double f = 200.0, k = 200.0;  // s = 1
  for (AAMode aa : {AAMode::None, AAMode::Swan}) {
    EXPECT_DOUBLE_EQ(screenRadius(2.0, 50.0, f, k, aa), 8.0);
    EXPECT_DOUBLE_EQ(screenRadius(2.0, 100.0, f, k, aa), 4.0);
    EXPECT_DOUBLE_EQ(screenRadius(2.0, 200.0, f, k, aa), 2.0);  // at k: r/s pixels
  }
}

TEST(ScreenRadius, SwanHoldsTheRadiusAtItsValueAtKBeyondK) {
  const double f = 200.0, k = 200.0;
  // Eq. 4: r_d = r_k d/k projects to r_k f/k whatever d is.
  EXPECT_DOUBLE_EQ(screenRadius(2.0, 400.0, f, k, AAMode::Swan), 2.0);
  EXPECT_DOUBLE_EQ(screenRadius(2.0, 8000.0, f, k, AAMode::Swan), 2.0);
  // Standard splatting keeps shrinking below a pixel.
  EXPECT_DOUBLE_EQ(screenRadius(2.0, 400.0, f, k, AAMode::None), 1.0);
  EXPECT_DOUBLE_EQ(screenRadius(2.0, 8000.0, f, k, AAMode::None), 0.05);
}

TEST(Attenuation, IsKOverDSquaredBeyondKOnlyWithSwan) {
  const double k = 200.0;
  EXPECT_DOUBLE_EQ(attenuation(100.0, k, AAMode::Swan), 1.0);
  EXPECT_DOUBLE_EQ(attenuation(200.0, k, AAMode::Swan), 1.0);
  EXPECT_DOUBLE_EQ(attenuation(400.0, k, AAMode::Swan), 0.25);
  EXPECT_DOUBLE_EQ(attenuation(2000.0, k, AAMode::Swan), 0.01);
  EXPECT_DOUBLE_EQ(attenuation(2000.0, k, AAMode::None), 1.0);
}

TEST(Attenuation, KeepsScreenEnergyOfAWidenedSplatEqualToTheUnwidenedOne) {
  // Eq. 5-12: energy ~ alpha * projected area. Widened and attenuated equals unwidened.
  const double f = 300.0, k = 150.0, r = 1.5;
  for (double d : {151.0, 300.0, 1500.0, 150000.0}) {
    const double none = std::pow(screenRadius(r, d, f, k, AAMode::None), 2);
    const double swan = std::pow(screenRadius(r, d, f, k, AAMode::Swan), 2) * attenuation(d, k, AAMode::Swan);
    EXPECT_NEAR(swan / none, 1.0, 1e-12) << "d = " << d;
  }
}

// A scene of the given splats, seen from the origin down +z.
Scene axisScene(std::vector<Splat> splats, double fov, ImageSize image, double nearDepth = 0.01) {
  Scene scene;
  scene.camera.eye = {0, 0, 0};
  scene.camera.target = {0, 0, 1};
  scene.camera.up = {0, 1, 0};
  scene.camera.fovYDeg = fov;
  scene.camera.nearDepth = nearDepth;
  scene.image = image;
  scene.kernel.radius = 1.0;
  scene.splats = std::move(splats);
  return scene;
}

TEST(ProjectSplat, PlacesTheCentreAtSubPixelPrecision) {
  Splat s;
  s.position = {0.013, -0.0251, 10.0};  // +x world is image left when looking down +z with +y up
  const Scene scene = axisScene({s}, 90.0, {100, 100});  // f = height / 2
  const ProjectedSplat p = projectSplat(makePrimitiveFrame(scene, {}), scene, 0);
  ASSERT_TRUE(p.visible);
  EXPECT_NEAR(p.depth, 10.0, 1e-12);
  EXPECT_NEAR(p.centerPx.x, 50.0 - 50.0 * 0.013 / 10.0, 1e-12);
  EXPECT_NEAR(p.centerPx.y, 50.0 + 50.0 * 0.0251 / 10.0, 1e-12);
}

TEST(ProjectSplat, CullsSplatsBehindTheEyeAndOutsideTheFrustum) {
  Splat behind, atNear, outside, inside;
  behind.position = {0, 0, -3};
  atNear.position = {0, 0, 0.5};
  outside.position = {100, 0, 5};
  inside.position = {0, 0, 5};
  const Scene scene = axisScene({behind, atNear, outside, inside}, 60.0, {64, 64}, 0.5);
  const PrimitiveFrame frame = makePrimitiveFrame(scene, {AAMode::None, FootprintMode::Plane, KernelType::Gaussian});
  EXPECT_FALSE(projectSplat(frame, scene, 0).visible);
  EXPECT_FALSE(projectSplat(frame, scene, 1).visible);
  EXPECT_FALSE(projectSplat(frame, scene, 2).visible);
  EXPECT_TRUE(projectSplat(frame, scene, 3).visible);
}

TEST(MakeView, RefusesDegenerateCameras) {
  Camera same;
  same.eye = same.target = {1, 2, 3};
  EXPECT_THROW(makeView(same, {8, 8}), Error);
  Camera parallel;
  parallel.up = {0, 0, 1};  // along the view direction (0,0,-10) -> (0,0,0)
  EXPECT_THROW(makeView(parallel, {8, 8}), Error);
}

}  // namespace
}  // namespace psplat

// The camera's principal point (Camera::principalOffset) wherever psplat projects to the screen:
// the float64 projection the draw order culls and sorts with, the float32 set-up the vertex
// stage and the compute backend's CPU set-up compute, the draw order's culling and draw path,
// and every footprint mapping's rays, each against an independent pinhole-camera definition.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <glm/gtc/quaternion.hpp>

#include "core/draw_order.h"
#include "core/primitive.h"

namespace psplat {
namespace {

constexpr double kFocal = 100.0;  // px: 200 rows at 90 degrees

// From the origin down +z, image +x = world +x, image +y = world +y; f = 100 px on 320 x 200.
Scene offAxisScene(glm::dvec2 offset) {
  Scene scene;
  scene.camera.eye = {0, 0, 0};
  scene.camera.target = {0, 0, 1};
  scene.camera.up = {0, -1, 0};
  scene.camera.fovYDeg = 90.0;
  scene.camera.nearDepth = 0.01;
  scene.camera.principalOffset = offset;
  scene.image = {320, 200};
  scene.kernel = {KernelType::Gaussian, 0.3};
  return scene;
}

// The pinhole camera's pixel of a point: the principal point plus f (x, y) / z.
glm::dvec2 pinhole(const Scene& scene, glm::dvec3 p) {
  const glm::dvec2 principal = glm::dvec2(0.5 * scene.image.width, 0.5 * scene.image.height) +
                               scene.camera.principalOffset;
  return principal + kFocal * glm::dvec2(p.x, p.y) / p.z;
}

// The ray from the eye through pixel position `pixel`, a unit vector.
glm::dvec3 pixelRay(const Scene& scene, glm::dvec2 pixel) {
  const glm::dvec2 principal = glm::dvec2(0.5 * scene.image.width, 0.5 * scene.image.height) +
                               scene.camera.principalOffset;
  return glm::normalize(glm::dvec3(pixel - principal, kFocal));
}

const glm::dvec2 kOffsets[] = {{0.5, -0.5}, {-0.5, 0.5}, {0.37, -0.21}, {-61.25, 38.5}};

TEST(PrincipalPoint, EveryCentreIsWhereThePinholeCameraPutsItInDoubleAndFloat32) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> lateral(-1.5, 1.5), depth(1.0, 8.0);
  for (const glm::dvec2 offset : kOffsets) {
    SCOPED_TRACE(testing::Message() << "offset " << offset.x << ", " << offset.y);
    Scene scene = offAxisScene(offset);
    for (int i = 0; i < 200; ++i) {
      Splat s;
      s.position = {lateral(random), lateral(random), depth(random)};
      scene.splats.push_back(s);
    }
    const PrimitiveFrame frame = makePrimitiveFrame(scene, {AAMode::None});
    const f32::SplatFrame f32 = splatFrame32(frameParams(frame, 4096));
    double worst64 = 0.0, worst32 = 0.0;
    for (std::size_t i = 0; i < scene.splats.size(); ++i) {
      const glm::dvec2 expected = pinhole(scene, scene.splats[i].position);
      const glm::dvec2 centre = projectSplat(frame, scene, i).centerPx;
      worst64 = std::max({worst64, std::abs(centre.x - expected.x), std::abs(centre.y - expected.y)});
      const gpu::GpuSplat g = gpuSplat(scene, i, frame.view);
      const f32::SplatSetup setup = f32::setupSphere(glm::vec3(g.relPosition), g.relPosition.w, f32, PSPLAT_AA_NONE,
                                                     PSPLAT_FOOTPRINT_PLANE);
      worst32 = std::max({worst32, std::abs(setup.center.x - expected.x), std::abs(setup.center.y - expected.y)});
    }
    EXPECT_LT(worst64, 1e-9);
    // float32: positions and the frame rounded to 24 bits, centres of a few hundred pixels.
    EXPECT_LT(worst32, 1e-4);
  }
}

TEST(PrincipalPoint, TheDrawOrderCullsAndChoosesPathsWhereTheCentresLand) {
  // A splat of radius 3 px whose centre lies 20 px left of the image at offset 0 is culled;
  // with the principal point 40 px right of the centre it lies 20 px inside and is a point.
  // One 0.5 px inside the left edge is a point until the principal point moves 0.75 px left,
  // which puts its centre off the image: then it takes the quad path (a point is clipped by its
  // centre).
  const double depth = 4.0, x = (-20.0 - 160.0) * depth / kFocal;
  Scene scene = offAxisScene({0.0, 0.0});
  scene.kernel.radius = 3.0 * depth / kFocal;
  Splat s;
  s.position = {x, 0.0, depth};
  scene.splats = {s};
  const PrimitiveSettings settings{AAMode::None};
  EXPECT_TRUE(prepareDrawOrder(scene, settings, Composite::Over, false, 255.0).entries.empty());
  scene.camera.principalOffset = {40.0, 0.0};
  DrawOrder order = prepareDrawOrder(scene, settings, Composite::Over, false, 255.0);
  ASSERT_EQ(order.entries.size(), 1u);
  EXPECT_EQ(order.entries[0].path, DrawPath::Point);

  scene.splats[0].position.x = (0.5 - 160.0) * depth / kFocal;
  scene.camera.principalOffset = {0.0, 0.0};
  order = prepareDrawOrder(scene, settings, Composite::Over, false, 255.0);
  ASSERT_EQ(order.entries.size(), 1u);
  EXPECT_EQ(order.entries[0].path, DrawPath::Point);
  scene.camera.principalOffset = {-0.75, 0.0};
  order = prepareDrawOrder(scene, settings, Composite::Over, false, 255.0);
  ASSERT_EQ(order.entries.size(), 1u);
  EXPECT_EQ(order.entries[0].path, DrawPath::Quad);
}

// The whitened distance from c to the line through q along n: a point q of a plane lies inside
// the ellipsoid's projection along n iff it is below 1 (A: rows axes[i] / radii[i]).
double whitenedLineDistance(const glm::dmat3& a, glm::dvec3 c, glm::dvec3 q, glm::dvec3 n) {
  const glm::dvec3 an = a * n;
  return glm::length(glm::cross(a * (q - c), an)) / glm::length(an);
}

TEST(PrincipalPoint, EveryFootprintMappingTakesItsRaysThroughThePrincipalPoint) {
  // Each mapping's definition (docs/kernels.md) with the pixel's ray built by the pinhole camera:
  //  plane: the pixel's ray meets the plane through c parallel to the image plane at q; the
  //         support projected along the view direction, at q;
  //  ray:   the same with the plane perpendicular to the centre ray, projected along it;
  //  exact: the whitened distance from c to the pixel's ray, and lambda_c / lambda_p.
  std::mt19937 random(11);
  std::uniform_real_distribution<double> lateral(-1.2, 1.2), depth(2.0, 6.0), unit(-1.0, 1.0);
  const glm::dvec3 forward{0, 0, 1};
  for (const glm::dvec2 offset : kOffsets) {
    SCOPED_TRACE(testing::Message() << "offset " << offset.x << ", " << offset.y);
    Scene scene = offAxisScene(offset);
    for (int i = 0; i < 20; ++i) {
      Splat s;
      s.position = {lateral(random), lateral(random), depth(random)};
      scene.splats.push_back(s);
      const glm::dquat q = glm::angleAxis(2.0 * unit(random), glm::normalize(glm::dvec3(unit(random), unit(random), 1.0)));
      SplatShape shape;
      const glm::dmat3 r = glm::mat3_cast(q);
      for (int a = 0; a < 3; ++a) shape.axes[a] = glm::vec3(r[a]);
      shape.radii = {0.12f, 0.2f, 0.3f};
      scene.shapes.push_back(shape);
    }
    for (bool ellipsoids : {false, true})
      for (FootprintMode mapping : {FootprintMode::Plane, FootprintMode::Ray, FootprintMode::Exact}) {
        SCOPED_TRACE(testing::Message() << toString(mapping) << (ellipsoids ? " ellipsoid" : " sphere"));
        PrimitiveSettings settings{AAMode::None, mapping};
        settings.spheres = !ellipsoids;
        const PrimitiveFrame frame = makePrimitiveFrame(scene, settings);
        double worst = 0.0;
        int inside = 0;
        for (std::size_t i = 0; i < scene.splats.size(); ++i) {
          const glm::dvec3 c = scene.splats[i].position;
          glm::dmat3 a(1.0 / scene.kernel.radius);  // a sphere whitens by 1 / r
          if (ellipsoids)
            for (int k = 0; k < 3; ++k)
              for (int j = 0; j < 3; ++j) a[j][k] = double(scene.shapes[i].axes[k][j]) / double(scene.shapes[i].radii[k]);
          const ProjectedSplat p = projectSplat(frame, scene, i);
          const glm::dvec2 centre = pinhole(scene, c);
          for (int n = 0; n < 40; ++n) {
            const glm::dvec2 pixel = centre + 12.0 * glm::dvec2(unit(random), unit(random));
            const glm::dvec3 w = pixelRay(scene, pixel);
            double expected = 0.0, factor = 1.0;
            if (mapping == FootprintMode::Exact) {
              expected = whitenedLineDistance(a, c, glm::dvec3(0.0), w);
              if (ellipsoids) factor = glm::length(a * glm::normalize(c)) / glm::length(a * w);
            } else {
              const glm::dvec3 normal = mapping == FootprintMode::Plane ? forward : glm::normalize(c);
              const glm::dvec3 hit = w * (glm::dot(c, normal) / glm::dot(w, normal));
              expected = whitenedLineDistance(a, c, hit, normal);
            }
            const glm::dvec2 u = footprintCoordinate64(frame, p.setup, pixel);
            worst = std::max({worst, std::abs(u.x - expected), std::abs(u.y - factor)});
            inside += expected < 1.0;
          }
        }
        // An ellipsoid's float32 axes are orthonormal to 1e-7: its whitening and the conic
        // built from its projected axes agree to that.
        EXPECT_LT(worst, ellipsoids ? 1e-6 : 1e-9);
        EXPECT_GT(inside, 100);
      }
  }
}

}  // namespace
}  // namespace psplat

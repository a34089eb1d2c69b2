// Orthographic scenes drawn on the device by both backends against the float64 reference, which
// casts parallel rays (reference/ground_truth.cpp): spheres and ellipsoids, every footprint
// mapping (one mapping under parallel rays), X-ray and over compositing; and a host's
// orthographic projections (glm::ortho's, Vulkan and OpenGL depth, reverse-Z, off-centre,
// jittered) through SplatRenderer / ComputeSplatRenderer::prepare(scene, settings, hostView).
// Validation layer on.
#include <cmath>
#include <cstring>
#include <string>
#include <type_traits>

#include <glm/gtc/matrix_transform.hpp>

#include "engine_fixture.h"
#include "host_frame.h"
#include "reference/ground_truth.h"

namespace psplat::test {
namespace {

// 64 x 48 px over 3 world units of height (m = 16 px a unit), looking down +z from z = -5;
// nine splats 2 to 60 units deep, 5 to 13 px wide whatever their depth.
Scene orthoScene(bool ellipsoids) {
  Scene scene;
  scene.name = "ortho";
  scene.camera.eye = {0, 0, -5};
  scene.camera.target = {0, 0, 0};
  scene.camera.up = {0, -1, 0};
  scene.camera.projection = Projection::Orthographic;
  scene.camera.orthoHeight = 3.0;
  scene.image = {64, 48};
  scene.kernel = {KernelType::Gaussian, 0.3};
  for (int i = 0; i < 9; ++i) {
    Splat s;
    s.position = {std::sin(i * 1.9) * 1.4, std::cos(i * 1.3) * 0.9, -3.0 + 7.0 * i};
    s.color = {0.9f, 0.3f + 0.07f * i, 0.2f};
    s.alpha = 0.4f;
    s.radius = float(0.16 + 0.03 * i);
    scene.splats.push_back(s);
    if (ellipsoids) {
      const glm::vec3 a0 = glm::normalize(glm::vec3(std::cos(i * 0.7), std::sin(i * 0.7), 0.3f));
      const glm::vec3 a1 = glm::normalize(glm::cross(a0, glm::vec3(0.2f, 0.1f, 1.0f)));
      scene.shapes.push_back(SplatShape{{a0, a1, glm::cross(a0, a1)}, {s.radius, 0.5f * s.radius, 0.7f * s.radius}});
    }
  }
  return scene;
}

double maxAbsDifference(const std::vector<float>& image, const std::vector<double>& reference) {
  EXPECT_EQ(image.size(), reference.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < std::min(image.size(), reference.size()); ++i)
    worst = std::max(worst, std::abs(double(image[i]) - reference[i]));
  return worst;
}

TEST_F(RenderTest, AnOrthographicViewDrawsTheReferencesImageWithBothBackends) {
  // aa none (the reference has no widening), one sub-sample (the pixel centre, where the device
  // evaluates): the bound is that of a footprint mapping against its float64 definition, the
  // table's interpolation and float32 (host_jitter_test's).
  ref::GroundTruthOptions options;
  options.samples = 1;
  options.convergence = false;
  for (bool ellipsoids : {false, true})
    for (Composite composite : {Composite::Xray, Composite::Over})
      for (FootprintMode mapping : {FootprintMode::Plane, FootprintMode::Exact}) {
        // Over with ellipsoids: the reference orders by each ray's closest approach, the
        // renderers by the centres' depth; these overlap, so only X-ray is compared.
        if (ellipsoids && composite == Composite::Over) continue;
        Scene scene = orthoScene(ellipsoids);
        scene.composite = composite;
        const ref::GroundTruth truth = ref::renderGroundTruth(scene, options);
        for (Backend backend : {Backend::Raster, Backend::Compute}) {
          SCOPED_TRACE(testing::Message() << (ellipsoids ? "ellipsoids " : "spheres ") << toString(composite) << " "
                                          << toString(mapping) << " " << toString(backend));
          RenderOptions o;
          o.aa = AAMode::None;
          o.footprint = mapping;
          o.backend = backend;
          o.format = TargetFormat::Rgba32f;
          const ImageData image = renderImage(scene, o);
          EXPECT_LT(maxAbsDifference(image.rgba, truth.rgba), 1e-3);
          double alpha = 0.0;
          for (std::size_t i = 3; i < image.rgba.size(); i += 4) alpha += image.rgba[i];
          EXPECT_GT(alpha, 20.0);
        }
      }
  // The bound resolves the projection: the same scene through a pinhole is far off.
  Scene scene = orthoScene(false);
  scene.composite = Composite::Xray;
  Scene pinhole = scene;
  pinhole.camera.projection = Projection::Perspective;
  pinhole.camera.fovYDeg = 30.0;
  RenderOptions o;
  o.aa = AAMode::None;
  o.format = TargetFormat::Rgba32f;
  EXPECT_GT(maxAbsDifference(renderImage(pinhole, o).rgba, ref::renderGroundTruth(scene, options).rgba), 0.1);
}

template <class Renderer>
void expectTheHostsOrthographicViewToDrawTheReferencesImage() {
  const VkExtent2D extent{64, 48};
  const glm::dmat4 flipY = glm::scale(glm::dmat4(1.0), glm::dvec3(1.0, -1.0, 1.0));
  // 4 x 3 world units (m = 16 px a unit), depth 0.1 to 100, looking down -z from the origin.
  const glm::dmat4 vulkan = flipY * glm::orthoRH_ZO(-2.0, 2.0, -1.5, 1.5, 0.1, 100.0);
  const struct {
    const char* name;
    glm::dmat4 projection;
  } cases[] = {{"vulkan", vulkan},
               {"gl depth", flipY * glm::orthoRH_NO(-2.0, 2.0, -1.5, 1.5, -100.0, 100.0)},  // z = 0 at the eye
               {"reverse z", flipY * glm::orthoRH_ZO(-2.0, 2.0, -1.5, 1.5, 100.0, 0.1)},
               {"off-centre", flipY * glm::orthoRH_ZO(-1.5, 2.5, -1.2, 1.8, 0.1, 100.0)},
               {"jittered", glm::translate(glm::dmat4(1.0), glm::dvec3(2.0 * 0.37 / 64, -2.0 * 0.21 / 48, 0.0)) * vulkan}};
  RenderSettings settings;
  settings.aa = AAMode::None;
  settings.composite = Composite::Xray;
  ref::GroundTruthOptions options;
  options.samples = 1;
  options.convergence = false;
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    Scene scene = orthoScene(false);
    scene.composite = Composite::Xray;
    for (Splat& s : scene.splats) s.position.z = -s.position.z - 5.0;  // in front of kView: -z
    const std::vector<float> drawn = drawHostFrame<Renderer>(scene, settings, {kView, c.projection, extent});
    EXPECT_EQ(scene.camera.projection, Projection::Orthographic);
    const ref::GroundTruth truth = ref::renderGroundTruth(scene, options);
    EXPECT_LT(maxAbsDifference(drawn, truth.rgba), 1e-3);
    double alpha = 0.0;
    for (std::size_t i = 3; i < drawn.size(); i += 4) alpha += drawn[i];
    EXPECT_GT(alpha, 40.0);
  }
}

TEST_F(RenderTest, AHostsOrthographicProjectionDrawsTheReferencesImage) {
  expectTheHostsOrthographicViewToDrawTheReferencesImage<SplatRenderer>();
}

TEST_F(RenderTest, AHostsOrthographicProjectionDrawsTheReferencesImageWithTheComputeBackend) {
  expectTheHostsOrthographicViewToDrawTheReferencesImage<ComputeSplatRenderer>();
}

}  // namespace
}  // namespace psplat::test

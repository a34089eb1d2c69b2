// A host's jittered (temporal anti-aliasing) and asymmetric (VR) projections drawn on the device
// by either backend through SplatRenderer / ComputeSplatRenderer::prepare(scene, settings,
// hostView), against the float64 reference rendered with the same camera (its principal point),
// and one splat's energy centroid moving by the jitter. Validation layer on (RenderTest).
#include <cmath>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "engine_fixture.h"
#include "host_frame.h"
#include "reference/ground_truth.h"

namespace psplat::test {
namespace {

constexpr VkExtent2D kExtent{64, 48};

// The usual TAA recipe: the projection offset by (jx, jy) pixels in the framebuffer.
glm::dmat4 jittered(const glm::dmat4& p, glm::dvec2 jitter) {
  return glm::translate(glm::dmat4(1.0),
                        glm::dvec3(2.0 * jitter.x / kExtent.width, 2.0 * jitter.y / kExtent.height, 0.0)) * p;
}

// A VR eye's frustum with square pixels on 64 x 48 (0.8 n by 0.6 n at the near plane), y
// flipped for Vulkan: its axis 16 px left of the centre and 4.8 px above it.
glm::dmat4 vrFrustum() {
  const double n = 0.1;
  return glm::scale(glm::dmat4(1.0), glm::dvec3(1.0, -1.0, 1.0)) *
         glm::frustumRH_ZO(-0.2 * n, 0.6 * n, -0.36 * n, 0.24 * n, n, 100.0);
}

struct Projection {
  std::string name;
  glm::dmat4 matrix;
};

std::vector<Projection> projections() {
  const glm::dmat4 plain = hostProjection(60.0, kExtent, 0.1, 100.0);
  return {{"jittered 0.37, -0.21", jittered(plain, {0.37, -0.21})},
          {"jittered -0.5, 0.5", jittered(plain, {-0.5, 0.5})},
          {"asymmetric vr frustum", vrFrustum()},
          {"asymmetric vr frustum jittered 0.5, -0.5", jittered(vrFrustum(), {0.5, -0.5})}};
}

double maxAbsDifference(const std::vector<float>& image, const std::vector<double>& reference) {
  EXPECT_EQ(image.size(), reference.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < std::min(image.size(), reference.size()); ++i)
    worst = std::max(worst, std::abs(double(image[i]) - reference[i]));
  return worst;
}

// Seven splats 2.5 to 4 units in front of the host's eye (kView looks down -z), 4 to 9 px wide.
Scene smallScene() {
  Scene scene;
  scene.name = "jitter";
  scene.kernel = {KernelType::Gaussian, 0.5};
  scene.composite = Composite::Xray;  // the reference sums, as the additive blend does
  for (int i = 0; i < 7; ++i) {
    Splat s;
    s.position = {std::sin(i * 1.9) * 1.4, std::cos(i * 1.3) * 0.9, -2.5 - 0.25 * i};
    s.color = {0.9f, 0.3f + 0.1f * i, 0.2f};
    s.alpha = 0.35f;
    scene.splats.push_back(s);
  }
  return scene;
}

template <class Renderer>
void expectTheReferencesImage() {
  // The exact footprint mapping is the reference's definition (the kernel's line integral along
  // each pixel's ray), without anti-aliasing widening; one sub-sample per pixel is the pixel's
  // centre, where the device evaluates. The bound is footprint_modes_test's for a mapping against
  // its float64 definition: the table's interpolation and float32 (lavapipe measures 2e-6).
  RenderSettings settings;
  settings.aa = AAMode::None;
  settings.footprint = FootprintMode::Exact;
  settings.composite = Composite::Xray;
  ref::GroundTruthOptions options;
  options.samples = 1;
  options.convergence = false;
  for (const Projection& projection : projections()) {
    SCOPED_TRACE(projection.name);
    Scene scene = smallScene();
    const std::vector<float> drawn = drawHostFrame<Renderer>(scene, settings, {kView, projection.matrix, kExtent});
    const ref::GroundTruth truth = ref::renderGroundTruth(scene, options);
    EXPECT_LT(maxAbsDifference(drawn, truth.rgba), 1e-3);
    double alpha = 0.0;
    for (std::size_t i = 3; i < drawn.size(); i += 4) alpha += drawn[i];
    EXPECT_GT(alpha, 20.0);
    // The bound resolves the principal point: the reference without it is far off.
    Scene centred = scene;
    centred.camera.principalOffset = {0.0, 0.0};
    EXPECT_GT(maxAbsDifference(drawn, ref::renderGroundTruth(centred, options).rgba), 1e-2);
  }
}

TEST_F(RenderTest, AJitteredOrAsymmetricHostViewDrawsTheReferencesImage) { expectTheReferencesImage<SplatRenderer>(); }

TEST_F(RenderTest, AJitteredOrAsymmetricHostViewDrawsTheReferencesImageWithTheComputeBackend) {
  expectTheReferencesImage<ComputeSplatRenderer>();
}

// The alpha-weighted mean of the pixel centres.
glm::dvec2 energyCentroid(const std::vector<float>& rgba, VkExtent2D extent) {
  glm::dvec2 sum(0.0);
  double total = 0.0;
  for (std::uint32_t y = 0; y < extent.height; ++y)
    for (std::uint32_t x = 0; x < extent.width; ++x) {
      const double a = rgba[(std::size_t(y) * extent.width + x) * 4 + 3];
      sum += a * glm::dvec2(x + 0.5, y + 0.5);
      total += a;
    }
  EXPECT_GT(total, 10.0);
  return sum / total;
}

template <class Renderer>
void expectTheCentroidToMoveByTheJitter() {
  // One splat 8 px in radius, drawn with the plane mapping, whose footprint is the same at any
  // sub-pixel position: a jitter of the projection moves it, and its energy centroid, by the
  // jitter. The cubic B-spline's footprint falls smoothly to zero, so sampling it at pixel
  // centres biases its centroid by about 1e-6 px at this size; the Gaussian's, cut at 3 sigma,
  // by up to 2e-3 px, more than the bound. The bound is 1e-3 px, not 1e-6, because the device
  // computes in float32: the centre, its footprint coordinates and every pixel's alpha are
  // rounded to 24 bits, and Vulkan lets a device's division and square root err by ulps (lavapipe,
  // whose are correctly rounded, measures 4e-7 px).
  const glm::dmat4 plain = hostProjection(60.0, kExtent, 0.1, 100.0);
  const double f = 0.5 * kExtent.height / std::tan(glm::radians(30.0));
  Scene scene;
  scene.kernel = {KernelType::Cubic, 8.0 * 3.0 / f};
  scene.composite = Composite::Xray;
  Splat s;
  s.position = {-0.13, 0.07, -3.0};
  s.alpha = 0.8f;
  scene.splats = {s};
  RenderSettings settings;
  settings.aa = AAMode::None;
  settings.kernel = KernelType::Cubic;
  settings.composite = Composite::Xray;
  const glm::dvec2 still = energyCentroid(drawHostFrame<Renderer>(scene, settings, {kView, plain, kExtent}), kExtent);
  // Where the host's projection puts the centre.
  const glm::dvec4 clip = plain * kView * glm::dvec4(s.position, 1.0);
  const glm::dvec2 host((clip.x / clip.w + 1.0) * 0.5 * kExtent.width, (clip.y / clip.w + 1.0) * 0.5 * kExtent.height);
  EXPECT_NEAR(still.x, host.x, 1e-3);
  EXPECT_NEAR(still.y, host.y, 1e-3);
  for (const glm::dvec2 jitter : {glm::dvec2(0.5, -0.5), glm::dvec2(-0.5, 0.5), glm::dvec2(0.37, -0.21)}) {
    SCOPED_TRACE(testing::Message() << "jitter " << jitter.x << ", " << jitter.y);
    const HostView host{kView, jittered(plain, jitter), kExtent};
    const glm::dvec2 moved = energyCentroid(drawHostFrame<Renderer>(scene, settings, host), kExtent);
    EXPECT_NEAR(moved.x - still.x, jitter.x, 1e-3);
    EXPECT_NEAR(moved.y - still.y, jitter.y, 1e-3);
  }
}

TEST_F(RenderTest, AJitterMovesASplatsEnergyCentroidByTheJitter) { expectTheCentroidToMoveByTheJitter<SplatRenderer>(); }

TEST_F(RenderTest, AJitterMovesASplatsEnergyCentroidByTheJitterWithTheComputeBackend) {
  expectTheCentroidToMoveByTheJitter<ComputeSplatRenderer>();
}

}  // namespace
}  // namespace psplat::test

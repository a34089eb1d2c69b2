// The compute backend through the embedding API: a host's view and projection (HostView),
// frames in flight, pipelines made before recording, and a psplat::Error with one sentence for
// what it cannot do, with the raster backend's contract where it applies (docs/embedding.md,
// "Either backend").
#include <cmath>
#include <cstring>
#include <functional>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/compute_renderer.h"
#include "engine/host_view.h"
#include "engine/resources.h"
#include "engine/vk_check.h"
#include "engine_fixture.h"
#include "tests/common/lavapipe.h"
#include "host_frame.h"
#include "model/error.h"

namespace psplat::test {
namespace {

double maxAbsDifference(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  EXPECT_EQ(a.size(), b.size());
  double worst = 0.0;
  for (std::size_t i = 0; i + 4 <= std::min(a.size(), b.size()); i += 4) {
    float x, y;
    std::memcpy(&x, &a[i], 4);
    std::memcpy(&y, &b[i], 4);
    worst = std::max(worst, double(std::fabs(x - y)));
  }
  return worst;
}

double alphaSum(const std::vector<std::uint8_t>& rgba32f) {
  double sum = 0.0;
  for (std::size_t i = 12; i + 4 <= rgba32f.size(); i += 16) {
    float a;
    std::memcpy(&a, &rgba32f[i], 4);
    sum += a;
  }
  return sum;
}


// The tolerance for the two backends (premultiplied rgba32f, max abs): the same float32
// set-up, the same order, the blend in the shader's float32 against the rasterizer's.
TEST_F(RenderTest, AHostViewDrawsTheSameImageWithEitherBackend) {
  PSPLAT_SKIP_UNLESS_LAVAPIPE();
  Context& ctx = sharedContext();
  const VkExtent2D extent{48, 40};
  const HostView host{glm::lookAtRH(glm::dvec3(1.0, 2.0, 3.0), glm::dvec3(0.3, 0.2, -4.0), glm::dvec3(0, 1, 0)),
                      hostProjection(70.0, extent, 0.01, 100.0), extent};
  Scene scene = cloud(60, -3.0, true);
  scene.splats[0].radius = 30.0f;  // wider than the largest point: the raster's quad path too
  for (Composite composite : {Composite::Over, Composite::Xray}) {
    SCOPED_TRACE(int(composite));
    RenderSettings settings;
    settings.composite = composite;
    SplatRenderer raster(ctx, RendererOptions{VK_FORMAT_R32G32B32A32_SFLOAT});
    ComputeSplatRenderer compute(ctx, RendererOptions{VK_FORMAT_R32G32B32A32_SFLOAT});
    HostTarget rasterFrame(ctx, VK_FORMAT_R32G32B32A32_SFLOAT, extent);
    HostTarget computeFrame(ctx, VK_FORMAT_R32G32B32A32_SFLOAT, extent);
    raster.prepare(scene, settings, host);
    rasterFrame.submit(raster);
    settings.backend = Backend::Compute;
    const FrameStats stats = compute.prepare(scene, settings, host);
    EXPECT_EQ(stats.splatsDrawn, scene.splats.size());
    computeFrame.submit(compute);
    const auto expected = rasterFrame.wait();
    const auto drawn = computeFrame.wait();
    EXPECT_GT(alphaSum(expected), 5.0);
    EXPECT_LE(maxAbsDifference(drawn, expected), 1e-4);
  }
}

TEST_F(RenderTest, ComputeFrameSlotsAlternateWithoutWaitingAndDrawWhatOneSlotDraws) {
  // Two frame slots, each submitted without waiting; the second grows every buffer and changes
  // the footprint table while the first is still pending. Freeing anything the first reads
  // would be a validation error (RenderTest's check). Each frame must equal, byte for byte, what
  // a one-slot renderer that waits after every frame draws.
  Context& ctx = sharedContext();
  const VkExtent2D extent{40, 30};
  const HostView host{kView, hostProjection(60.0, extent, 0.01, 100.0), extent};
  RendererOptions options{VK_FORMAT_R32G32B32A32_SFLOAT};
  ComputeSplatRenderer renderer(ctx, options);
  EXPECT_EQ(renderer.framesInFlight(), 2u);
  HostTarget frames[2] = {{ctx, VK_FORMAT_R32G32B32A32_SFLOAT, extent}, {ctx, VK_FORMAT_R32G32B32A32_SFLOAT, extent}};
  Scene scenes[2] = {cloud(10, -3.0, true), cloud(400, -2.5, true)};
  RenderSettings settings[2];
  settings[1].lutEntries = 64;
  std::vector<std::uint8_t> drawn[2][2];  // [round][slot]
  for (int round = 0; round < 2; ++round)
    for (std::uint32_t i = 0; i < 2; ++i) {
      if (round > 0) drawn[round - 1][i] = frames[i].wait();  // the host's wait for the slot's fence
      renderer.beginFrame(i);
      EXPECT_EQ(renderer.currentFrame(), i);
      renderer.prepare(scenes[i], settings[(i + round) % 2], host);
      frames[i].submit(renderer);
    }
  for (std::uint32_t i = 0; i < 2; ++i) drawn[1][i] = frames[i].wait();

  options.framesInFlight = 1;
  ComputeSplatRenderer oneSlot(ctx, options);
  HostTarget frame(ctx, VK_FORMAT_R32G32B32A32_SFLOAT, extent);
  for (int round = 0; round < 2; ++round)
    for (std::uint32_t i = 0; i < 2; ++i) {
      oneSlot.prepare(scenes[i], settings[(i + round) % 2], host);
      frame.submit(oneSlot);
      const auto expected = frame.wait();
      EXPECT_GT(alphaSum(expected), 0.5);
      EXPECT_EQ(drawn[round][i], expected) << "round " << round << ", slot " << i;
    }
  expectFrameSlotMisuseRefused(renderer, scenes[0], settings[0], host);
}

TEST_F(RenderTest, ComputeWarmUpLeavesNothingToCompileAndRecordingNeverCompiles) {
  Context& ctx = sharedContext();
  const VkExtent2D extent{40, 30};
  const HostView host{kView, hostProjection(60.0, extent, 0.01, 100.0), extent};
  Scene scene = cloud(30, -3.0, true);
  RenderSettings settings;
  settings.kernel = KernelType::Cubic;
  settings.backend = Backend::Compute;
  HostTarget frame(ctx, VK_FORMAT_R8G8B8A8_UNORM, extent);
  {
    ComputeSplatRenderer renderer(ctx, RendererOptions{VK_FORMAT_R8G8B8A8_UNORM});
    renderer.warmUp(settings);
    const std::size_t warmed = renderer.pipelineCount();
    EXPECT_EQ(warmed, 2u);  // spheres and ellipsoids
    renderer.prepare(scene, settings, host);
    EXPECT_EQ(renderer.pipelineCount(), warmed);
    frame.submit(renderer);
    frame.wait();
    EXPECT_EQ(renderer.pipelineCount(), warmed);
  }
  {
    ComputeSplatRenderer renderer(ctx, RendererOptions{VK_FORMAT_R8G8B8A8_UNORM});
    renderer.prepare(scene, settings, host);  // not warmed up: prepare compiles what it needs
    EXPECT_EQ(renderer.pipelineCount(), 1u);
    frame.submit(renderer);
    frame.wait();
    EXPECT_EQ(renderer.pipelineCount(), 1u);
  }
}

TEST_F(RenderTest, BadComputeHostInputIsAnErrorWithOneSentence) {
  Context& ctx = sharedContext();
  // A format it cannot write; a depth attachment, which only the raster backend tests against.
  EXPECT_TRUE(throwsOneSentence(
      [&] { ComputeSplatRenderer r(ctx, VK_FORMAT_R32G32B32A32_UINT); },
      "the compute backend writes rgba8, rgba16, rgba16f or rgba32f targets, not VkFormat 107"));
  const RendererOptions depth{VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_D32_SFLOAT};
  EXPECT_TRUE(throwsOneSentence(
      [&] { ComputeSplatRenderer r(ctx, depth); },
      "the compute backend has no depth test against a host's depth attachment (depth format VkFormat 126"));
  EXPECT_TRUE(throwsOneSentence([&] { ComputeSplatRenderer r(ctx, depth); },
                                "; draw with the raster backend (SplatRenderer) to test depth"));
  RendererOptions noFrames{VK_FORMAT_R8G8B8A8_UNORM};
  noFrames.framesInFlight = 0;
  EXPECT_TRUE(throwsOneSentence([&] { ComputeSplatRenderer r(ctx, noFrames); }, "framesInFlight is 0"));

  ComputeSplatRenderer renderer(ctx, RendererOptions{VK_FORMAT_R8G8B8A8_UNORM});
  // Recording with nothing prepared: refused before anything reaches the command buffer.
  EXPECT_TRUE(throwsOneSentence([&] { renderer.record(VK_NULL_HANDLE, VK_NULL_HANDLE, {4, 3}); },
                                "ComputeSplatRenderer::record was called with no prepared frame"));
  Scene scene = cloud(5, -3.0, true);
  // A zero extent, from the host's view or the target; a target of another size.
  EXPECT_TRUE(throwsOneSentence(
      [&] { renderer.prepare(scene, RenderSettings{}, {kView, hostProjection(60, {4, 3}, 0.1, 10), {0, 0}}); },
      "extent is 0x0"));
  renderer.prepare(scene, RenderSettings{}, {kView, hostProjection(60, {4, 3}, 0.1, 10), {4, 3}});
  EXPECT_TRUE(throwsOneSentence([&] { renderer.record(VK_NULL_HANDLE, VK_NULL_HANDLE, {0, 3}); },
                                "the target extent is 0x3"));
  EXPECT_TRUE(throwsOneSentence([&] { renderer.record(VK_NULL_HANDLE, VK_NULL_HANDLE, {8, 6}); },
                                "the compute backend's target is 8x6 but the prepared scene is 4x3"));
  // What hostCamera refuses, the compute backend refuses with the same sentence: an orthographic
  // projection of 2 x 2 units on a 4 x 3 target has non-square pixels.
  EXPECT_TRUE(throwsOneSentence([&] {
    renderer.prepare(scene, RenderSettings{}, {kView, glm::orthoRH_ZO(-1.0, 1.0, -1.0, 1.0, 0.1, 10.0), {4, 3}});
  }, "the host's orthographic projection has non-square pixels on a 4x3 target"));
}

}  // namespace
}  // namespace psplat::test

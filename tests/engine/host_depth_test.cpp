// The expected depth written into a host's depth attachment (recordLayerDepth,
// engine/layer_depth.h), on both backends, for conventional and reverse-Z projections,
// perspective and orthographic: at
// the centre pixel of a single opaque splat on the host's view axis, the host depth image holds
// the host projection of the expected depth, a + b / Z (orthographic a + b Z), to float32 precision (and Z is the
// splat's depth); every pixel with a splat holds that of its own Z; every empty pixel holds the
// far plane's value, 1 or 0. Validation layer on.
#include <cstring>

#include "core/layers.h"
#include "engine_fixture.h"
#include "engine/renderer_parts.h"
#include "host_frame.h"

using namespace psplat;
using namespace psplat::test;

namespace {

constexpr VkExtent2D kExtent{9, 9};  // pixel (4, 4)'s centre lies on the view axis

// One opaque splat at eye depth 5 on the host's view axis (kView looks down -z).
Scene axisSplat() {
  Scene scene;
  scene.kernel = {KernelType::Gaussian, 2.0};  // about 3 px at depth 5
  scene.aa = AAMode::None;
  Splat s;
  s.position = {0.0, 0.0, -5.0};
  s.alpha = 1.0f;
  scene.splats.push_back(s);
  return scene;
}

struct DepthFrame {
  std::vector<float> depth;
  PixelLayers layers;
};

// The host's frame: psplat's colour (record), then its expected depth into a D32 depth image,
// read back after the fence.
template <class Renderer>
DepthFrame drawDepth(Renderer& renderer, const Scene& scene, const HostView& host) {
  Context& ctx = sharedContext();
  RenderSettings settings;
  settings.aa = scene.aa;
  settings.layers = true;
  renderer.setScene(scene);
  renderer.prepare(settings, host);
  Image colour = createColorTarget(ctx, VK_FORMAT_R32G32B32A32_SFLOAT, kExtent);
  Image depth = createTargetImage(ctx, VK_FORMAT_D32_SFLOAT, kExtent,
                                  VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                  VK_IMAGE_ASPECT_DEPTH_BIT, "host depth");
  Buffer readback = createBuffer(ctx, 4 * kExtent.width * kExtent.height, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                 MemoryUse::Readback, "host depth read-back");
  UniqueCommandPool pool = createCommandPool(ctx);
  VkCommandBuffer cmd = allocateCommandBuffer(ctx, pool.get());
  UniqueFence fence = createFence(ctx);
  beginOneTimeCommands(ctx, cmd);
  if constexpr (std::is_same_v<Renderer, SplatRenderer>) {
    imageBarrier(ctx, cmd, colour.image.get(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                 VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                 VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    renderer.record(cmd, colour.view.get(), kExtent, /*clear=*/true);
  } else {
    imageBarrier(ctx, cmd, colour.image.get(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                 VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
    renderer.record(cmd, colour.image.get(), kExtent);
  }
  imageBarrier(ctx, cmd, depth.image.get(), VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
               VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE,
               VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
               VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);
  renderer.recordLayerDepth(cmd, depth.view.get(), VK_FORMAT_D32_SFLOAT);
  imageBarrier(ctx, cmd, depth.image.get(), VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
               VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
               VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 0, 1};
  region.imageExtent = {kExtent.width, kExtent.height, 1};
  vkCmdCopyImageToBuffer(cmd, depth.image.get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback.buffer.get(), 1, &region);
  memoryBarrier(ctx, cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                VK_ACCESS_2_HOST_READ_BIT);
  PSPLAT_VK_CHECK(vkEndCommandBuffer(cmd));
  submitAndWait(ctx, cmd, fence.get());
  DepthFrame out;
  readback.invalidate();
  out.depth.resize(kExtent.width * kExtent.height);
  std::memcpy(out.depth.data(), readback.mapped, out.depth.size() * sizeof(float));
  out.layers = renderer.readLayers();
  return out;
}

class HostDepth : public RenderTest {
 protected:
  template <class Renderer>
  void check(Renderer& renderer, const char* name) {
    const glm::dmat4 conventional = hostProjection(60.0, kExtent, 0.5, 50.0);
    const glm::dmat4 reverse = hostProjection(60.0, kExtent, 50.0, 0.5);  // z = 1 at the near plane
    // Orthographic, 9 x 9 world units (m = 1 px a unit: the splat 4 px wide), Vulkan's y down: z = a + b Z.
    const glm::dmat4 flipY = glm::scale(glm::dmat4(1.0), glm::dvec3(1.0, -1.0, 1.0));
    const glm::dmat4 ortho = flipY * glm::orthoRH_ZO(-4.5, 4.5, -4.5, 4.5, 0.5, 50.0);
    const glm::dmat4 orthoReverse = flipY * glm::orthoRH_ZO(-4.5, 4.5, -4.5, 4.5, 50.0, 0.5);
    const struct {
      const char* what;
      glm::dmat4 projection;
      float far;
    } cases[] = {{"conventional", conventional, 1.0f},
                 {"reverse-Z", reverse, 0.0f},
                 {"orthographic", ortho, 1.0f},
                 {"orthographic reverse-Z", orthoReverse, 0.0f}};
    for (const auto& [what, projection, far] : cases) {
      SCOPED_TRACE(std::string(name) + ", " + what);
      const HostView host{kView, projection, kExtent};
      const HostCamera camera = hostCamera(host);
      const bool orthographic = camera.camera.projection == Projection::Orthographic;
      ASSERT_EQ(orthographic, std::string(what).rfind("orthographic", 0) == 0);
      const DepthFrame f = drawDepth(renderer, axisSplat(), host);
      const std::size_t centre = 4 * kExtent.width + 4;
      ASSERT_EQ(f.layers.id[centre], 0u);
      EXPECT_NEAR(f.layers.depth[centre], 5.0f, 1e-5f);
      std::size_t lit = 0, empty = 0;
      for (std::size_t p = 0; p < f.depth.size(); ++p) {
        if (f.layers.id[p] == kNoSplat) {
          EXPECT_EQ(f.depth[p], far) << p;
          ++empty;
          continue;
        }
        ++lit;
        // The host's projection of the expected depth, in float32 (one rounding of each step).
        const double z = double(f.layers.depth[p]);
        const double expected = orthographic ? camera.depthScale + camera.depthOffset * z
                                             : camera.depthScale + camera.depthOffset / z;
        EXPECT_NEAR(f.depth[p], expected, 4e-7) << p;
        // The host's own matrix at the point on its view axis at that depth: the same value.
        const glm::dvec4 clip = projection * glm::dvec4(0.0, 0.0, -z, 1.0);
        EXPECT_NEAR(f.depth[p], clip.z / clip.w, 4e-7) << p;
      }
      EXPECT_GT(lit, 4u);
      EXPECT_GT(empty, 4u);
    }
  }
};

TEST_F(HostDepth, TheRasterBackendWritesTheHostProjectionOfTheExpectedDepth) {
  SplatRenderer renderer(sharedContext(), colourOnly(VK_FORMAT_R32G32B32A32_SFLOAT));
  check(renderer, "raster");
}

TEST_F(HostDepth, TheComputeBackendWritesTheHostProjectionOfTheExpectedDepth) {
  RendererOptions options = colourOnly(VK_FORMAT_R32G32B32A32_SFLOAT);
  options.backend = Backend::Compute;
  ComputeSplatRenderer renderer(sharedContext(), options);
  check(renderer, "compute");
}

TEST_F(HostDepth, AFrameWithoutLayersOrAHostViewIsRefusedWithASentence) {
  SplatRenderer renderer(sharedContext(), colourOnly(VK_FORMAT_R32G32B32A32_SFLOAT));
  const Scene scene = axisSplat();
  renderer.setScene(scene);
  renderer.prepare(RenderSettings{}, HostView{kView, hostProjection(60.0, kExtent, 0.5, 50.0), kExtent});
  EXPECT_TRUE(throwsOneSentence([&] { renderer.recordLayerDepth(VK_NULL_HANDLE, VK_NULL_HANDLE, VK_FORMAT_D32_SFLOAT); },
                                "recordLayerDepth needs a frame prepared with RenderSettings::layers"));
}

}  // namespace

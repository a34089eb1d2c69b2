// The API a host engine draws with: its own view and projection (HostView), its depth
// attachment, frames in flight, pipelines made before recording, a staging upload, and a
// psplat::Error with one sentence for what psplat cannot do.
#include <cmath>
#include <cstring>
#include <optional>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/host_view.h"
#include "engine/resources.h"
#include "engine/vk_check.h"
#include "engine_fixture.h"
#include "host_frame.h"
#include "model/error.h"

namespace psplat::test {
namespace {

glm::dvec3 hostPixel(const HostView& host, glm::dvec3 world) {
  const glm::dvec4 clip = host.projection * host.view * glm::dvec4(world, 1.0);
  const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
  return {(ndc.x + 1.0) * 0.5 * host.extent.width, (ndc.y + 1.0) * 0.5 * host.extent.height, ndc.z};
}


TEST(HostCamera, PutsEverySplatCentreWhereTheHostsProjectionPutsIt) {
  const VkExtent2D extent{320, 200};
  const glm::dmat4 view = glm::lookAtRH(glm::dvec3(1.0, 2.0, -3.0), glm::dvec3(0.5, 0.3, 4.0), glm::dvec3(0, 1, 0));
  // Vulkan depth, OpenGL depth (-1..1) and reverse-Z: all the same pixels.
  glm::dmat4 gl = glm::perspectiveRH_NO(glm::radians(50.0), 1.6, 0.5, 50.0);
  gl[1][1] *= -1.0;
  glm::dmat4 reverse = hostProjection(50.0, extent, 50.0, 0.5);  // near and far swapped: z = 1 at the eye
  struct Case {
    const char* name;
    glm::dmat4 view, projection;
  } cases[] = {{"vulkan", view, hostProjection(50.0, extent, 0.5, 50.0)}, {"gl depth", view, gl},
               {"reverse z", view, reverse}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const HostView host{c.view, c.projection, extent};
    const HostCamera camera = hostCamera(host);
    Scene scene;
    scene.camera = camera.camera;
    scene.image = camera.image;
    const PrimitiveFrame frame = makePrimitiveFrame(scene, {});
    EXPECT_NEAR(frame.view.focalPx, 0.5 * extent.height / std::tan(glm::radians(25.0)), 1e-9);
    for (int i = 0; i < 20; ++i) {
      Splat s;
      s.position = {0.5 + std::sin(i * 1.7) * 3.0, 0.3 + std::cos(i * 0.9) * 2.0, 4.0 + 0.8 * i};
      scene.splats = {s};
      const ProjectedSplat projected = projectSplat(frame, scene, 0);
      const glm::dvec3 expected = hostPixel(host, s.position);
      EXPECT_NEAR(projected.centerPx.x, expected.x, 1e-9);
      EXPECT_NEAR(projected.centerPx.y, expected.y, 1e-9);
      // The depth the splats are tested at is the host's depth of the centre.
      EXPECT_NEAR(camera.depthScale + camera.depthOffset / projected.depth, expected.z, 1e-12);
    }
  }
}

TEST(HostCamera, PutsEverySplatCentreWhereTheHostsOrthographicProjectionPutsIt) {
  const VkExtent2D extent{320, 200};
  const glm::dmat4 view = glm::lookAtRH(glm::dvec3(1.0, 2.0, -3.0), glm::dvec3(0.5, 0.3, 4.0), glm::dvec3(0, 1, 0));
  const glm::dmat4 flipY = glm::scale(glm::dmat4(1.0), glm::dvec3(1.0, -1.0, 1.0));
  // 6.4 x 4 world units (square pixels, m = 50 px a unit), depth 0.5 to 50: Vulkan depth, OpenGL
  // depth (-1..1, of which Vulkan keeps 0..1: near -50 and far 50 put z = 0 at the eye),
  // reverse-Z, an off-centre volume and one jittered by (0.37, -0.21) px.
  const glm::dmat4 vulkan = flipY * glm::orthoRH_ZO(-3.2, 3.2, -2.0, 2.0, 0.5, 50.0);
  const glm::dmat4 gl = flipY * glm::orthoRH_NO(-3.2, 3.2, -2.0, 2.0, -50.0, 50.0);
  const glm::dmat4 reverse = flipY * glm::orthoRH_ZO(-3.2, 3.2, -2.0, 2.0, 50.0, 0.5);
  const glm::dmat4 offCentre = flipY * glm::orthoRH_ZO(-2.2, 4.2, -1.5, 2.5, 0.5, 50.0);
  const glm::dmat4 jittered =
      glm::translate(glm::dmat4(1.0), glm::dvec3(2.0 * 0.37 / extent.width, 2.0 * -0.21 / extent.height, 0.0)) * vulkan;
  struct Case {
    const char* name;
    glm::dmat4 projection;
    double nearDepth;
  } cases[] = {{"vulkan", vulkan, 0.5}, {"gl depth", gl, 0.0}, {"reverse z", reverse, 0.5},
               {"off-centre", offCentre, 0.5}, {"jittered", jittered, 0.5}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const HostView host{view, c.projection, extent};
    const HostCamera camera = hostCamera(host);
    EXPECT_EQ(camera.camera.projection, Projection::Orthographic);
    EXPECT_NEAR(camera.camera.orthoHeight, 4.0, 1e-12);
    EXPECT_NEAR(camera.camera.nearDepth, c.nearDepth, 1e-12);
    Scene scene;
    scene.camera = camera.camera;
    scene.image = camera.image;
    const PrimitiveFrame frame = makePrimitiveFrame(scene, {});
    EXPECT_NEAR(frame.view.focalPx, 50.0, 1e-9);
    const f32::SplatFrame f32 = splatFrame32(frameParams(frame, 4096));
    for (int i = 0; i < 20; ++i) {
      Splat s;
      s.position = {0.5 + std::sin(i * 1.7) * 3.0, 0.3 + std::cos(i * 0.9) * 2.0, 4.0 + 0.8 * i};
      scene.splats = {s};
      const ProjectedSplat projected = projectSplat(frame, scene, 0);
      const glm::dvec3 expected = hostPixel(host, s.position);
      EXPECT_NEAR(projected.centerPx.x, expected.x, 1e-6);
      EXPECT_NEAR(projected.centerPx.y, expected.y, 1e-6);
      // The depth the splats are tested at is the host's depth of the centre, affine in d.
      EXPECT_NEAR(camera.depthScale + camera.depthOffset * projected.depth, expected.z, 1e-12);
      // And the float32 set-up the vertex stage makes, to float32's precision.
      const gpu::GpuSplat g = gpuSplat(scene, 0, frame.view);
      const f32::SplatSetup setup = f32::setupSphere(glm::vec3(g.relPosition), g.relPosition.w, f32, PSPLAT_AA_NONE,
                                                     PSPLAT_FOOTPRINT_PLANE);
      EXPECT_NEAR(setup.center.x, expected.x, 1e-4);
      EXPECT_NEAR(setup.center.y, expected.y, 1e-4);
    }
  }
}

TEST(HostCamera, RefusesWhatPsplatCannotDrawWithOneSentence) {
  const VkExtent2D extent{64, 48};
  const glm::dmat4 view = glm::lookAtRH(glm::dvec3(0, 0, 5), glm::dvec3(0, 0, 0), glm::dvec3(0, 1, 0));
  const glm::dmat4 good = hostProjection(60.0, extent, 0.1, 10.0);
  glm::dmat4 ortho = glm::orthoRH_ZO(-1.0, 1.0, -1.0, 1.0, 0.1, 10.0);  // 64 x 48 px over 2 x 2 units
  // Square pixels but y not flipped for Vulkan: the image's view direction points away from the
  // volume, which lies wholly behind the eye.
  const glm::dmat4 orthoUnflipped = glm::orthoRH_ZO(-4.0 / 3.0, 4.0 / 3.0, -1.0, 1.0, 0.1, 10.0);
  glm::dmat4 oblique = glm::scale(glm::dmat4(1.0), glm::dvec3(1.0, -1.0, 1.0)) * orthoUnflipped;
  oblique[2][0] = 0.1;  // x shifts with depth: an oblique parallel projection
  // Off-centre (an asymmetric frustum, square pixels on 64 x 48, y flipped for Vulkan): accepted,
  // its principal point 1/3 of the half-width left of the centre and 1/5 of the half-height down.
  const glm::dmat4 offCentre = glm::scale(glm::dmat4(1.0), glm::dvec3(1.0, -1.0, 1.0)) *
                               glm::frustumRH_ZO(-0.05, 0.1, -0.045, 0.0675, 0.1, 10.0);
  glm::dmat4 depthShifted = good;  // a constant in clip x: a shift of [3][0] / w
  depthShifted[3][0] = 0.05;
  glm::dmat4 skewed = good;
  skewed[1][0] = 0.2;
  glm::dmat4 unflipped = good;
  unflipped[1][1] *= -1.0;
  const glm::dmat4 stretched = hostProjection(60.0, {64, 64}, 0.1, 10.0);  // the aspect of another target
  const glm::dmat4 scaledView = glm::scale(view, glm::dvec3(2.0));
  // A left-handed host (its world's x mirrored against psplat's right-handed eye space).
  const glm::dmat4 leftView = glm::lookAtLH(glm::dvec3(0, 0, 5), glm::dvec3(0, 0, 0), glm::dvec3(0, 1, 0));
  glm::dmat4 left = glm::perspectiveLH_ZO(glm::radians(60.0), 64.0 / 48.0, 0.1, 10.0);
  left[1][1] *= -1.0;
  struct Case {
    HostView host;
    const char* message;
  } cases[] = {{{view, good, {0, 48}}, "extent is 0x48"},
               {{view, ortho, extent}, "orthographic projection has non-square pixels"},
               {{view, orthoUnflipped, extent}, "whole depth range 0..1 behind the eye"},
               {{view, oblique, extent}, "orthographic projection is skewed, oblique"},
               {{view, depthShifted, extent}, "adds a constant to clip x or y"},
               {{view, skewed, extent}, "skewed"},
               {{view, unflipped, extent}, "mirror the image"},
               {{leftView, left, extent}, "mirror the image"},
               {{view, stretched, extent}, "non-square pixels"},
               {{scaledView, good, extent}, "view matrix is not a rotation and a translation"}};
  for (const Case& c : cases) {
    const std::string error = errorOf([&] { hostCamera(c.host); });
    EXPECT_NE(error.find(c.message), std::string::npos) << "expected \"" << c.message << "\", got \"" << error << "\"";
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  }
  EXPECT_NO_THROW(hostCamera({view, good, extent}));
  const HostCamera asymmetric = hostCamera({view, offCentre, extent});
  EXPECT_NEAR(asymmetric.camera.principalOffset.x, -32.0 / 3.0, 1e-9);
  EXPECT_NEAR(asymmetric.camera.principalOffset.y, 24.0 / 5.0, 1e-9);
}

// A host's frame (host_frame.h) with its depth target, cleared, psplat's draws recorded inside
// its own rendering.
class HostFrame : public HostSubmission {
 public:
  HostFrame(Context& ctx, VkFormat colorFormat, VkFormat depthFormat, VkExtent2D extent)
      : HostSubmission(ctx, colorFormat, extent) {
    if (depthFormat != VK_FORMAT_UNDEFINED) depth_ = createDepthTarget(ctx, depthFormat, extent);
  }

  // Record and submit (no wait). The depth target is cleared to `clearDepth`, and then `nearRect`
  // to `nearDepth`, standing in for the host's opaque geometry.
  // With `ownPass`, the host ends its rendering after its geometry and psplat draws a pass of its
  // own on the same images (record with the depth view), as a render-pass host would.
  void submit(SplatRenderer& renderer, float clearDepth = 1.0f, std::optional<VkRect2D> nearRect = {},
              float nearDepth = 0.0f, bool ownPass = false) {
    submitWith([&](VkCommandBuffer cmd) {
      if (!ownPass) renderer.recordUpload(cmd);
      imageBarrier(ctx_, cmd, color_.image.get(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                   VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                   VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT);
      VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
      color.imageView = color_.view.get();
      color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
      color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
      color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
      VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
      VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
      info.renderArea = {{0, 0}, extent_};
      info.layerCount = 1;
      info.colorAttachmentCount = 1;
      info.pColorAttachments = &color;
      if (depth_.image) {
        imageBarrier(ctx_, cmd, depth_.image.get(), VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                     VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE,
                     VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                     VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);
        depth.imageView = depth_.view.get();
        depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
        depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
        depth.storeOp = ownPass ? VK_ATTACHMENT_STORE_OP_STORE : VK_ATTACHMENT_STORE_OP_DONT_CARE;
        depth.clearValue.depthStencil = {clearDepth, 0};
        info.pDepthAttachment = &depth;
      }
      vkCmdBeginRendering(cmd, &info);
      if (nearRect) {
        VkClearAttachment clear{VK_IMAGE_ASPECT_DEPTH_BIT, 0, {}};
        clear.clearValue.depthStencil = {nearDepth, 0};
        VkClearRect rect{*nearRect, 0, 1};
        vkCmdClearAttachments(cmd, 1, &clear, 1, &rect);
      }
      if (ownPass) {
        vkCmdEndRendering(cmd);
        VkMemoryBarrier2 between{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
        between.srcStageMask =
            VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
        between.srcAccessMask = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
        between.dstStageMask = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT |
                               VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
        between.dstAccessMask = VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT |
                                VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT;
        VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
        dep.memoryBarrierCount = 1;
        dep.pMemoryBarriers = &between;
        vkCmdPipelineBarrier2(cmd, &dep);
        renderer.record(cmd, color_.view.get(), depth_.view.get(), extent_, /*clear=*/false);
      } else {
        renderer.recordDraws(cmd);
        vkCmdEndRendering(cmd);
      }
      imageBarrier(ctx_, cmd, color_.image.get(), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                   VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                   VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                   VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
    });
  }
  // Alpha of pixel (x, y) in the last read-back, for rgba32f or rgba8.
  float alpha(const std::vector<std::uint8_t>& bytes, std::uint32_t x, std::uint32_t y) const {
    const std::size_t at = (std::size_t(y) * extent_.width + x) * bytesPerPixel_;
    if (bytesPerPixel_ == 4) return bytes[at + 3] / 255.0f;
    float a;
    std::memcpy(&a, &bytes[at + 12], 4);
    return a;
  }

 private:
  Image depth_;
};


// With HostCamera's test above (the same centres as the host's matrices), this is the GPU side:
// a tilted host camera draws exactly what psplat's own camera built from it draws.
TEST_F(RenderTest, AHostViewDrawsTheHeadlessImageOfItsCamera) {
  Scene scene = cloud(40, -3.0);
  const VkExtent2D extent{48, 40};
  const HostView host{glm::lookAtRH(glm::dvec3(1.0, 2.0, 3.0), glm::dvec3(0.3, 0.2, -4.0), glm::dvec3(0, 1, 0)),
                      hostProjection(70.0, extent, 0.01, 100.0), extent};
  const HostCamera camera = hostCamera(host);
  scene.camera = camera.camera;
  scene.image = camera.image;
  RenderOptions options;
  const ImageData expected = render(scene, options).image;

  SplatRenderer renderer(sharedContext(), RendererOptions{VK_FORMAT_R8G8B8A8_UNORM});
  HostFrame frame(sharedContext(), VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_UNDEFINED, extent);
  renderer.prepare(scene, resolveSettings(scene, options), host);
  frame.submit(renderer);
  const auto drawn = frame.wait();
  ASSERT_EQ(drawn.size(), expected.raw.size());
  EXPECT_GT(channelSum(expected, 3), 1.0);
  std::size_t differing = 0;
  for (std::size_t i = 0; i < drawn.size(); ++i) differing += drawn[i] != expected.raw[i];
  EXPECT_EQ(differing, 0u);
}

// The host's opaque geometry stands in as a depth rectangle over the left half at eye depth 3.
// Splats at depth 5 are hidden there and drawn elsewhere; splats at depth 2 are drawn everywhere.
// `jitter`: the host's projection offset by that many pixels (temporal anti-aliasing).
void expectDepthTested(VkCompareOp compare, double nearZ, double farZ, float clearDepth, bool ownPass = false,
                       glm::dvec2 jitter = {0.0, 0.0}) {
  Context& ctx = sharedContext();
  const VkExtent2D extent{64, 48};
  const glm::dmat4 offset =
      glm::translate(glm::dmat4(1.0), glm::dvec3(2.0 * jitter.x / extent.width, 2.0 * jitter.y / extent.height, 0.0));
  const HostView host{kView, offset * hostProjection(60.0, extent, nearZ, farZ), extent};
  const HostCamera camera = hostCamera(host);
  const float meshDepth = float(camera.depthScale + camera.depthOffset / 3.0);
  RendererOptions options;
  options.colorFormat = VK_FORMAT_R8G8B8A8_UNORM;
  options.depthFormat = VK_FORMAT_D32_SFLOAT;
  options.depthCompare = compare;
  SplatRenderer renderer(ctx, options);
  HostFrame frame(ctx, VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_D32_SFLOAT, extent);
  const VkRect2D leftHalf{{0, 0}, {extent.width / 2, extent.height}};
  for (double depth : {5.0, 2.0}) {
    SCOPED_TRACE(depth);
    Scene scene;
    scene.spacing = 0.01;
    scene.kernel = {KernelType::Gaussian, 0.08 * depth};
    for (double x : {-0.25, 0.25}) {  // one splat in each half, well inside it
      Splat s;
      s.position = {x * depth, 0.0, -depth};
      scene.splats.push_back(s);
    }
    renderer.prepare(scene, RenderSettings{}, host);
    // The summed alpha of the left and the right half, with the host's geometry or without.
    auto halves = [&](std::optional<VkRect2D> geometry) {
      frame.submit(renderer, clearDepth, geometry, meshDepth, ownPass);
      const auto bytes = frame.wait();
      std::pair<double, double> sums{0.0, 0.0};
      for (std::uint32_t y = 0; y < extent.height; ++y)
        for (std::uint32_t x = 0; x < extent.width; ++x)
          (x < extent.width / 2 ? sums.first : sums.second) += frame.alpha(bytes, x, y);
      return sums;
    };
    const auto [left, right] = halves(leftHalf);
    EXPECT_GT(right, 3.0);
    if (depth > 3.0) {
      EXPECT_EQ(left, 0.0) << "splats behind the host's geometry must be hidden";
    } else if (jitter == glm::dvec2(0.0)) {
      EXPECT_NEAR(left, right, 0.02 * right) << "splats in front of the host's geometry must be drawn whole";
    } else {
      // The jitter moves the footprints against the halves' border, so the halves are no longer
      // mirror images: the left half must be what it is without the host's geometry.
      EXPECT_EQ(left, halves(std::nullopt).first) << "splats in front of the host's geometry must be drawn whole";
    }
  }
}

TEST_F(RenderTest, SplatsBehindTheHostsDepthAreHiddenAndThoseInFrontDrawn) {
  expectDepthTested(VK_COMPARE_OP_LESS_OR_EQUAL, 0.1, 100.0, 1.0f);
}

// A host with a classic render pass: psplat draws its own pass, loading the host's colour and depth.
TEST_F(RenderTest, ARecordedPassOfItsOwnLoadsAndTestsTheHostsDepth) {
  expectDepthTested(VK_COMPARE_OP_LESS_OR_EQUAL, 0.1, 100.0, 1.0f, /*ownPass=*/true);
}

TEST_F(RenderTest, ReverseZDepthTestsTheSameWithGreaterOrEqual) {
  expectDepthTested(VK_COMPARE_OP_GREATER_OR_EQUAL, 100.0, 0.1, 0.0f);  // near and far swapped: 1 at the eye
}

// A jitter moves clip x and y only: the splats' depth is still the host's, in either depth order.
TEST_F(RenderTest, AJitteredProjectionStillDepthTestsWithReverseZ) {
  expectDepthTested(VK_COMPARE_OP_GREATER_OR_EQUAL, 100.0, 0.1, 0.0f, false, {0.5, -0.5});
  expectDepthTested(VK_COMPARE_OP_GREATER_OR_EQUAL, 100.0, 0.1, 0.0f, false, {-0.37, 0.21});
  expectDepthTested(VK_COMPARE_OP_LESS_OR_EQUAL, 0.1, 100.0, 1.0f, false, {0.37, -0.21});
}

TEST_F(RenderTest, FramesInFlightGrowAndChangeTablesWithoutTouchingAPendingFrame) {
  // Two frame slots, each submitted without waiting; the second grows the splat buffers and
  // changes the footprint table while the first is still pending. Freeing anything the first
  // reads would be a validation error (RenderTest's check); each frame must equal the headless
  // rendering of the same splats.
  Context& ctx = sharedContext();
  const VkExtent2D extent{40, 30};
  const HostView host{kView, hostProjection(60.0, extent, 0.01, 100.0), extent};
  SplatRenderer renderer(ctx, RendererOptions{VK_FORMAT_R8G8B8A8_UNORM});
  HostFrame frames[2] = {{ctx, VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_UNDEFINED, extent},
                         {ctx, VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_UNDEFINED, extent}};
  Scene scenes[2] = {cloud(10, -3.0), cloud(400, -2.5)};
  RenderSettings settings[2];
  settings[1].lutEntries = 64;
  for (int round = 0; round < 2; ++round)
    for (std::uint32_t i = 0; i < 2; ++i) {
      if (round > 0) frames[i].wait();  // the host's wait for the slot's fence
      renderer.beginFrame(i);
      // Slot 0 began again: the table replaced while it was pending is gone.
      if (i == 0) {
        EXPECT_EQ(renderer.retiredBuffers(), 0u);
      }
      renderer.prepare(scenes[i], settings[(i + round) % 2], host);
      // From the second frame on, each frame changes the scene while the other slot's submission
      // is pending, and all but the third change the table too: the old splat buffer and the
      // old table wait for that submission.
      const std::size_t retired[2][2] = {{0, 2}, {1, 2}};
      EXPECT_EQ(renderer.retiredBuffers(), retired[round][i]) << "round " << round << ", slot " << i;
      frames[i].submit(renderer);
    }
  for (std::uint32_t i = 0; i < 2; ++i) {
    const auto drawn = frames[i].wait();
    RenderOptions options;
    options.lutEntries = settings[(i + 1) % 2].lutEntries;
    const ImageData expected = render(scenes[i], options).image;
    EXPECT_GT(channelSum(expected, 3), 0.5);
    std::size_t differing = 0;
    for (std::size_t b = 0; b < drawn.size(); ++b) differing += drawn[b] != expected.raw[b];
    EXPECT_EQ(differing, 0u) << "frame slot " << i;
  }
  expectFrameSlotMisuseRefused(renderer, scenes[0], settings[0], host);
}

TEST_F(RenderTest, AStagingUploadDrawsWhatADirectWriteDraws) {
  Context& ctx = sharedContext();
  const VkExtent2D extent{40, 30};
  const HostView host{kView, hostProjection(60.0, extent, 0.01, 100.0), extent};
  Scene scene = cloud(50, -3.0);
  std::vector<std::uint8_t> images[2];
  for (bool staging : {false, true}) {
    RendererOptions options{VK_FORMAT_R8G8B8A8_UNORM};
    options.forceStaging = staging;
    SplatRenderer renderer(ctx, options);
    renderer.setScene(scene);
    EXPECT_EQ(renderer.needsUpload(), staging);  // the scene's splats wait for the next recorded upload
    EXPECT_EQ(renderer.staged(), staging);
    HostFrame frame(ctx, VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_UNDEFINED, extent);
    for (int n = 0; n < 2; ++n) {  // the second frame reuses the slot's buffers
      renderer.prepare(scene, RenderSettings{}, host);
      frame.submit(renderer);
      images[staging] = frame.wait();
    }
    if (staging) {
      // Uploaded once: the frames after the first copy nothing, until an edit is told.
      renderer.prepare(scene, RenderSettings{}, host);
      EXPECT_FALSE(renderer.needsUpload());
      renderer.update(0, 1);
      renderer.prepare(scene, RenderSettings{}, host);
      EXPECT_TRUE(renderer.needsUpload());
      EXPECT_NE(errorOf([&] { renderer.recordDraws(VK_NULL_HANDLE); }).find("call recordUpload(cmd) before"),
                std::string::npos);
    }
  }
  EXPECT_EQ(images[0], images[1]);
}

TEST_F(RenderTest, WarmedUpPipelinesLeaveNothingToCompileAndRecordingNeverCompiles) {
  Context& ctx = sharedContext();
  const VkExtent2D extent{40, 30};
  const HostView host{kView, hostProjection(60.0, extent, 0.01, 100.0), extent};
  Scene scene = cloud(30, -3.0);
  scene.splats[0].radius = 30.0f;  // wider than the largest point: the quad path too
  RenderSettings settings;
  settings.kernel = KernelType::Cubic;
  HostFrame frame(ctx, VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_UNDEFINED, extent);
  {
    SplatRenderer renderer(ctx, RendererOptions{VK_FORMAT_R8G8B8A8_UNORM});
    renderer.warmUp(settings);
    const std::size_t warmed = renderer.pipelineCount();
    EXPECT_EQ(warmed, 4u);  // point and quad, sphere and ellipsoid
    const FrameStats stats = renderer.prepare(scene, settings, host);
    EXPECT_GT(stats.quadPath, 0u);
    EXPECT_GT(stats.pointPath, 0u);
    frame.submit(renderer);
    frame.wait();
    EXPECT_EQ(renderer.pipelineCount(), warmed);
  }
  {
    SplatRenderer renderer(ctx, RendererOptions{VK_FORMAT_R8G8B8A8_UNORM});
    renderer.prepare(scene, settings, host);  // not warmed up: prepare compiles what it needs
    const std::size_t prepared = renderer.pipelineCount();
    EXPECT_EQ(prepared, 2u);
    frame.submit(renderer);
    frame.wait();
    EXPECT_EQ(renderer.pipelineCount(), prepared);
  }
}

TEST_F(RenderTest, BadHostInputIsAnErrorWithOneSentence) {
  Context& ctx = sharedContext();
  // Formats: an integer format cannot be blended into; a colour format is not a depth format.
  EXPECT_TRUE(throwsOneSentence([&] { SplatRenderer r(ctx, VK_FORMAT_R32G32B32A32_UINT); },
                                "cannot blend into VkFormat 107"));
  EXPECT_TRUE(throwsOneSentence([&] { SplatRenderer r(ctx, VK_FORMAT_UNDEFINED); }, "cannot blend into VkFormat 0"));
  RendererOptions depthNotDepth{VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_R8G8B8A8_UNORM};
  EXPECT_TRUE(throwsOneSentence([&] { SplatRenderer r(ctx, depthNotDepth); }, "is not a depth format"));
  RendererOptions noFrames{VK_FORMAT_R8G8B8A8_UNORM};
  noFrames.framesInFlight = 0;
  EXPECT_TRUE(throwsOneSentence([&] { SplatRenderer r(ctx, noFrames); }, "framesInFlight is 0"));

  // The host's objects: a null handle, a queue family that does not exist.
  EXPECT_TRUE(throwsOneSentence(
      [&] { Context::wrap(ctx.instance(), ctx.physicalDevice(), VK_NULL_HANDLE, ctx.queue(), ctx.queueFamily()); },
      "HostDevice::device is null"));
  EXPECT_TRUE(throwsOneSentence(
      [&] { Context::wrap(ctx.instance(), ctx.physicalDevice(), ctx.device(), ctx.queue(), 99); },
      "queue family 99 has no graphics queue"));

  SplatRenderer renderer(ctx, RendererOptions{VK_FORMAT_R8G8B8A8_UNORM});
  // Recording with nothing prepared: refused before anything reaches the command buffer.
  EXPECT_TRUE(throwsOneSentence([&] { renderer.recordDraws(VK_NULL_HANDLE); },
                                "recordDraws was called with no prepared frame"));
  EXPECT_TRUE(throwsOneSentence([&] { renderer.record(VK_NULL_HANDLE, VK_NULL_HANDLE, {32, 32}, true); },
                                "no prepared frame"));
  // A zero extent, from the host's view or the target.
  Scene scene = cloud(5, -3.0);
  EXPECT_TRUE(throwsOneSentence(
      [&] { renderer.prepare(scene, RenderSettings{}, {kView, hostProjection(60, {4, 3}, 0.1, 10), {0, 0}}); },
      "extent is 0x0"));
  renderer.prepare(scene, RenderSettings{}, {kView, hostProjection(60, {4, 3}, 0.1, 10), {4, 3}});
  EXPECT_TRUE(throwsOneSentence([&] { renderer.record(VK_NULL_HANDLE, VK_NULL_HANDLE, {0, 3}, true); },
                                "extent is 0x3"));
  // A depth attachment for a renderer made without one, and none for one made with one.
  EXPECT_TRUE(throwsOneSentence([&] { renderer.record(VK_NULL_HANDLE, VK_NULL_HANDLE, VkImageView(1), {4, 3}, true); },
                                "made without a depth format"));
  SplatRenderer depthRenderer(ctx, RendererOptions{VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_D32_SFLOAT});
  depthRenderer.prepare(scene, RenderSettings{}, {kView, hostProjection(60, {4, 3}, 0.1, 10), {4, 3}});
  EXPECT_TRUE(throwsOneSentence([&] { depthRenderer.record(VK_NULL_HANDLE, VK_NULL_HANDLE, {4, 3}, true); },
                                "made for a depth attachment"));
  // Depth testing needs the host's projection: the scene's own camera has no depth range.
  Scene ownCamera = axisScene(4, 3);
  ownCamera.splats = scene.splats;
  EXPECT_TRUE(throwsOneSentence([&] { depthRenderer.prepare(ownCamera, RenderSettings{}); },
                                "needs the host's projection"));
}

TEST_F(RenderTest, OutOfDeviceMemoryArrivesAsAnErrorAndTheRendererRecovers) {
  Context& ctx = sharedContext();
  const VkExtent2D extent{40, 30};
  const HostView host{kView, hostProjection(60.0, extent, 0.01, 100.0), extent};
  SplatRenderer renderer(ctx, RendererOptions{VK_FORMAT_R8G8B8A8_UNORM});
  Scene scene = cloud(20, -3.0);
  injectVulkanFailure(1);  // the first buffer's creation
  const std::string error = errorOf([&] { renderer.prepare(scene, RenderSettings{}, host); });
  injectVulkanFailure(0);
  EXPECT_NE(error.find("failed with VK_ERROR_OUT_OF_DEVICE_MEMORY"), std::string::npos) << error;
  EXPECT_NE(errorOf([&] { renderer.recordDraws(VK_NULL_HANDLE); }).find("no prepared frame"), std::string::npos);
  HostFrame frame(ctx, VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_UNDEFINED, extent);
  renderer.prepare(scene, RenderSettings{}, host);
  frame.submit(renderer);
  const auto bytes = frame.wait();
  double sum = 0.0;
  for (std::uint32_t y = 0; y < extent.height; ++y)
    for (std::uint32_t x = 0; x < extent.width; ++x) sum += frame.alpha(bytes, x, y);
  EXPECT_GT(sum, 1.0);
}

}  // namespace
}  // namespace psplat::test

// What the embedding tests (host_api_test.cpp, host_compute_test.cpp, embedding_test.cpp) stand
// in for a host with: its conventional projection, the frame-slot misuse both backends refuse,
// and a host's frame on a context (psplat's shared one or a host's own): its colour target,
// psplat's commands, a read-back, submitted with the frame's fence and waited for only in wait().
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <type_traits>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "engine_fixture.h"
#include "engine/commands.h"
#include "engine/compute_renderer.h"
#include "engine/context.h"
#include "engine/host_view.h"
#include "engine/readback.h"
#include "engine/resources.h"
#include "engine/splat_renderer.h"
#include "engine/vk_check.h"
#include <psplat/scene.h>
#include "tests/common/error_of.h"

namespace psplat::test {

// The host's conventional Vulkan (depth 0..1) perspective, right-handed, with y flipped for
// Vulkan's framebuffer.
inline glm::dmat4 hostProjection(double fovYDeg, VkExtent2D extent, double nearZ, double farZ) {
  glm::dmat4 p = glm::perspectiveRH_ZO(glm::radians(fovYDeg), double(extent.width) / extent.height, nearZ, farZ);
  p[1][1] *= -1.0;
  return p;
}

// The host's view: at the origin looking down -z, +y up.
inline const glm::dmat4 kView = glm::lookAtRH(glm::dvec3(0, 0, 0), glm::dvec3(0, 0, -1), glm::dvec3(0, 1, 0));

// A scene of `count` splats in front of kView from `depth` back, for the host's camera
// (scene.camera and scene.image are the host's): one colour, or with `coloured` each its own.
inline Scene cloud(int count, double depth, bool coloured = false) {
  Scene scene;
  scene.name = "host cloud";
  scene.spacing = 0.05;
  scene.kernel = {KernelType::Gaussian, 0.4};
  for (int i = 0; i < count; ++i) {
    Splat s;
    s.position = {std::sin(i * 1.3) * 1.5, std::cos(i * 0.7) * 1.0, depth + 0.01 * i};
    s.color = coloured ? glm::vec3(0.2f + 0.02f * (i % 30), 0.6f, 1.0f - 0.01f * (i % 50))
                       : glm::vec3(0.2f, 0.6f, 1.0f);
    s.alpha = 0.8f;
    scene.splats.push_back(s);
  }
  return scene;
}

// A renderer that manages frames in flight (either backend) refuses, each with one sentence, a
// slot it does not have, and a second prepare() on a slot without beginFrame, which would
// overwrite a slot whose submission may be pending. It leaves slot 0 prepared.
template <class Renderer>
void expectFrameSlotMisuseRefused(Renderer& renderer, Scene& scene, const RenderSettings& settings,
                                  const HostView& host) {
  EXPECT_TRUE(throwsOneSentence([&] { renderer.beginFrame(2); },
                                "beginFrame(2) on a renderer with 2 frames in flight"));
  renderer.beginFrame(0);
  renderer.prepare(scene, settings, host);
  EXPECT_TRUE(throwsOneSentence([&] { renderer.prepare(scene, settings, host); },
                                "prepare() was called again on frame slot 0 without beginFrame"));
}

// The colour formats the host tests draw into: 8-, 16- and 32-bit RGBA.
inline std::size_t bytesPerPixelOf(VkFormat format) {
  switch (format) {
    case VK_FORMAT_R32G32B32A32_SFLOAT: return 16;
    case VK_FORMAT_R16G16B16A16_SFLOAT:
    case VK_FORMAT_R16G16B16A16_UNORM: return 8;
    default: return 4;
  }
}

class HostSubmission {
 public:
  HostSubmission(Context& ctx, VkFormat format, VkExtent2D extent)
      : ctx_(ctx), extent_(extent), bytesPerPixel_(bytesPerPixelOf(format)) {
    color_ = createColorTarget(ctx, format, extent);
    readback_ = ImageReadback(ctx, extent, bytesPerPixel_, "test read-back");
    pool_ = createCommandPool(ctx);
    cmd_ = allocateCommandBuffer(ctx, pool_.get());
    fence_ = createFence(ctx);
  }
  ~HostSubmission() { vkDeviceWaitIdle(ctx_.device()); }
  HostSubmission(const HostSubmission&) = delete;
  HostSubmission& operator=(const HostSubmission&) = delete;

  // The host's wait for its fence; then the image's bytes.
  std::vector<std::uint8_t> wait() {
    const VkFence fence = fence_.get();
    PSPLAT_VK_CHECK(vkWaitForFences(ctx_.device(), 1, &fence, VK_TRUE, UINT64_MAX));
    const std::uint8_t* bytes = readback_.bytes();
    return {bytes, bytes + readback_.size()};
  }

 protected:
  // Record `draw`, which leaves the colour image in TRANSFER_SRC_OPTIMAL with its writes done,
  // then the read-back copy, and submit with the frame's fence (no wait).
  void submitWith(const std::function<void(VkCommandBuffer)>& draw) {
    beginOneTimeCommands(ctx_, cmd_);
    draw(cmd_);
    readback_.record(cmd_, color_.image.get());
    PSPLAT_VK_CHECK(vkEndCommandBuffer(cmd_));
    submit(ctx_, cmd_, fence_.get());
  }

  Context& ctx_;
  VkExtent2D extent_;
  std::size_t bytesPerPixel_;
  Image color_;
  ImageReadback readback_;

 private:
  UniqueCommandPool pool_;
  VkCommandBuffer cmd_ = VK_NULL_HANDLE;
  UniqueFence fence_;
};

// A host's frame drawn by either backend into its colour target, cleared.
class HostTarget : public HostSubmission {
 public:
  using HostSubmission::HostSubmission;

  // The raster backend: psplat's own rendering pass, cleared.
  void submit(SplatRenderer& renderer) {
    submitWith([&](VkCommandBuffer cmd) {
      imageBarrier(ctx_, cmd, color_.image.get(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                   VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                   VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT);
      renderer.record(cmd, color_.view.get(), extent_, /*clear=*/true);
      imageBarrier(ctx_, cmd, color_.image.get(), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                   VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                   VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
    });
  }
  // The compute backend: outside any rendering, into the image in TRANSFER_DST_OPTIMAL.
  void submit(ComputeSplatRenderer& renderer) {
    submitWith([&](VkCommandBuffer cmd) {
      imageBarrier(ctx_, cmd, color_.image.get(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                   VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COPY_BIT,
                   VK_ACCESS_2_TRANSFER_WRITE_BIT);
      renderer.record(cmd, color_.image.get(), extent_);
      imageBarrier(ctx_, cmd, color_.image.get(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                   VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                   VK_ACCESS_2_TRANSFER_READ_BIT);
    });
  }
};

// The host's frame drawn by `Renderer` (either backend) through prepare(scene, settings, host)
// into an rgba32f target of its own, read back as floats.
template <class Renderer>
std::vector<float> drawHostFrame(Scene& scene, RenderSettings settings, const HostView& host) {
  Context& ctx = sharedContext();
  Renderer renderer(ctx, RendererOptions{VK_FORMAT_R32G32B32A32_SFLOAT});
  HostTarget frame(ctx, VK_FORMAT_R32G32B32A32_SFLOAT, host.extent);
  if constexpr (std::is_same_v<Renderer, ComputeSplatRenderer>) settings.backend = Backend::Compute;
  renderer.prepare(scene, settings, host);
  frame.submit(renderer);
  const std::vector<std::uint8_t> bytes = frame.wait();
  std::vector<float> out(bytes.size() / 4);
  std::memcpy(out.data(), bytes.data(), out.size() * 4);
  return out;
}

}  // namespace psplat::test

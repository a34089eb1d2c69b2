// A host that links psplat::engine alone: every installed engine header, a context on the
// default device, and one green splat drawn into a 64x64 image, read back and checked. The
// device and validation come from the environment as for the psplat program (PSPLAT_DEVICE,
// PSPLAT_VALIDATION=1; a validation message fails the check). Exit 0 when the frame holds: the
// splat's centre green, its surroundings and the corners transparent black; 1 otherwise.
// The same file is the program of the sub-project consumers (tests/install/add_subdirectory,
// tests/install/fetch_content).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "engine/commands.h"
#include "engine/compute_renderer.h"
#include "engine/context.h"
#include "engine/device_workarounds.h"
#include "engine/host_view.h"
#include "engine/readback.h"
#include "engine/resources.h"
#include "engine/splat_renderer.h"
#include "engine/vk_check.h"
#include "engine/vk_object.h"

namespace {

constexpr VkFormat kFormat = VK_FORMAT_R8G8B8A8_UNORM;
constexpr VkExtent2D kExtent{64, 64};

// One splat at the origin seen from 10 units away: about 5.5 pixels in radius, centred between
// pixels (31, 31) and (32, 32).
psplat::Scene oneSplat() {
  psplat::Scene scene;
  scene.name = "one splat";
  scene.image = {kExtent.width, kExtent.height};
  scene.kernel.radius = 1.0;
  psplat::Splat splat;
  splat.color = {0.0f, 1.0f, 0.0f};
  scene.splats.push_back(splat);
  return scene;
}

// The frame's failures, each printed; 0 when it holds.
int checkFrame(const std::uint8_t* rgba) {
  int failures = 0;
  auto check = [&](std::uint32_t x, std::uint32_t y, bool (*holds)(const std::uint8_t*), const char* meaning) {
    const std::uint8_t* p = rgba + 4 * (std::size_t(y) * kExtent.width + x);
    if (holds(p)) return;
    std::fprintf(stderr, "pixel (%u, %u) is %d %d %d %d: %s\n", x, y, p[0], p[1], p[2], p[3], meaning);
    ++failures;
  };
  auto green = [](const std::uint8_t* p) { return p[0] == 0 && p[1] >= 200 && p[2] == 0 && p[3] >= 200; };
  auto empty = [](const std::uint8_t* p) { return p[0] == 0 && p[1] == 0 && p[2] == 0 && p[3] == 0; };
  for (std::uint32_t y = 31; y <= 32; ++y)
    for (std::uint32_t x = 31; x <= 32; ++x) check(x, y, green, "the splat's centre must be green");
  const std::uint32_t outside[][2] = {{0, 0}, {63, 0}, {0, 63}, {63, 63}, {20, 32}, {44, 32}, {32, 20}, {32, 44}};
  for (const auto& xy : outside) check(xy[0], xy[1], empty, "beyond the splat's radius the frame must stay transparent black");
  return failures;
}

}  // namespace

int main() {
  try {
    auto ctx = psplat::Context::create(psplat::contextOptionsFromEnvironment());
    psplat::SplatRenderer renderer(*ctx, kFormat);
    const psplat::FrameStats stats = renderer.prepare(oneSplat(), psplat::RenderSettings{});

    psplat::Image target = psplat::createColorTarget(*ctx, kFormat, kExtent);
    psplat::ImageReadback readback(*ctx, kExtent, 4, "the frame's read-back buffer");
    psplat::UniqueCommandPool pool = psplat::createCommandPool(*ctx);
    VkCommandBuffer cmd = psplat::allocateCommandBuffer(*ctx, pool.get());
    psplat::UniqueFence fence = psplat::createFence(*ctx);

    psplat::beginOneTimeCommands(cmd);
    psplat::imageBarrier(cmd, target.image.get(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                         VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                         VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT);
    renderer.record(cmd, target.view.get(), kExtent, /*clear=*/true);
    psplat::imageBarrier(cmd, target.image.get(), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                         VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                         VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                         VK_ACCESS_2_TRANSFER_READ_BIT);
    readback.record(cmd, target.image.get());
    PSPLAT_VK_CHECK(vkEndCommandBuffer(cmd));
    psplat::submitAndWait(*ctx, cmd, fence.get());

    int failures = checkFrame(readback.bytes());
    if (stats.splatsDrawn != 1) {
      std::fprintf(stderr, "the renderer drew %zu splats, not the scene's one\n", stats.splatsDrawn);
      ++failures;
    }
    for (const std::string& message : ctx->validationMessages()) {
      std::fprintf(stderr, "validation: %s\n", message.c_str());
      ++failures;
    }
    std::printf("%s: one splat drawn, %s\n", ctx->deviceName().c_str(), failures ? "the frame is wrong" : "frame checked");
    return failures ? 1 : 0;
  } catch (const psplat::Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}

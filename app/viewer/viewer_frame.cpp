// One frame of the viewer: the slot's renderer and offscreen target for the current modes, the
// frame drawn as psplat render draws it, blitted into the swapchain image, submitted and
// presented.
#include <optional>

#include "app/viewer/viewer_state.h"
#include "engine/commands.h"
#include "engine/vk_check.h"
#include "model/error.h"

namespace psplat {

using namespace viewer;

void Viewer::State::ensureSlot(FrameSlot& slot) {
  const bool compute = modes.settings.backend == Backend::Compute;
  if ((compute ? !slot.computeRenderer : !slot.renderer) || slot.rendererFormat != modes.format) {
    slot.renderer.reset();  // its draws have finished: the slot's fence was waited for
    slot.computeRenderer.reset();
    if (compute)
      slot.computeRenderer = std::make_unique<ComputeSplatRenderer>(*ctx, vkFormat(modes.format));
    else
      slot.renderer = std::make_unique<SplatRenderer>(*ctx, vkFormat(modes.format));
    slot.rendererFormat = modes.format;
  }
  if (!slot.target.image || slot.targetFormat != modes.format || slot.target.extent.width != size.width ||
      slot.target.extent.height != size.height) {
    VkFormatProperties props;
    vkGetPhysicalDeviceFormatProperties(ctx->physicalDevice(), vkFormat(modes.format), &props);
    if (!(props.optimalTilingFeatures & VK_FORMAT_FEATURE_BLIT_SRC_BIT))
      throw Error(std::string("the device cannot blit from an ") + toString(modes.format) +
                  " image, so the viewer cannot show that format");
    { Image old = std::move(slot.target); }  // view, image, then memory
    slot.target = createColorTarget(*ctx, vkFormat(modes.format), {size.width, size.height});
    slot.targetFormat = modes.format;
  }
}

void Viewer::State::record(FrameSlot& slot, std::uint32_t imageIndex) {
  const VkCommandBuffer cmd = slot.cmd;
  beginOneTimeCommands(*ctx, cmd);
  // The frame, as HeadlessTarget draws it: cleared to transparent black, then the splats; or the
  // compute backend's pixels copied in (every pixel written, outside any rendering).
  const VkImage target = slot.target.image.get();
  if (slot.computeRenderer) {
    imageBarrier(*ctx, cmd, target, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                 VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COPY_BIT,
                 VK_ACCESS_2_TRANSFER_WRITE_BIT);
    slot.computeRenderer->record(cmd, target, slot.target.extent);
    imageBarrier(*ctx, cmd, target, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                 VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                 VK_ACCESS_2_TRANSFER_READ_BIT);
  } else {
    imageBarrier(*ctx, cmd, target, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                 VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                 VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT);
    slot.renderer->record(cmd, slot.target.view.get(), slot.target.extent, /*clear=*/true);
    // Read by the blit now and by a screenshot's copy later.
    imageBarrier(*ctx, cmd, target, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                 VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                 VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
  }
  // Into the window: the blit converts the target's format to the swapchain's 8-bit UNORM
  // (clamping to [0, 1], as the PNG writer does) and scales if the window's size differs.
  const VkImage shown = swapchain->image(imageIndex);
  const VkExtent2D extent = swapchain->extent();
  imageBarrier(*ctx, cmd, shown, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_BLIT_BIT,
               VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
  VkImageBlit region{};
  region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.srcOffsets[1] = {std::int32_t(slot.target.extent.width), std::int32_t(slot.target.extent.height), 1};
  region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.dstOffsets[1] = {std::int32_t(extent.width), std::int32_t(extent.height), 1};
  vkCmdBlitImage(cmd, target, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, shown, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1,
                 &region, VK_FILTER_NEAREST);
  imageBarrier(*ctx, cmd, shown, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
               VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE);
  PSPLAT_VK_CHECK(vkEndCommandBuffer(cmd));
}

void Viewer::State::drawFrame() {
  FrameSlot& slot = slots[next];
  const VkFence fence = slot.done.get();
  PSPLAT_VK_CHECK(vkWaitForFences(ctx->device(), 1, &fence, VK_TRUE, UINT64_MAX));

  if (pathIndex < options.cameraPath.size()) fly.set(options.cameraPath[pathIndex++]);
  ensureSlot(slot);
  frameScene.camera = fly.camera();
  frameScene.image = size;
  slot.stats = slot.computeRenderer ? slot.computeRenderer->prepare(frameScene, modes.settings)
                                    : slot.renderer->prepare(frameScene, modes.settings);

  std::optional<std::uint32_t> index;
  for (int attempt = 0; !index; ++attempt) {
    if (attempt == 8) throw Error("the window's swapchain stayed out of date after 8 attempts to re-make it");
    if (swapchainStale) {
      swapchain->recreate(window->framebufferSize());
      swapchainStale = false;
    }
    index = swapchain->acquire(slot.acquired.get());
    if (!index) swapchainStale = true;
  }
  record(slot, *index);

  VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  wait.semaphore = slot.acquired.get();
  wait.stageMask = VK_PIPELINE_STAGE_2_BLIT_BIT;  // the splats may draw before the image is free
  VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  signal.semaphore = swapchain->readyToPresent(*index);
  signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  VkCommandBufferSubmitInfo commands{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  commands.commandBuffer = slot.cmd;
  VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  submit.waitSemaphoreInfoCount = 1;
  submit.pWaitSemaphoreInfos = &wait;
  submit.commandBufferInfoCount = 1;
  submit.pCommandBufferInfos = &commands;
  submit.signalSemaphoreInfoCount = 1;
  submit.pSignalSemaphoreInfos = &signal;
  PSPLAT_VK_CHECK(vkResetFences(ctx->device(), 1, &fence));
  PSPLAT_VK_CHECK(vkQueueSubmit2(ctx->queue(), 1, &submit, fence));
  if (!swapchain->present(*index)) swapchainStale = true;

  slot.camera = frameScene.camera;
  slot.modes = modes;
  slot.frame = frames;
  recorded.push_back(frameScene.camera);
  ++frames;
  last = next;
  next = (next + 1) % kFramesInFlight;
  dirty = false;
}

void Viewer::State::frame() {
  drawFrame();
  if (shotRequested) {
    shotRequested = false;
    screenshot(nextScreenshotName());
  }
  updateTitle(false);
}

}  // namespace psplat

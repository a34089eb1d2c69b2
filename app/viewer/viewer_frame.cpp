// One frame of the viewer: the renderer and the slot's offscreen target for the current modes,
// the frame drawn as psplat render draws it (the public API's Renderer: beginFrame, prepare,
// record), blitted into the swapchain image, submitted and presented.
#include <optional>
#include <vector>

#include "app/viewer/viewer_state.h"
#include "engine/commands.h"
#include "engine/vk_check.h"
#include "model/error.h"

namespace psplat {

using namespace viewer;

void Viewer::State::waitForSlots() {
  std::vector<VkFence> fences;
  for (const FrameSlot& slot : slots) fences.push_back(slot.done.get());
  PSPLAT_VK_CHECK(vkWaitForFences(ctx->device(), std::uint32_t(fences.size()), fences.data(), VK_TRUE, UINT64_MAX));
}

void Viewer::State::ensureRenderer() {
  const Backend backend = modes.settings.backend;
  if (renderer && rendererBackend == backend && rendererFormat == modes.format) return;
  // A renderer's destructor waits for nothing: every frame that may still read the old one
  // (both slots') has finished first.
  waitForSlots();
  renderer.reset();
  RendererOptions rendererOptions;
  rendererOptions.colorFormat = vkFormat(modes.format);
  rendererOptions.framesInFlight = kFramesInFlight;
  rendererOptions.backend = backend;
  renderer.emplace(take(Renderer::create(*engine, rendererOptions)));
  rendererBackend = backend;
  rendererFormat = modes.format;
  check(renderer->setScene(frameScene));  // uploaded with the next frame
}

void Viewer::State::ensureSlot(FrameSlot& slot) {
  if (!slot.target.image || slot.targetFormat != modes.format || slot.target.extent.width != size.width ||
      slot.target.extent.height != size.height) {
    VkFormatProperties props;
    vkGetPhysicalDeviceFormatProperties(ctx->physicalDevice(), vkFormat(modes.format), &props);
    if (!(props.optimalTilingFeatures & VK_FORMAT_FEATURE_BLIT_SRC_BIT))
      throw Error(std::string("the device cannot blit from an ") + toString(modes.format) +
                  " image, so the viewer cannot show that format");
    { Image old = std::move(slot.target); }  // view, image, then memory
    // COLOR_ATTACHMENT, TRANSFER_SRC (the blit, screenshots) and TRANSFER_DST (the compute
    // backend's copy).
    slot.target = createColorTarget(*ctx, vkFormat(modes.format), {size.width, size.height});
    slot.targetFormat = modes.format;
  }
}

void Viewer::State::record(FrameSlot& slot, std::uint32_t imageIndex) {
  const VkCommandBuffer cmd = slot.cmd;
  beginOneTimeCommands(*ctx, cmd);
  // The frame, as psplat render draws it: Renderer::record takes the target in
  // COLOR_ATTACHMENT_OPTIMAL and leaves it there, cleared to transparent black and the splats
  // drawn (raster), or every pixel copied in (compute). Its old contents are not needed: the
  // slot's fence has signalled, so its last blit and screenshot copy have finished.
  const VkImage target = slot.target.image.get();
  imageBarrier(*ctx, cmd, target, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
               VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
               VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT);
  FrameTarget frameTarget;
  frameTarget.image = target;
  frameTarget.view = slot.target.view.get();
  frameTarget.extent = slot.target.extent;
  frameTarget.clear = true;
  check(renderer->record(cmd, frameTarget));
  // Read by the blit now and by a screenshot's copy later. The raster backend's writes are done
  // at COLOR_ATTACHMENT_OUTPUT; the compute backend's copy is made available there by record().
  imageBarrier(*ctx, cmd, target, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
               VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
               VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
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
  ensureRenderer();
  ensureSlot(slot);
  check(renderer->beginFrame(std::uint32_t(next)));  // the slot's fence has signalled
  frameScene.camera = fly.camera();
  frameScene.image = size;
  slot.stats = take(renderer->prepare(modes.settings));  // the scene's camera: this frame's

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

#include "app/viewer/viewer.h"

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>


#include "app/image_io.h"
#include "engine/commands.h"
#include "engine/compute_renderer.h"
#include "engine/readback.h"
#include "engine/resources.h"
#include "engine/splat_renderer.h"
#include "app/viewer/fly_camera.h"
#include "app/viewer/swapchain.h"
#include "app/viewer/window.h"
#include "engine/vk_check.h"

namespace psplat {
namespace {

using Clock = std::chrono::steady_clock;

// Two frames in flight: the CPU prepares one while the device draws the other. Each has its own
// renderer, since a renderer's prepared data must outlive the draws recorded from it.
constexpr int kFramesInFlight = 2;
// A scripted frame's time step: motion under --script does not depend on the machine's speed.
constexpr double kScriptFrameSeconds = 1.0 / 60.0;
constexpr char kEscape = 27, kTab = '\t', kScreenshotKey = 'p', kResetKey = 'r';
constexpr double kWheelFactor = 1.25;  // speed change per wheel step

struct Surface {
  VkInstance instance = VK_NULL_HANDLE;
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  void reset() {
    if (surface) vkDestroySurfaceKHR(instance, surface, nullptr);
    surface = VK_NULL_HANDLE;
  }
};

struct FrameSlot {
  UniqueFence done;  // signalled when the slot's last frame has finished on the device
  UniqueSemaphore acquired;
  VkCommandBuffer cmd = VK_NULL_HANDLE;  // freed with the pool
  // The slot's renderer for the current backend (the other is null).
  std::unique_ptr<SplatRenderer> renderer;
  std::unique_ptr<ComputeSplatRenderer> computeRenderer;
  TargetFormat rendererFormat = TargetFormat::Rgba8;
  Image target;  // offscreen, as HeadlessTarget's: the image psplat render reads back
  TargetFormat targetFormat = TargetFormat::Rgba8;
  // What the slot's last frame drew.
  Camera camera;
  ViewModes modes;
  FrameStats stats;
  long frame = -1;
};

std::string triple(const glm::dvec3& v) {
  char text[128];
  std::snprintf(text, sizeof text, "%.17g,%.17g,%.17g", v.x, v.y, v.z);
  return text;
}

std::string number(double v, const char* format = "%.17g") {
  char text[64];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

}  // namespace

struct Viewer::State {
  ViewerOptions options;
  // Destroyed by close() in the reverse order.
  std::unique_ptr<Window> window;
  std::unique_ptr<Context> ctx;
  Surface surface;
  std::unique_ptr<Swapchain> swapchain;
  UniqueCommandPool pool;
  std::array<FrameSlot, kFramesInFlight> slots;
  VkCommandBuffer shotCmd = VK_NULL_HANDLE;
  UniqueFence shotFence;

  Scene frameScene;  // the scene with this frame's camera and size
  FlyCamera fly;
  ViewModes modes;
  ImageSize size;
  double speed = 1.0;  // world units per second
  std::size_t pathIndex = 0;
  std::vector<Camera> recorded;
  int next = 0, last = -1;
  long frames = 0;
  bool dirty = false;  // something changed since the last frame drawn
  bool quit = false, shotRequested = false, swapchainStale = false;
  bool titleStale = true;  // a mode changed: show it in the title at the next frame
  Clock::time_point start = Clock::now(), titleTime = Clock::now();
  long titleFrames = 0;
  double fps = 0.0;

  explicit State(const ViewerOptions& o)
      : options(o), frameScene(o.scene), fly(o.scene.camera), modes(o.modes), size(o.scene.image) {
    speed = 0.5 * glm::length(o.scene.camera.target - o.scene.camera.eye);
  }

  void open();
  void closeAll();
  void press(char key);
  void look(double dx, double dy);
  void moveHeld(double seconds, const std::function<bool(char)>& held);
  void ensureSlot(FrameSlot& slot);
  void record(FrameSlot& slot, std::uint32_t imageIndex);
  void drawFrame();
  void frame();  // drawFrame, then a requested screenshot and the title
  void screenshot(const std::string& path);
  std::string nextScreenshotName() const;
  void updateTitle(bool force);
  void runInteractive();
  void runScript();
};

void Viewer::State::open() {
  window = std::make_unique<Window>("psplat view " + options.sceneName, size);
  ContextOptions contextOptions = options.context;
  for (const std::string& e : Window::requiredInstanceExtensions()) contextOptions.instanceExtensions.push_back(e);
  contextOptions.deviceExtensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
  contextOptions.presentSupport = &Window::presentSupport;
  ctx = Context::create(contextOptions);
  surface.instance = ctx->instance();
  surface.surface = window->createSurface(ctx->instance());
  swapchain = std::make_unique<Swapchain>(*ctx, surface.surface, window->framebufferSize());

  pool = createCommandPool(*ctx);
  for (FrameSlot& slot : slots) {
    slot.cmd = allocateCommandBuffer(*ctx, pool.get());
    slot.done = createFence(*ctx, /*signalled=*/true);
    VkSemaphoreCreateInfo semaphoreInfo{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    VkSemaphore semaphore = VK_NULL_HANDLE;
    PSPLAT_VK_CHECK(vkCreateSemaphore(ctx->device(), &semaphoreInfo, nullptr, &semaphore));
    slot.acquired = UniqueSemaphore(ctx->device(), semaphore);
  }
  shotCmd = allocateCommandBuffer(*ctx, pool.get());
  shotFence = createFence(*ctx);
}

void Viewer::State::closeAll() {
  if (ctx) vkDeviceWaitIdle(ctx->device());
  shotFence.reset();
  for (FrameSlot& slot : slots) {
    slot.renderer.reset();
    slot.computeRenderer.reset();
    { Image old = std::move(slot.target); }
    slot.acquired.reset();
    slot.done.reset();
  }
  pool.reset();
  swapchain.reset();
  surface.reset();
  window.reset();
}

void Viewer::State::press(char key) {
  for (const ModeKey& m : modeKeys())
    if (m.key == key) {
      m.next(modes);
      dirty = true;
      titleStale = true;
      return;
    }
  if (key == kScreenshotKey) shotRequested = true;
  if (key == kResetKey) {
    fly.set(options.scene.camera);
    dirty = true;
  }
  if (key == kEscape) quit = true;
  if (key == kTab && window) window->toggleCapture();
}

void Viewer::State::look(double dx, double dy) {
  if (dx == 0.0 && dy == 0.0) return;
  if (pathIndex < options.cameraPath.size()) return;  // the path steers until it ends
  // Moving the mouse by the window's height turns the view by its field of view.
  const double degreesPerPixel = fly.camera().fovYDeg / double(size.height);
  fly.turn(dx * degreesPerPixel, -dy * degreesPerPixel);
  dirty = true;
}

void Viewer::State::moveHeld(double seconds, const std::function<bool(char)>& held) {
  if (pathIndex < options.cameraPath.size()) return;
  const double right = double(held('d')) - double(held('a'));
  const double up = double(held('e')) - double(held('q'));
  const double forward = double(held('w')) - double(held('s'));
  if (right == 0.0 && up == 0.0 && forward == 0.0) return;
  const double step = speed * seconds;
  fly.move(right * step, up * step, forward * step);
  dirty = true;
}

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
  beginOneTimeCommands(cmd);
  // The frame, as HeadlessTarget draws it: cleared to transparent black, then the splats; or the
  // compute backend's pixels copied in (every pixel written, outside any rendering).
  const VkImage target = slot.target.image.get();
  if (slot.computeRenderer) {
    imageBarrier(cmd, target, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                 VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COPY_BIT,
                 VK_ACCESS_2_TRANSFER_WRITE_BIT);
    slot.computeRenderer->record(cmd, target, slot.target.extent);
    imageBarrier(cmd, target, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                 VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                 VK_ACCESS_2_TRANSFER_READ_BIT);
  } else {
    imageBarrier(cmd, target, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                 VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                 VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT);
    slot.renderer->record(cmd, slot.target.view.get(), slot.target.extent, /*clear=*/true);
    // Read by the blit now and by a screenshot's copy later.
    imageBarrier(cmd, target, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                 VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                 VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
  }
  // Into the window: the blit converts the target's format to the swapchain's 8-bit UNORM
  // (clamping to [0, 1], as the PNG writer does) and scales if the window's size differs.
  const VkImage shown = swapchain->image(imageIndex);
  const VkExtent2D extent = swapchain->extent();
  imageBarrier(cmd, shown, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_BLIT_BIT,
               VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
  VkImageBlit region{};
  region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.srcOffsets[1] = {std::int32_t(slot.target.extent.width), std::int32_t(slot.target.extent.height), 1};
  region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.dstOffsets[1] = {std::int32_t(extent.width), std::int32_t(extent.height), 1};
  vkCmdBlitImage(cmd, target, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, shown, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1,
                 &region, VK_FILTER_NEAREST);
  imageBarrier(cmd, shown, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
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

std::string Viewer::State::nextScreenshotName() const {
  // PNG holds rgba8 exactly; the wider formats are written as EXR, as render -o OUT.exr would.
  const char* ext = modes.format == TargetFormat::Rgba8 ? ".png" : ".exr";
  for (int n = 1;; ++n) {
    char name[64];
    std::snprintf(name, sizeof name, "psplat-view-%04d%s", n, ext);
    std::error_code ec;
    if (!std::filesystem::exists(name, ec)) return name;
  }
}

void Viewer::State::screenshot(const std::string& path) {
  if (last < 0) throw Error("no frame has been drawn yet to take a screenshot of");
  checkImagePath(path);
  FrameSlot& slot = slots[last];
  const VkFence frameFence = slot.done.get();
  PSPLAT_VK_CHECK(vkWaitForFences(ctx->device(), 1, &frameFence, VK_TRUE, UINT64_MAX));
  const VkExtent2D extent = slot.target.extent;
  const ImageReadback readback(*ctx, extent, bytesPerPixel(slot.targetFormat), "screenshot read-back buffer");
  beginOneTimeCommands(shotCmd);
  readback.record(shotCmd, slot.target.image.get());
  PSPLAT_VK_CHECK(vkEndCommandBuffer(shotCmd));
  submitAndWait(*ctx, shotCmd, shotFence.get());
  writeImage(path, toImageData(readback.bytes(), extent, slot.targetFormat));

  // The render command that draws the same image, for the user and the tests.
  const Camera& c = slot.camera;
  std::string again = "psplat render " + options.sceneName + " --size " + std::to_string(extent.width) + "x" +
                      std::to_string(extent.height) + " --eye " + triple(c.eye) + " --target " + triple(c.target) +
                      " --fov " + number(c.fovYDeg) + " " + renderFlags(slot.modes);
  if (slot.modes.settings.spheres) again += " --spheres";
  if (slot.modes.settings.lutEntries != kDefaultLutEntries)
    again += " --lut-entries " + std::to_string(slot.modes.settings.lutEntries);
  again += " -o " + path;
  std::string note;
  if (c.up != options.scene.camera.up) note = " (with up " + triple(c.up) + ", which render takes only from a scene file)";
  std::printf("psplat view: wrote %s (frame %ld), the image of: %s%s\n", path.c_str(), slot.frame + 1, again.c_str(),
              note.c_str());
  std::fflush(stdout);
}

void Viewer::State::updateTitle(bool force) {
  ++titleFrames;
  const auto now = Clock::now();
  const double seconds = std::chrono::duration<double>(now - titleTime).count();
  if (!force && !titleStale && seconds < 0.5) return;
  if (seconds >= 0.5 || force) {  // the rate over at least half a second
    fps = titleFrames / std::max(seconds, 1e-9);
    titleFrames = 0;
    titleTime = now;
  }
  titleStale = false;
  const FrameStats& stats = slots[last].stats;
  window->setTitle("psplat view " + options.sceneName + ": " + number(fps, "%.1f") + " fps, " +
                   std::to_string(stats.splatsInput) + " splats (" + std::to_string(stats.splatsDrawn) +
                   " drawn), " + describeModes(modes) + ", k " + number(stats.k, "%.4g"));
}

void Viewer::State::runInteractive() {
  std::printf("psplat view: w a s d move, q e down and up, left-drag or tab (capture) looks, wheel: speed;\n");
  for (const ModeKey& m : modeKeys())
    std::printf("  %c: %s (%s)\n", m.key, m.mode.c_str(), m.values.c_str());
  std::printf("  p: screenshot (psplat-view-NNNN.png), r: the scene's camera again, escape: quit\n");
  std::fflush(stdout);
  auto previous = Clock::now();
  while (!quit && !window->shouldClose()) {
    const InputEvents events = window->poll();
    for (char key : events.pressed) press(key);
    look(events.lookX, events.lookY);
    if (events.wheel != 0.0) speed *= std::pow(kWheelFactor, events.wheel);
    const VkExtent2D framebuffer = window->framebufferSize();
    if (framebuffer.width == 0 || framebuffer.height == 0) {  // minimised
      window->waitEvents();
      continue;
    }
    if (events.resized) {  // the image follows the window, as render --size would draw it
      swapchainStale = true;
      size = {framebuffer.width, framebuffer.height};
    }
    const auto now = Clock::now();
    const double seconds = std::min(0.1, std::chrono::duration<double>(now - previous).count());
    previous = now;
    moveHeld(seconds, [&](char k) { return window->keyDown(k); });
    if (quit) break;
    frame();
  }
}

void Viewer::State::runScript() {
  const std::string& origin = options.scriptOrigin;
  for (const ScriptStep& step : options.script) {
    if (quit || window->shouldClose()) break;
    try {
      if (window->poll().resized) swapchainStale = true;  // the window's own input is not read
      switch (step.kind) {
        case ScriptStep::Kind::Frames:
          for (int i = 0; i < step.count; ++i) frame();
          break;
        case ScriptStep::Kind::Key: press(step.key); break;
        case ScriptStep::Kind::Hold:
          for (int i = 0; i < step.count; ++i) {
            moveHeld(kScriptFrameSeconds, [&](char k) { return k == step.key; });
            frame();
          }
          break;
        case ScriptStep::Kind::Look: look(step.dx, step.dy); break;
        case ScriptStep::Kind::Wheel: speed *= std::pow(kWheelFactor, step.count); break;
        case ScriptStep::Kind::Size:
          window->setSize(step.size);
          size = step.size;
          swapchainStale = true;
          dirty = true;
          break;
        case ScriptStep::Kind::Screenshot:
          if (dirty)
            throw Error("what changed since the last frame is not drawn yet; put \"frames 1\" before the screenshot");
          screenshot(step.path);
          break;
      }
    } catch (const DisplayUnavailable&) {
      throw;
    } catch (const Error& e) {
      throw Error(origin + " line " + std::to_string(step.line) + ": " + e.what());
    }
  }
}

Viewer::Viewer(const ViewerOptions& options) : s_(std::make_unique<State>(options)) {
  try {
    s_->open();
  } catch (...) {
    s_->closeAll();
    throw;
  }
}

Viewer::~Viewer() { s_->closeAll(); }

void Viewer::run() {
  s_->start = Clock::now();
  if (s_->options.scripted)
    s_->runScript();
  else
    s_->runInteractive();
  if (s_->last >= 0) s_->updateTitle(true);
  vkDeviceWaitIdle(s_->ctx->device());
}

void Viewer::close() { s_->closeAll(); }

const Context& Viewer::context() const { return *s_->ctx; }
const std::vector<Camera>& Viewer::cameras() const { return s_->recorded; }

std::string Viewer::summary() const {
  const double seconds = std::chrono::duration<double>(Clock::now() - s_->start).count();
  std::string text = std::to_string(s_->frames) + " frames in " + number(seconds, "%.2f") + " s (" +
                     number(seconds > 0 ? s_->frames / seconds : 0.0, "%.1f") + " fps) on " + s_->ctx->deviceName();
  if (s_->swapchain)
    text += ", " + std::string(toString(s_->swapchain->presentMode())) + " presentation";
  return text;
}

}  // namespace psplat

// The viewer's window, device, swapchain and frame slots, made and released; the title with its
// frame rate; and Viewer's public API. The other parts are named in viewer_state.h.
#include "app/viewer/viewer.h"

#include <chrono>

#include "app/viewer/viewer_state.h"
#include "engine/api_access.h"
#include "engine/commands.h"
#include "engine/vk_check.h"

namespace psplat {

using namespace viewer;

void Viewer::State::open() {
  window = std::make_unique<Window>("psplat view " + options.sceneName, size);
  ContextOptions contextOptions = options.context;
  for (const std::string& e : Window::requiredInstanceExtensions()) contextOptions.instanceExtensions.push_back(e);
  contextOptions.deviceExtensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
  contextOptions.presentSupport = &Window::presentSupport;
  ctx = Context::create(contextOptions);
  engine.emplace(borrowEngine(*ctx));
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
  renderer.reset();  // its frames have finished: the device is idle
  engine.reset();
  for (FrameSlot& slot : slots) {
    { Image old = std::move(slot.target); }
    slot.acquired.reset();
    slot.done.reset();
  }
  pool.reset();
  swapchain.reset();
  surface.reset();
  window.reset();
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

// The viewer's state (app/viewer/viewer.h's Viewer::State) and what its parts share, not part of
// its interface. The parts: the window, device and frame slots made and released (viewer.cpp,
// with the public API and the title), the input from keys, mouse and script (viewer_input.cpp),
// a frame recorded, submitted and presented (viewer_frame.cpp), and screenshots with the render
// command that draws the same image (viewer_screenshot.cpp).
#pragma once

#include <array>
#include <chrono>
#include <cstdio>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <psplat/psplat.h>

#include "app/headless.h"
#include "app/viewer/fly_camera.h"
#include "app/viewer/swapchain.h"
#include "app/viewer/viewer.h"
#include "app/viewer/window.h"
#include "engine/resources.h"
#include "model/error.h"

namespace psplat {
namespace viewer {

using Clock = std::chrono::steady_clock;

// Two frames in flight: the CPU prepares one while the device draws the other. One renderer
// serves both (RendererOptions::framesInFlight; beginFrame(slot) once the slot's fence has
// signalled); each slot has its own offscreen target, command buffer, fence and semaphore.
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
  Image target;  // offscreen, as HeadlessTarget's: the image psplat render reads back
  TargetFormat targetFormat = TargetFormat::Rgba8;
  // What the slot's last frame drew.
  Camera camera;
  ViewModes modes;
  FrameStats stats;
  long frame = -1;
};

// The public API's Status as the viewer's usual error: a psplat::Error with its sentence.
inline void check(const Status& status) {
  if (status) return;
  Error::Kind kind = Error::Kind::Invalid;
  switch (status.code()) {
    case StatusCode::Unsupported: kind = Error::Kind::Unsupported; break;
    case StatusCode::OutOfHostMemory: kind = Error::Kind::HostMemory; break;
    case StatusCode::OutOfDeviceMemory:
    case StatusCode::VulkanError: kind = Error::Kind::Vulkan; break;
    default: break;
  }
  throw Error(status.message(), kind, int(status.vkResult()));
}
template <class T>
T take(Result<T>&& result) {
  check(result.status());
  return std::move(result).value();
}

inline std::string triple(const glm::dvec3& v) {
  char text[128];
  std::snprintf(text, sizeof text, "%.17g,%.17g,%.17g", v.x, v.y, v.z);
  return text;
}

inline std::string number(double v, const char* format = "%.17g") {
  char text[64];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

}  // namespace viewer

struct Viewer::State {
  ViewerOptions options;
  // Destroyed by close() in the reverse order.
  std::unique_ptr<Window> window;
  std::unique_ptr<Context> ctx;
  std::optional<Engine> engine;  // borrowEngine(*ctx): the public API over the viewer's own device
  // The one renderer, for rendererBackend and rendererFormat; made again (once every slot's
  // fence has signalled) when the modes ask for another backend or format.
  std::optional<Renderer> renderer;
  Backend rendererBackend = Backend::Raster;
  TargetFormat rendererFormat = TargetFormat::Rgba8;
  viewer::Surface surface;
  std::unique_ptr<Swapchain> swapchain;
  UniqueCommandPool pool;
  std::array<viewer::FrameSlot, viewer::kFramesInFlight> slots;
  VkCommandBuffer shotCmd = VK_NULL_HANDLE;
  UniqueFence shotFence;

  // The scene the renderer draws (set once a renderer; its splats are never edited): each frame
  // writes its camera and image size into it before prepare(settings).
  Scene frameScene;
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
  viewer::Clock::time_point start = viewer::Clock::now(), titleTime = viewer::Clock::now();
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
  void waitForSlots();
  void ensureRenderer();
  void ensureSlot(viewer::FrameSlot& slot);
  void record(viewer::FrameSlot& slot, std::uint32_t imageIndex);
  void drawFrame();
  void frame();  // drawFrame, then a requested screenshot and the title
  void screenshot(const std::string& path);
  std::string nextScreenshotName() const;
  void updateTitle(bool force);
  void runInteractive();
  void runScript();
};

}  // namespace psplat

// The viewer's input: keys (the mode keys, screenshot, reset, quit, capture), mouse looks and
// held movement keys, read from the window in the interactive loop or from a script.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "app/viewer/viewer_state.h"
#include "model/error.h"

namespace psplat {

using namespace viewer;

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

}  // namespace psplat

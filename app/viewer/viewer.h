// psplat view: a window on its own Vulkan device that draws every frame as psplat render does,
// through the public API (psplat/psplat.h's Renderer, two frames in flight: prepare with the
// frame's camera, then record into an offscreen target of the current format), blits that
// target into the swapchain image and presents it. Screenshots read the offscreen
// target itself, so the first frame's is psplat render's image of the same camera.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "engine/context.h"
#include "app/viewer/script.h"
#include "app/viewer/view_modes.h"
#include <psplat/scene.h>

namespace psplat {

struct ViewerOptions {
  Scene scene;                     // loaded with the command's flags; its image size is the window's
  std::string sceneName;           // as the user named it, for the title and reproduction lines
  ViewModes modes;                 // the first frame's
  ContextOptions context;          // the window's extensions and present support are added to it
  std::vector<Camera> cameraPath;  // played one camera a frame from the first frame, then the keys fly on
  bool scripted = false;           // run `script` instead of reading the keyboard and mouse, then quit
  std::vector<ScriptStep> script;
  std::string scriptOrigin;        // the script file's name, for messages
};

class Viewer {
 public:
  // Open the window and make the device. Throws DisplayUnavailable without a display, Error
  // for anything else.
  explicit Viewer(const ViewerOptions& options);
  ~Viewer();
  Viewer(const Viewer&) = delete;
  Viewer& operator=(const Viewer&) = delete;

  // Run until the window closes, escape is pressed or the script ends. Throws Error.
  void run();
  // Wait for the device and release the window's objects; the context stays for its
  // validation messages.
  void close();

  const Context& context() const;
  // The camera of every frame drawn, in order (what --record writes).
  const std::vector<Camera>& cameras() const;
  // "N frames in T s (F fps), ..." for the closing line.
  std::string summary() const;

 private:
  struct State;
  std::unique_ptr<State> s_;
};

}  // namespace psplat

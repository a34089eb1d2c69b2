// The viewer's window (GLFW, no client API: Vulkan draws into it) and its input: key presses,
// mouse motion while the left button is held or the cursor is captured, the wheel, resizes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include <psplat/scene.h>
#include "model/error.h"

struct GLFWwindow;

namespace psplat {

// There is no display to open a window on, or it offers Vulkan no surface. The sentence says
// which, and what to do.
class DisplayUnavailable : public Error {
 public:
  using Error::Error;
};

struct InputEvents {
  std::vector<char> pressed;     // keys pressed since the last poll: 'a'-'z', '0'-'9', 27 escape, '\t' tab
  double lookX = 0, lookY = 0;   // mouse motion while dragging or captured, pixels (right, down)
  double wheel = 0;              // wheel steps, positive away from the user
  bool resized = false;          // the framebuffer changed size
};

class Window {
 public:
  // Initialise GLFW and open a window of `size` pixels. Throws DisplayUnavailable.
  Window(const std::string& title, ImageSize size);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  // The instance extensions Vulkan needs for this window system's surfaces.
  static std::vector<std::string> requiredInstanceExtensions();
  // Whether `family` of `device` can present to this window system (no surface needed).
  static bool presentSupport(VkInstance instance, VkPhysicalDevice device, std::uint32_t family);
  // Throws Error when the surface cannot be made; the caller destroys it before the instance.
  VkSurfaceKHR createSurface(VkInstance instance);

  VkExtent2D framebufferSize() const;
  void setTitle(const std::string& title);
  void setSize(ImageSize size);
  bool shouldClose() const;
  // Collect the events that arrived since the last call.
  InputEvents poll();
  void waitEvents();
  // Whether the (movement) key is held down now.
  bool keyDown(char key) const;
  // Tab: capture the cursor (mouse motion looks without a button held) or release it.
  void toggleCapture();

 private:
  static void onKey(GLFWwindow*, int key, int scancode, int action, int mods);
  static void onCursor(GLFWwindow*, double x, double y);
  static void onScroll(GLFWwindow*, double dx, double dy);
  static void onFramebuffer(GLFWwindow*, int width, int height);
  GLFWwindow* window_ = nullptr;
  InputEvents events_;
  bool captured_ = false, haveCursor_ = false;
  double cursorX_ = 0, cursorY_ = 0;
};

}  // namespace psplat

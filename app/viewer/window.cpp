#include "app/viewer/window.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include "engine/vk_check.h"
#include "model/error.h"

namespace psplat {
namespace {

std::string lastGlfwError;
void onGlfwError(int, const char* description) { lastGlfwError = description ? description : "(no description)"; }

// GLFW's key code for a key name ('a'-'z', '0'-'9', 27, '\t'), and back.
int glfwKey(char key) {
  if (key >= 'a' && key <= 'z') return GLFW_KEY_A + (key - 'a');
  if (key >= '0' && key <= '9') return GLFW_KEY_0 + (key - '0');
  if (key == 27) return GLFW_KEY_ESCAPE;
  if (key == '\t') return GLFW_KEY_TAB;
  return GLFW_KEY_UNKNOWN;
}
char keyName(int key) {
  if (key >= GLFW_KEY_A && key <= GLFW_KEY_Z) return char('a' + (key - GLFW_KEY_A));
  if (key >= GLFW_KEY_0 && key <= GLFW_KEY_9) return char('0' + (key - GLFW_KEY_0));
  if (key == GLFW_KEY_ESCAPE) return 27;
  if (key == GLFW_KEY_TAB) return '\t';
  return 0;
}

}  // namespace

Window::Window(const std::string& title, ImageSize size) {
  glfwSetErrorCallback(onGlfwError);
  if (!glfwInit())
    throw DisplayUnavailable("there is no display to open a window on (" + lastGlfwError +
                             "); run it in a desktop session, or under xvfb-run for a virtual display");
  if (!glfwVulkanSupported()) {
    glfwTerminate();
    throw DisplayUnavailable("the display offers Vulkan no window surface (GLFW finds no Vulkan loader with "
                             "surface support: " + lastGlfwError + ")");
  }
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  window_ = glfwCreateWindow(int(size.width), int(size.height), title.c_str(), nullptr, nullptr);
  if (!window_) {
    glfwTerminate();
    throw DisplayUnavailable("the display refused a " + std::to_string(size.width) + "x" +
                             std::to_string(size.height) + " window (" + lastGlfwError + ")");
  }
  glfwSetWindowUserPointer(window_, this);
  glfwSetKeyCallback(window_, onKey);
  glfwSetCursorPosCallback(window_, onCursor);
  glfwSetScrollCallback(window_, onScroll);
  glfwSetFramebufferSizeCallback(window_, onFramebuffer);
}

Window::~Window() {
  if (window_) glfwDestroyWindow(window_);
  glfwTerminate();
}

std::vector<std::string> Window::requiredInstanceExtensions() {
  std::uint32_t count = 0;
  const char** names = glfwGetRequiredInstanceExtensions(&count);
  if (!names) throw DisplayUnavailable("the display offers Vulkan no window surface (" + lastGlfwError + ")");
  return std::vector<std::string>(names, names + count);
}

bool Window::presentSupport(VkInstance instance, VkPhysicalDevice device, std::uint32_t family) {
  return glfwGetPhysicalDevicePresentationSupport(instance, device, family) == GLFW_TRUE;
}

VkSurfaceKHR Window::createSurface(VkInstance instance) {
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  const VkResult result = glfwCreateWindowSurface(instance, window_, nullptr, &surface);
  if (result != VK_SUCCESS)
    throw Error("the window's Vulkan surface could not be made (" + vkResultName(result) + ": " + lastGlfwError + ")");
  return surface;
}

VkExtent2D Window::framebufferSize() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return {std::uint32_t(w), std::uint32_t(h)};
}

void Window::setTitle(const std::string& title) { glfwSetWindowTitle(window_, title.c_str()); }
void Window::setSize(ImageSize size) { glfwSetWindowSize(window_, int(size.width), int(size.height)); }
bool Window::shouldClose() const { return glfwWindowShouldClose(window_); }

InputEvents Window::poll() {
  glfwPollEvents();
  InputEvents out = std::move(events_);
  events_ = {};
  return out;
}

void Window::waitEvents() { glfwWaitEvents(); }

bool Window::keyDown(char key) const { return glfwGetKey(window_, glfwKey(key)) == GLFW_PRESS; }

void Window::toggleCapture() {
  captured_ = !captured_;
  glfwSetInputMode(window_, GLFW_CURSOR, captured_ ? GLFW_CURSOR_DISABLED : GLFW_CURSOR_NORMAL);
  haveCursor_ = false;  // the next position starts a new motion
}

void Window::onKey(GLFWwindow* w, int key, int, int action, int) {
  auto* self = static_cast<Window*>(glfwGetWindowUserPointer(w));
  if (action == GLFW_PRESS)
    if (const char name = keyName(key)) self->events_.pressed.push_back(name);
}

void Window::onCursor(GLFWwindow* w, double x, double y) {
  auto* self = static_cast<Window*>(glfwGetWindowUserPointer(w));
  const bool looking = self->captured_ || glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
  if (looking && self->haveCursor_) {
    self->events_.lookX += x - self->cursorX_;
    self->events_.lookY += y - self->cursorY_;
  }
  self->cursorX_ = x;
  self->cursorY_ = y;
  self->haveCursor_ = true;
}

void Window::onScroll(GLFWwindow* w, double, double dy) {
  static_cast<Window*>(glfwGetWindowUserPointer(w))->events_.wheel += dy;
}

void Window::onFramebuffer(GLFWwindow* w, int, int) {
  static_cast<Window*>(glfwGetWindowUserPointer(w))->events_.resized = true;
}

}  // namespace psplat

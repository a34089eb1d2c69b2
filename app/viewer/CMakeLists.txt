# The interactive viewer (psplat view): a GLFW window with a Vulkan swapchain, on its own device
# made through the engine's Context, drawing with the engine's public API.
# Debian 12: libglfw3-dev (3.3), config in /usr/lib/x86_64-linux-gnu/cmake/glfw3.
find_package(glfw3 3.3 CONFIG REQUIRED)
find_package(Imath CONFIG REQUIRED)

add_library(psplat_viewer STATIC
  camera_path.cpp
  fly_camera.cpp
  script.cpp
  view_modes.cpp
  window.cpp
  swapchain.cpp
  viewer.cpp
  viewer_input.cpp
  viewer_frame.cpp
  viewer_screenshot.cpp
)
target_include_directories(psplat_viewer PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(psplat_viewer PUBLIC psplat_app PRIVATE glfw Imath::Imath)
psplat_exact_float(psplat_viewer)

# The Vulkan engine (a library a host embeds) and the psplat program, its thin client.
find_package(Vulkan REQUIRED)
find_package(PNG REQUIRED)
find_package(OpenEXR REQUIRED)

add_library(psplat_engine STATIC
  vk_check.cpp
  context.cpp
  resources.cpp
  splat_renderer.cpp
  headless.cpp
  render.cpp
  image_io.cpp
  bench.cpp
  flythrough.cpp
)
target_include_directories(psplat_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(psplat_engine
  PUBLIC psplat_core psplat_scenes psplat_shaders Vulkan::Vulkan
  PRIVATE PNG::PNG OpenEXR::OpenEXR)

add_executable(psplat
  cli/main.cpp
  cli/scene_flags.cpp
  cli/engine_flags.cpp
  cli/render_command.cpp
  cli/bench_command.cpp
  cli/hw_command.cpp
  cli/flythrough_command.cpp
)
target_link_libraries(psplat PRIVATE psplat_engine psplat_hwmodel)

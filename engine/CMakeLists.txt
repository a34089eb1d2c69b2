# The Vulkan engine (a library a host embeds) and the psplat program, its thin client.
find_package(Vulkan REQUIRED)
find_package(PNG REQUIRED)
find_package(OpenEXR REQUIRED)
# Debian 12: libcli11-dev (2.1), header-only, config in /usr/share/cmake/CLI11.
find_package(CLI11 CONFIG REQUIRED)

add_library(psplat_engine STATIC
  vk_check.cpp
  context.cpp
  resources.cpp
  splat_renderer.cpp
  compute_renderer.cpp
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

# The trade-off measurement (psplat tradeoff): the engine, the hardware model and the ground
# truth side by side, and its plot, drawn with cairo (text needs a font fontconfig finds).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
add_library(psplat_tradeoff STATIC tradeoff.cpp plot.cpp)
target_include_directories(psplat_tradeoff PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(psplat_tradeoff PUBLIC psplat_engine psplat_hwmodel psplat_reference PRIVATE PkgConfig::CAIRO)

add_executable(psplat
  cli/main.cpp
  cli/command_line.cpp
  cli/scene_flags.cpp
  cli/engine_flags.cpp
  cli/render_command.cpp
  cli/bench_command.cpp
  cli/hw_command.cpp
  cli/flythrough_command.cpp
  cli/tradeoff_command.cpp
)
target_link_libraries(psplat PRIVATE psplat_engine psplat_hwmodel psplat_tradeoff CLI11::CLI11)

# The footprint mappings' error over angle and distance (docs/kernels.md): a measuring tool.
add_executable(psplat_footprint_error tools/footprint_error.cpp)
target_link_libraries(psplat_footprint_error PRIVATE psplat_engine)

# A region of a PNG, enlarged: for figures (docs/make_figures.sh).
add_executable(psplat_png_crop tools/png_crop.cpp)
target_link_libraries(psplat_png_crop PRIVATE PNG::PNG)

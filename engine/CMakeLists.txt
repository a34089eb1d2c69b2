# The Vulkan engine (a library a host embeds), the application layer, and the psplat program,
# their thin client.
find_package(Vulkan REQUIRED)
find_package(PNG REQUIRED)
find_package(OpenEXR REQUIRED)
# Debian 12: libcli11-dev (2.1), header-only, config in /usr/share/cmake/CLI11.
find_package(CLI11 CONFIG REQUIRED)

# What a host embeds (psplat::engine once installed): the context, resources and the splat
# renderer, with the SPIR-V compiled into it, on psplat_core and psplat_scenes. No image files,
# no windowing, nothing of the application.
add_library(psplat_engine STATIC
  vk_check.cpp
  context.cpp
  resources.cpp
  host_view.cpp
  renderer_parts.cpp
  splat_renderer.cpp
  compute_renderer.cpp
)
target_include_directories(psplat_engine PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
# The generated SPIR-V headers are compiled into the library: an installed engine needs no
# shader files at run time (BUILD_INTERFACE: they are not installed).
target_link_libraries(psplat_engine
  PUBLIC psplat_core psplat_scenes Vulkan::Vulkan
  PRIVATE $<BUILD_INTERFACE:psplat_shaders>)
set_target_properties(psplat_engine PROPERTIES EXPORT_NAME engine)
add_library(psplat::engine ALIAS psplat_engine)

# The application layer on top (not installed): headless targets and one-call rendering, image
# files, the bench and the fly-through. The psplat program, the tests and the tools link it.
add_library(psplat_app STATIC
  headless.cpp
  render.cpp
  image_io.cpp
  bench.cpp
  flythrough.cpp
)
target_include_directories(psplat_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(psplat_app
  PUBLIC psplat_engine
  PRIVATE psplat_shaders PNG::PNG OpenEXR::OpenEXR)

# The trade-off measurement (psplat tradeoff): the engine, the hardware model and the ground
# truth side by side, and its plot, drawn with cairo (text needs a font fontconfig finds).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
add_library(psplat_tradeoff STATIC tradeoff.cpp plot.cpp)
target_include_directories(psplat_tradeoff PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(psplat_tradeoff PUBLIC psplat_app psplat_hwmodel psplat_reference PRIVATE PkgConfig::CAIRO)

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
target_link_libraries(psplat PRIVATE psplat_app psplat_hwmodel psplat_tradeoff CLI11::CLI11)
# build/psplat in psplat's own binary folder, also inside a parent project.
set_target_properties(psplat PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The footprint mappings' error over angle and distance (docs/kernels.md): a measuring tool.
add_executable(psplat_footprint_error tools/footprint_error.cpp)
target_link_libraries(psplat_footprint_error PRIVATE psplat_app)

# A region of a PNG, enlarged: for figures (docs/make_figures.sh).
add_executable(psplat_png_crop tools/png_crop.cpp)
target_link_libraries(psplat_png_crop PRIVATE PNG::PNG)

# The interactive viewer (psplat view), built into the program.
add_subdirectory(viewer)
target_sources(psplat PRIVATE cli/view_command.cpp)
target_link_libraries(psplat PRIVATE psplat_viewer)

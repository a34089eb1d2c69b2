# The Vulkan library a host embeds (psplat::engine once installed), and only that: the context,
# resources and both renderers, with the SPIR-V compiled into it, on psplat_core and
# psplat_model. No image files, no windowing, no loaders, nothing of the application (app/).
find_package(Vulkan REQUIRED)

add_library(psplat_engine STATIC
  vk_check.cpp
  context.cpp
  resources.cpp
  commands.cpp
  readback.cpp
  host_view.cpp
  device_workarounds.cpp
  renderer_parts.cpp
  splat_renderer.cpp
  compute_renderer.cpp
)
target_include_directories(psplat_engine PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
# The generated SPIR-V headers are compiled into the library: an installed engine needs no
# shader files at run time (BUILD_INTERFACE: they are not installed).
target_link_libraries(psplat_engine
  PUBLIC psplat_core psplat_model Vulkan::Vulkan
  PRIVATE $<BUILD_INTERFACE:psplat_shaders>)
psplat_exact_float(psplat_engine)
set_target_properties(psplat_engine PROPERTIES EXPORT_NAME engine)
add_library(psplat::engine ALIAS psplat_engine)

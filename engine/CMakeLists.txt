# The Vulkan library a host embeds (psplat::engine once installed), and only that: the context,
# resources and both renderers behind the public API (include/psplat/psplat.h), with the SPIR-V
# compiled into it, on psplat_core and psplat_model. No image files, no windowing, no loaders,
# nothing of the application (app/).
#
# It calls Vulkan only through the functions it loads (vk_dispatch.h): compiled with
# VK_NO_PROTOTYPES, it needs Vulkan's headers but does not link libvulkan (a host's loader, or
# the system's opened at run time with dlopen). Memory comes from VMA (third_party/vma).


add_library(psplat_engine STATIC
  vk_dispatch.cpp
  vk_check.cpp
  vma_impl.cpp
  context.cpp
  resources.cpp
  device_memory.cpp
  commands.cpp
  readback.cpp
  host_view.cpp
  device_workarounds.cpp
  renderer_parts.cpp
  splat_renderer.cpp
  splat_layers.cpp
  layer_depth.cpp
  splat_scene.cpp
  compute_bins.cpp
  compute_renderer.cpp
  compute_scene.cpp
  api.cpp
  api_renderer.cpp
)
target_include_directories(psplat_engine PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_compile_definitions(psplat_engine PRIVATE VK_NO_PROTOTYPES)
# VMA is third-party code: its own warnings are not ours to fix.
set_source_files_properties(vma_impl.cpp PROPERTIES COMPILE_OPTIONS "-w")
# The generated SPIR-V headers are compiled into the library: an installed engine needs no
# shader files at run time (BUILD_INTERFACE: they are not installed).
target_link_libraries(psplat_engine
  PUBLIC psplat_core psplat_model Vulkan::Headers
  PRIVATE $<BUILD_INTERFACE:psplat_shaders> ${CMAKE_DL_LIBS} Threads::Threads)
psplat_exact_float(psplat_engine)
set_target_properties(psplat_engine PROPERTIES EXPORT_NAME engine)
add_library(psplat::engine ALIAS psplat_engine)

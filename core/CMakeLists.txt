# The splat primitive's one definition: the view and Eq. 3, 4 and 12, the footprint mappings, AA
# schemes and kernels (core/splat_math.glsl, shared with the shaders), the footprint tables and
# the draw order. The engine, the hardware model and the reference all build on it. No Vulkan.
add_library(psplat_core STATIC
  primitive.cpp
  footprint.cpp
  draw_order.cpp
  raster_rules.cpp
  tile_bins.cpp
  draw_order_cache.cpp
  metrics.cpp
  parallel.cpp
  atomic_file.cpp
  layers.cpp
  bricks.cpp
)
target_include_directories(psplat_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(psplat_core PUBLIC psplat_model glm::glm Threads::Threads)
psplat_exact_float(psplat_core)
set_target_properties(psplat_core PROPERTIES EXPORT_NAME core)

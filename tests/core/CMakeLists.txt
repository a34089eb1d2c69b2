psplat_add_test(test_core SOURCES primitive_test.cpp footprint_test.cpp splat_math_test.cpp metrics_test.cpp draw_order_sort_test.cpp
  frame_key_test.cpp raster_rules_test.cpp principal_point_test.cpp spherical_harmonics_test.cpp layers_test.cpp orthographic_test.cpp
  bricks_test.cpp
  LIBS psplat_core)
# The compute backend's binning on 1 to 8 threads: the same bytes (docs/rendering.md#determinism).
psplat_add_test(test_tile_bins_threads SOURCES tile_bins_threads_test.cpp LIBS psplat_core psplat_loaders)

# The library a host embeds: both renderers' images, the host API, contexts, failure clean-up.
# `device`: render checks that hold on any device; `lavapipe`: the program also holds checks
# that hold only on lavapipe, which skip elsewhere (tests/common/lavapipe.h).
psplat_add_test(test_render SOURCES splat_render_test.cpp checkerboard_aa_test.cpp embedding_test.cpp failure_cleanup_test.cpp
  footprint_modes_test.cpp mixed_sizes_test.cpp edit_in_place_test.cpp LIBS psplat_app
  LABELS "fast;device;lavapipe")
psplat_test_at_vector_width(test_render 128)
psplat_add_test(test_host_api SOURCES host_api_test.cpp host_jitter_test.cpp orthographic_render_test.cpp LIBS psplat_app psplat_reference
  LABELS "fast;device")
psplat_test_at_vector_width(test_host_api 128)
psplat_add_test(test_context SOURCES context_test.cpp resources_test.cpp LIBS psplat_app LABELS "fast;device")
psplat_add_test(test_public_api SOURCES public_api_test.cpp device_memory_test.cpp LIBS psplat_app LABELS "fast;device;lavapipe")
psplat_add_test(test_compute SOURCES compute_backend_test.cpp compute_bins_test.cpp host_compute_test.cpp compute_counters_test.cpp
  work_counters_device_test.cpp
  LIBS psplat_app psplat_hwmodel
  LABELS "fast;device;lavapipe")
add_dependencies(test_compute psplat)
psplat_test_at_vector_width(test_compute 128)
# The device-name parser of the lavapipe vector-width workaround: no device needed.
psplat_add_test(test_device_workarounds SOURCES device_workarounds_test.cpp LIBS psplat_engine)
# A host's jittered and asymmetric projections as psplat's camera, on the CPU: no device needed.
psplat_add_test(test_host_camera SOURCES host_camera_test.cpp LIBS psplat_engine)
# The expected depth in a host's depth attachment, both backends.
psplat_add_test(test_host_depth SOURCES host_depth_test.cpp LIBS psplat_app LABELS "fast;device")
# The raster backend's layers against the compute backend's.
psplat_add_test(test_raster_layers SOURCES raster_layers_test.cpp LIBS psplat_app LABELS "fast;device")
# The compute backend's depth, normal and id layers against closed forms and the reference.
psplat_add_test(test_compute_layers SOURCES compute_layers_test.cpp LIBS psplat_app psplat_reference
  LABELS "fast;device")

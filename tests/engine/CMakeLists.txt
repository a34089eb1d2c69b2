# The library a host embeds: both renderers' images, the host API, contexts, failure clean-up.
psplat_add_test(test_render SOURCES splat_render_test.cpp checkerboard_aa_test.cpp embedding_test.cpp failure_cleanup_test.cpp
  footprint_modes_test.cpp mixed_sizes_test.cpp LIBS psplat_app)
psplat_test_at_vector_width(test_render 128)
psplat_add_test(test_host_api SOURCES host_api_test.cpp LIBS psplat_app)
psplat_test_at_vector_width(test_host_api 128)
psplat_add_test(test_context SOURCES context_test.cpp LIBS psplat_app)
psplat_add_test(test_compute SOURCES compute_backend_test.cpp host_compute_test.cpp LIBS psplat_app psplat_hwmodel)
add_dependencies(test_compute psplat)
psplat_test_at_vector_width(test_compute 128)
# The device-name parser of the lavapipe vector-width workaround: no device needed.
psplat_add_test(test_device_workarounds SOURCES device_workarounds_test.cpp LIBS psplat_engine)

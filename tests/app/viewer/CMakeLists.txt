# The viewer: its script, camera-path and mode-key parts without a display, and psplat view
# itself under a virtual X display (xvfb-run; the tests skip, saying so, without it).
find_package(PNG REQUIRED)
find_package(OpenEXR REQUIRED)
psplat_add_test(test_viewer_parts SOURCES viewer_parts_test.cpp context_options_test.cpp LIBS psplat_viewer
  LABELS "fast;device")
psplat_add_test(test_viewer SOURCES viewer_test.cpp LIBS psplat_app PNG::PNG OpenEXR::OpenEXR LABELS "fast;device")
add_dependencies(test_viewer psplat)
psplat_test_at_vector_width(test_viewer 128)

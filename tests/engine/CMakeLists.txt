psplat_add_test(test_render SOURCES splat_render_test.cpp checkerboard_aa_test.cpp embedding_test.cpp failure_cleanup_test.cpp
  footprint_modes_test.cpp LIBS psplat_engine)
psplat_add_test(test_cli SOURCES cli_test.cpp LIBS psplat_scenes)
add_dependencies(test_cli psplat)
find_package(OpenEXR REQUIRED)
find_package(PNG REQUIRED)
psplat_add_test(test_image_io SOURCES image_io_test.cpp LIBS psplat_engine OpenEXR::OpenEXR PNG::PNG)
psplat_add_test(test_context SOURCES context_test.cpp LIBS psplat_engine)

psplat_add_test(test_render SOURCES splat_render_test.cpp checkerboard_aa_test.cpp embedding_test.cpp
  footprint_modes_test.cpp mixed_sizes_test.cpp LIBS psplat_engine)
find_package(OpenEXR REQUIRED)
find_package(PNG REQUIRED)
psplat_add_test(test_cli SOURCES cli_test.cpp LIBS psplat_scenes PNG::PNG)
add_dependencies(test_cli psplat)
psplat_add_test(test_tradeoff SOURCES tradeoff_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_tradeoff psplat)
psplat_add_test(test_image_io SOURCES image_io_test.cpp LIBS psplat_engine OpenEXR::OpenEXR PNG::PNG)

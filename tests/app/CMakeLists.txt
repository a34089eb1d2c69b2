# The application: the psplat program's commands, image files, the trade-off, and the viewer.
find_package(OpenEXR REQUIRED)
find_package(PNG REQUIRED)
psplat_add_test(test_cli SOURCES cli_test.cpp cli_layers_test.cpp LIBS psplat_app PNG::PNG LABELS "fast;device")
add_dependencies(test_cli psplat)
psplat_test_at_vector_width(test_cli 128)
psplat_add_test(test_frame_sequence SOURCES frame_sequence_test.cpp LIBS psplat_app PNG::PNG LABELS "fast;device")
add_dependencies(test_frame_sequence psplat)
psplat_add_test(test_tradeoff SOURCES tradeoff_test.cpp LIBS psplat_model nlohmann_json::nlohmann_json LABELS "fast;device")
add_dependencies(test_tradeoff psplat)
psplat_add_test(test_image_io SOURCES image_io_test.cpp LIBS psplat_app OpenEXR::OpenEXR PNG::PNG)
add_subdirectory(viewer)
# psplat compare gating a golden image (tests/app/data/README.md says how it is regenerated).
find_package(ZLIB REQUIRED)
psplat_add_test(test_compare SOURCES compare_test.cpp LIBS psplat_model nlohmann_json::nlohmann_json ZLIB::ZLIB)
add_dependencies(test_compare psplat)
psplat_test_at_vector_width(test_compare 128)
# Determinism (docs/rendering.md#determinism): the same bytes across llvmpipe's thread counts and
# vector widths, repeated runs and, where promised, the two backends. It sets the widths itself.
psplat_add_test(test_determinism SOURCES determinism_test.cpp LIBS psplat_loaders nlohmann_json::nlohmann_json)
add_dependencies(test_determinism psplat)
# psplat_mpi under mpirun, only where it is built (-DPSPLAT_MPI=ON): label `mpi`.
if(PSPLAT_MPI)
  add_subdirectory(mpi)
endif()

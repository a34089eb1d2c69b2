find_package(Imath REQUIRED)
find_package(OpenEXR REQUIRED)
find_library(PSPLAT_GMP_LIBRARY gmp REQUIRED)
find_library(PSPLAT_GMPXX_LIBRARY gmpxx REQUIRED)

# Fast: grammar, bit patterns, the blend unit and its specialised kernels, the splat unit
# against the reference and against its general path, advise's sweep, stability.
psplat_add_test(test_hwmodel
  SOURCES number_format_test.cpp blend_unit_test.cpp blend_kernels_test.cpp splat_unit_test.cpp stability_test.cpp
          advisor_test.cpp subpixel_bits_test.cpp library_messages_test.cpp stage_knobs_test.cpp
          early_termination_test.cpp work_counters_test.cpp
  LIBS psplat_hwmodel psplat_loaders Imath::Imath ${PSPLAT_GMPXX_LIBRARY} ${PSPLAT_GMP_LIBRARY} nlohmann_json::nlohmann_json)

# Against the Vulkan device: needs the engine. Bit for bit against lavapipe's rules, so labelled
# `lavapipe`: they skip, saying so, on any other device (tests/common/lavapipe.h).
if(TARGET psplat_engine)
  psplat_add_test(test_hwmodel_gpu SOURCES gpu_compare_test.cpp LIBS psplat_hwmodel psplat_loaders psplat_app
    LABELS "fast;lavapipe")
  psplat_test_at_vector_width(test_hwmodel_gpu 128)
  psplat_add_test(test_hw_cli SOURCES hw_cli_test.cpp hw_stages_cli_test.cpp advise_stages_cli_test.cpp LIBS psplat_engine nlohmann_json::nlohmann_json OpenEXR::OpenEXR
    LABELS "fast;lavapipe")
  add_dependencies(test_hw_cli psplat)
  psplat_test_at_vector_width(test_hw_cli 128)
  psplat_add_test(test_et_cli SOURCES et_cli_test.cpp LIBS psplat_engine nlohmann_json::nlohmann_json
    LABELS "fast;lavapipe")
  add_dependencies(test_et_cli psplat)
endif()

# Exact conversion checks against GMP rationals: small formats in the fast suite, every format
# of at most 16 bits under the label exhaustive (ctest -L exhaustive).
psplat_add_test(test_hwmodel_formats
  SOURCES number_format_exhaustive_test.cpp
  LIBS psplat_hwmodel psplat_loaders Imath::Imath ${PSPLAT_GMPXX_LIBRARY} ${PSPLAT_GMP_LIBRARY})
psplat_add_test(test_hwmodel_exhaustive
  SOURCES number_format_exhaustive_test.cpp
  LIBS psplat_hwmodel psplat_loaders Imath::Imath ${PSPLAT_GMPXX_LIBRARY} ${PSPLAT_GMP_LIBRARY}
  LABELS exhaustive)
target_compile_definitions(test_hwmodel_exhaustive PRIVATE PSPLAT_EXHAUSTIVE)

# The specialised blend kernels on 50 times more fragments, and advise on the full checkerboard
# against the rows recorded from the format-by-format sweep (tests/hwmodel/data).
psplat_add_test(test_hwmodel_kernels_exhaustive
  SOURCES blend_kernels_test.cpp advisor_test.cpp
  LIBS psplat_hwmodel psplat_loaders nlohmann_json::nlohmann_json
  LABELS exhaustive)
target_compile_definitions(test_hwmodel_kernels_exhaustive PRIVATE PSPLAT_EXHAUSTIVE)

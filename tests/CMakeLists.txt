find_package(GTest REQUIRED)
include(GoogleTest)

# Where the project's shared data lives (../shared beside the clone); tests skip, saying why,
# when it is absent.
get_filename_component(PSPLAT_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" ABSOLUTE)

# psplat_add_test(NAME SOURCES... [LIBS libs...] [LABELS labels...])
function(psplat_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  # Shared fixtures are included as "tests/common/...".
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  psplat_exact_float(${name})
  target_compile_definitions(${name} PRIVATE
    PSPLAT_SHARED_DIR="${PSPLAT_SHARED_DIR}"
    PSPLAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PSPLAT_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set(labels ${T_LABELS})
  if(NOT labels)
    set(labels fast)
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS "${labels}" DISCOVERY_TIMEOUT 60)
endfunction()

# psplat_test_at_vector_width(NAME BITS): NAME's tests once more, named "wBITS.<test>", with
# LP_NATIVE_VECTOR_WIDTH=BITS in their environment and the label vectorBITS only, so that a
# runner whose CPU has the other width runs them too (docs/ci.md; .ci/run runs
# `ctest -L vector128`). Called after psplat_add_test(NAME ...) for the render and GPU tests;
# an ENVIRONMENT that psplat_add_test gives its tests belongs beside LP_NATIVE_VECTOR_WIDTH here.
function(psplat_test_at_vector_width name bits)
  gtest_discover_tests(${name} TEST_PREFIX "w${bits}." DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "vector${bits}" ENVIRONMENT "LP_NATIVE_VECTOR_WIDTH=${bits}")
endfunction()

# One folder per source folder (tests/core tests core/, ...); tests/common holds the fixtures
# several of them share.
add_subdirectory(model)
add_subdirectory(core)
add_subdirectory(reference)
add_subdirectory(scenes)
if(PSPLAT_FUZZ)
  add_subdirectory(fuzz)
endif()
add_subdirectory(hwmodel)
if(PSPLAT_BUILD_ENGINE)
  add_subdirectory(engine)
  add_subdirectory(app)
endif()

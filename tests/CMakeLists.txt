find_package(GTest REQUIRED)
include(GoogleTest)

# Where the project's shared data lives (../shared beside the clone); tests skip, saying why,
# when it is absent.
get_filename_component(PSPLAT_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" ABSOLUTE)

# The Vulkan device every test draws on: ctest sets PSPLAT_DEVICE to it for each test, and the
# tests and the psplat runs they make read it (contextOptionsFromEnvironment). The checks
# labelled `lavapipe` hold only there and skip, saying so, elsewhere; those labelled `device`
# hold on any device: on a GPU, configure -DPSPLAT_TEST_DEVICE=<part of its name> and run
# ctest -L device.
set(PSPLAT_TEST_DEVICE "llvmpipe" CACHE STRING "the Vulkan device the tests use (PSPLAT_DEVICE): a part of its name")

# psplat_add_test(NAME SOURCES... [LIBS libs...] [LABELS labels...]): labels `fast` unless
# given; `device` for render checks that hold on any device, `lavapipe` for those that hold
# only on lavapipe.
function(psplat_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  # Tests that play the host call Vulkan themselves, through the system loader.
  if(TARGET Vulkan::Vulkan)
    target_link_libraries(${name} PRIVATE Vulkan::Vulkan)
  endif()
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
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  # The labels and the device go on every discovered test once ctest has read them (after the
  # discovery's own include file): gtest_discover_tests' PROPERTIES would split a list of labels
  # into separate arguments.
  set(properties "${CMAKE_CURRENT_BINARY_DIR}/${name}_properties.cmake")
  file(WRITE "${properties}"
    "if(DEFINED ${name}_TESTS)\n"
    "  set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS \"${labels}\"\n"
    "    ENVIRONMENT \"PSPLAT_DEVICE=${PSPLAT_TEST_DEVICE}\")\n"
    "endif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${properties}")
endfunction()

# psplat_test_at_vector_width(NAME BITS): NAME's tests once more, named "wBITS.<test>", with
# LP_NATIVE_VECTOR_WIDTH=BITS in their environment and the label vectorBITS only, so that a
# runner whose CPU has the other width runs them too (docs/ci.md; .ci/run runs
# `ctest -L vector128`). Called after psplat_add_test(NAME ...) for the render and GPU tests;
# they draw on the same pinned device (PSPLAT_DEVICE) as NAME's own.
function(psplat_test_at_vector_width name bits)
  gtest_discover_tests(${name} TEST_PREFIX "w${bits}." TEST_LIST ${name}_w${bits}_TESTS DISCOVERY_TIMEOUT 60)
  set(properties "${CMAKE_CURRENT_BINARY_DIR}/${name}_w${bits}_properties.cmake")
  file(WRITE "${properties}"
    "if(DEFINED ${name}_w${bits}_TESTS)\n"
    "  set_tests_properties(\${${name}_w${bits}_TESTS} PROPERTIES LABELS \"vector${bits}\"\n"
    "    ENVIRONMENT \"LP_NATIVE_VECTOR_WIDTH=${bits};PSPLAT_DEVICE=${PSPLAT_TEST_DEVICE}\")\n"
    "endif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${properties}")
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
add_subdirectory(bench)
if(PSPLAT_BUILD_ENGINE)
  add_subdirectory(engine)
  add_subdirectory(app)
  # psplat as a host takes it: the installed package, add_subdirectory and FetchContent.
  add_subdirectory(install)
endif()

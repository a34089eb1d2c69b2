cmake_minimum_required(VERSION 3.22)
project(psplat VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# A parent project that adds psplat with add_subdirectory or FetchContent keeps its own build
# type, warnings and output folders: psplat sets them only when it is the top-level project.
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(PSPLAT_BUILD_ENGINE "Build the Vulkan engine and the psplat program (model, core, loaders, reference and hwmodel build without it)" ON)
option(PSPLAT_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(PSPLAT_INSTALL "Install the engine library, its headers and the psplat package config" ON)
option(PSPLAT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PSPLAT_FUZZ "Build libFuzzer targets (needs clang)" OFF)

if(PSPLAT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(PROJECT_IS_TOP_LEVEL)
  add_compile_options(-Wall -Wextra -Wno-missing-field-initializers)
  # The command-line program lands at build/psplat (inside a parent project, the psplat target
  # alone goes to psplat's binary folder: app/CMakeLists.txt).
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endif()

find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

# psplat_exact_float(target): the target's own files compute as the GPU does, operation by
# operation, with no fused multiply-add (core/splat_math.glsl in C++ must round as the shaders
# do). Private to psplat's targets: a host that links psplat keeps its own floating-point flags.
function(psplat_exact_float target)
  target_compile_options(${target} PRIVATE -ffp-contract=off)
endfunction()

# The folders are the architecture (README.md, "Layout"):
#   model/      the scene and ellipsoid types and psplat::Error          psplat_model
#   core/       the splat primitive's one definition, no Vulkan          psplat_core
#   scenes/     scene files, generators and data loaders                 psplat_loaders
#   reference/  the float64 ground truth                                 psplat_reference
#   hwmodel/    the proposed splat hardware, bit for bit                 psplat_hwmodel
#   engine/     the Vulkan library a host embeds, and only that          psplat_engine
#   app/        the application on top: the psplat program and viewer   psplat_app, psplat
#   tools/      small measuring programs; bench/ side-by-side benchmarks
add_subdirectory(model)
add_subdirectory(core)
add_subdirectory(scenes)
add_subdirectory(reference)
add_subdirectory(hwmodel)
if(PSPLAT_BUILD_ENGINE)
  # The engine needs Vulkan's headers only (it loads the functions itself); the application and
  # the tests link the loader.
  find_package(Vulkan REQUIRED)
  add_subdirectory(shaders)
  add_subdirectory(engine)
  add_subdirectory(app)
  add_subdirectory(tools)
endif()
add_subdirectory(bench)

if(PSPLAT_BUILD_ENGINE AND PSPLAT_INSTALL)
  include(cmake/install.cmake)
endif()

if(PSPLAT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  # The installed package, used by a separate project (examples/host) as a host would use it.
  if(PSPLAT_BUILD_ENGINE AND PSPLAT_INSTALL)
    add_subdirectory(tests/install)
    add_test(NAME install.HostExampleFindsThePackageAndHidesSplatsBehindItsMesh
      COMMAND ${PROJECT_SOURCE_DIR}/tests/install/check_host_example.sh ${PROJECT_BINARY_DIR}
              $<TARGET_FILE:psplat_check_host_frame>)
    set_tests_properties(install.HostExampleFindsThePackageAndHidesSplatsBehindItsMesh PROPERTIES
      LABELS "install;device" ENVIRONMENT "PSPLAT_DEVICE=${PSPLAT_TEST_DEVICE}")
  endif()
endif()

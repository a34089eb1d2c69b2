cmake_minimum_required(VERSION 3.22)
project(psplat VERSION 0.2.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# A parent project that adds psplat with add_subdirectory or FetchContent keeps its own build
# type, warnings and output folders: psplat sets them only when it is the top-level project.
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# As the top-level project psplat builds everything. Inside a host (add_subdirectory or
# FetchContent, docs/embedding.md) it builds only what a host embeds, model, core and the engine
# (psplat::engine), and what the host turns on here.
option(PSPLAT_BUILD_ENGINE "Build the Vulkan engine (model, core, loaders, reference and hwmodel build without it)" ON)
option(PSPLAT_BUILD_LOADERS "Build the data loaders (psplat::loaders)" ${PROJECT_IS_TOP_LEVEL})
option(PSPLAT_BUILD_APP "Build the application: psplat_app, the psplat program and its viewer" ${PROJECT_IS_TOP_LEVEL})
option(PSPLAT_BUILD_TOOLS "Build the measuring programs in tools/" ${PROJECT_IS_TOP_LEVEL})
option(PSPLAT_BUILD_BENCH "Build the benchmarks in bench/" ${PROJECT_IS_TOP_LEVEL})
option(PSPLAT_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(PSPLAT_INSTALL "Install the engine library, its headers and the psplat package config" ${PROJECT_IS_TOP_LEVEL})
option(PSPLAT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PSPLAT_FUZZ "Build libFuzzer targets (needs clang)" OFF)
# psplat_mpi, the sort-last distributed renderer on MPI and IceT (docs/distributed.md): a program
# of its own beside psplat, so that neither psplat nor the engine a host embeds links MPI.
option(PSPLAT_MPI "Build psplat_mpi, the distributed renderer (needs MPI and IceT: ./setup.sh --mpi)" OFF)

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

# What the application, tools, benchmarks and tests build on comes with them: the application
# (where the engine is built), the loaders, the ground truth and the hardware model.
set(psplat_with_app OFF)
if(PSPLAT_BUILD_ENGINE AND (PSPLAT_BUILD_APP OR PSPLAT_BUILD_TOOLS OR PSPLAT_BUILD_TESTS))
  set(psplat_with_app ON)
endif()
set(psplat_with_loaders ${PSPLAT_BUILD_LOADERS})
set(psplat_with_truth OFF)
if(psplat_with_app OR PSPLAT_BUILD_BENCH OR PSPLAT_BUILD_TESTS)
  set(psplat_with_loaders ON)
  set(psplat_with_truth ON)
endif()

find_package(glm REQUIRED)
find_package(Threads REQUIRED)
if(PSPLAT_BUILD_ENGINE)
  # The engine needs Vulkan's headers only (it loads the functions itself), as does the loaders'
  # facade (psplat/loaders.h); the application and the tests link the loader.
  find_package(Vulkan REQUIRED)
endif()
if(psplat_with_loaders)
  find_package(nlohmann_json 3 REQUIRED)
endif()
if(PSPLAT_MPI)
  if(NOT psplat_with_app)
    message(FATAL_ERROR "PSPLAT_MPI=ON builds psplat_mpi on the application: it needs PSPLAT_BUILD_ENGINE and PSPLAT_BUILD_APP")
  endif()
  include(cmake/psplat_mpi.cmake)
endif()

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
if(psplat_with_loaders)
  add_subdirectory(scenes)
endif()
if(psplat_with_truth)
  add_subdirectory(reference)
  add_subdirectory(hwmodel)
endif()
if(PSPLAT_BUILD_ENGINE)
  add_subdirectory(shaders)
  add_subdirectory(engine)
endif()
if(psplat_with_app)
  add_subdirectory(app)
endif()
if(psplat_with_app AND PSPLAT_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(PSPLAT_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(PSPLAT_BUILD_ENGINE AND PSPLAT_INSTALL)
  include(cmake/install.cmake)
endif()

if(PSPLAT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

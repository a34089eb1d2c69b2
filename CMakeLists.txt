cmake_minimum_required(VERSION 3.22)
project(psplat VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(PSPLAT_BUILD_ENGINE "Build the Vulkan engine and the psplat program (hwmodel and scenes build without it)" ON)
option(PSPLAT_BUILD_TESTS "Build the test suite" ON)
option(PSPLAT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PSPLAT_FUZZ "Build libFuzzer targets (needs clang)" OFF)

if(PSPLAT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_options(-Wall -Wextra -Wno-missing-field-initializers)

# The command-line program lands at build/psplat.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(scenes)
add_subdirectory(core)
add_subdirectory(reference)
add_subdirectory(hwmodel)
if(PSPLAT_BUILD_ENGINE)
  add_subdirectory(shaders)
  add_subdirectory(engine)
endif()
add_subdirectory(bench)

if(PSPLAT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

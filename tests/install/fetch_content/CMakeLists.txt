# A host that takes psplat with FetchContent, here from a source folder already on disk, with
# the data loaders turned on, and links psplat::engine and psplat::loaders (docs/embedding.md);
# its program is examples/engine_only/main.cpp, which draws one splat and checks the frame.
# tests/install/check_subproject.sh builds and runs it:
#   cmake -S tests/install/fetch_content -B B -G Ninja -DPSPLAT_SOURCE_DIR=<psplat's source>
cmake_minimum_required(VERSION 3.22)
project(psplat_fetchcontent_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

set(PSPLAT_SOURCE_DIR "" CACHE PATH "psplat's source folder")
if(NOT EXISTS "${PSPLAT_SOURCE_DIR}/CMakeLists.txt")
  message(FATAL_ERROR "PSPLAT_SOURCE_DIR is '${PSPLAT_SOURCE_DIR}', which holds no psplat source tree "
    "(no CMakeLists.txt there): configure with -DPSPLAT_SOURCE_DIR=<psplat's clone>")
endif()

include(FetchContent)
FetchContent_Declare(psplat SOURCE_DIR ${PSPLAT_SOURCE_DIR})
set(PSPLAT_BUILD_LOADERS ON)  # a host gets the engine alone unless it asks for the loaders
FetchContent_MakeAvailable(psplat)
add_executable(psplat_fetchcontent_consumer ${psplat_SOURCE_DIR}/examples/engine_only/main.cpp)
target_link_libraries(psplat_fetchcontent_consumer PRIVATE psplat::engine psplat::loaders)

# A host that adds psplat's source tree with add_subdirectory and links psplat::engine
# (docs/embedding.md); its program is examples/engine_only/main.cpp, which draws one splat and
# checks the frame. tests/install/check_subproject.sh builds and runs it:
#   cmake -S tests/install/add_subdirectory -B B -G Ninja -DPSPLAT_SOURCE_DIR=<psplat's source>
cmake_minimum_required(VERSION 3.22)
project(psplat_subdirectory_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

set(PSPLAT_SOURCE_DIR "" CACHE PATH "psplat's source folder")
if(NOT EXISTS "${PSPLAT_SOURCE_DIR}/CMakeLists.txt")
  message(FATAL_ERROR "PSPLAT_SOURCE_DIR is '${PSPLAT_SOURCE_DIR}', which holds no psplat source tree "
    "(no CMakeLists.txt there): configure with -DPSPLAT_SOURCE_DIR=<psplat's clone>")
endif()

add_subdirectory(${PSPLAT_SOURCE_DIR} psplat)
add_executable(psplat_subdirectory_consumer ${PSPLAT_SOURCE_DIR}/examples/engine_only/main.cpp)
target_link_libraries(psplat_subdirectory_consumer PRIVATE psplat::engine)

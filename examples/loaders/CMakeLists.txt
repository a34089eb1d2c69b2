# A program that reads scenes through the installed package's optional component `loaders`
# (tests/install/check_host_example.sh builds and runs it):
# find_package(psplat COMPONENTS <PSPLAT_COMPONENT>, default loaders), psplat::loaders linked
# alone, a built-in scene loaded through psplat/loaders.h.
cmake_minimum_required(VERSION 3.22)
project(psplat_loaders_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(PSPLAT_COMPONENT loaders CACHE STRING "the component to ask for")
find_package(psplat 0.2 CONFIG REQUIRED COMPONENTS ${PSPLAT_COMPONENT})
add_executable(psplat_loaders_consumer main.cpp)
target_link_libraries(psplat_loaders_consumer PRIVATE psplat::loaders)

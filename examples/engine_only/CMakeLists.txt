# A program that links the installed psplat::engine alone, includes only <psplat/psplat.h> and
# draws one splat on a headless engine, checking its frame: the engine needs Vulkan's headers,
# GLM and Threads, nothing else, and neither it nor this program links libvulkan (both call
# Vulkan through the loader the engine opens). tests/install/check_host_example.sh builds it with
# ZLIB, TinyGLTF and nlohmann_json disabled, checks that it includes none of their headers and
# needs no libvulkan.so, and runs it.
cmake_minimum_required(VERSION 3.22)
project(psplat_engine_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(psplat 0.2 CONFIG REQUIRED)
add_executable(psplat_engine_consumer main.cpp)
target_link_libraries(psplat_engine_consumer PRIVATE psplat::engine)

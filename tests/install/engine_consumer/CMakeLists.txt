# A consumer of the installed psplat::engine alone (check_host_example.sh configures it with
# ZLIB, TinyGLTF and nlohmann_json disabled): it must configure, build without any of their
# headers, and run.
cmake_minimum_required(VERSION 3.22)
project(psplat_engine_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(psplat 0.1 CONFIG REQUIRED)
add_executable(psplat_engine_consumer main.cpp)
target_link_libraries(psplat_engine_consumer PRIVATE psplat::engine)

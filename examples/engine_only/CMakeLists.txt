# A host that links the installed psplat::engine alone and draws one splat, checking its frame:
# the engine needs Vulkan, GLM and Threads, nothing else (tests/install/check_host_example.sh
# builds it with ZLIB, TinyGLTF and nlohmann_json disabled, checks that it includes none of
# their headers, and runs it).
cmake_minimum_required(VERSION 3.22)
project(psplat_engine_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(psplat 0.1 CONFIG REQUIRED)
add_executable(psplat_engine_consumer main.cpp)
target_link_libraries(psplat_engine_consumer PRIVATE psplat::engine)

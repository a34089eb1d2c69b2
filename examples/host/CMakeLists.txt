# A host engine in miniature, built against an installed psplat (docs/embedding.md): its own
# instance and device through libvulkan (Vulkan::Vulkan: the host's link, not psplat's, which
# needs Vulkan's headers alone), psplat given the host's vkGetInstanceProcAddr.
#   cmake --install build --prefix P
#   cmake -S examples/host -B build-host -DCMAKE_PREFIX_PATH=P && cmake --build build-host
#   build-host/psplat_host_example frame.png
cmake_minimum_required(VERSION 3.22)
project(psplat_host_example LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(psplat 0.2 CONFIG REQUIRED)
find_package(PNG REQUIRED)  # the host writes its own image file
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

# The host's own mesh shaders, compiled to SPIR-V headers.
set(generated ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${generated})
foreach(stage vert frag)
  add_custom_command(OUTPUT ${generated}/mesh_${stage}_spv.h
    COMMAND ${GLSLANG_VALIDATOR} -V --quiet --vn mesh_${stage}_spv -o ${generated}/mesh_${stage}_spv.h
            ${CMAKE_CURRENT_SOURCE_DIR}/mesh.${stage}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mesh.${stage} VERBATIM)
endforeach()

find_package(Vulkan REQUIRED)

add_executable(psplat_host_example main.cpp vulkan_host.cpp ${generated}/mesh_vert_spv.h ${generated}/mesh_frag_spv.h)
target_include_directories(psplat_host_example PRIVATE ${generated})
target_link_libraries(psplat_host_example PRIVATE psplat::engine Vulkan::Vulkan PNG::PNG)

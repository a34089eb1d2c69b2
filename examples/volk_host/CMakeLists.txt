# A host that loads Vulkan through volk, owns its VMA allocator and is compiled without
# exceptions, built against an installed psplat (docs/embedding.md, "volk and VMA"):
#   cmake --install build --prefix P
#   cmake -S examples/volk_host -B build-volk -DCMAKE_PREFIX_PATH=P && cmake --build build-volk
#   PSPLAT_VALIDATION=1 build-volk/psplat_volk_host
# Neither the program nor psplat links libvulkan: volk opens it at run time (dlopen), and psplat
# calls Vulkan through volk's vkGetInstanceProcAddr (tests/install/check_host_example.sh checks
# that the executable needs no libvulkan.so).
cmake_minimum_required(VERSION 3.22)
project(psplat_volk_host LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(psplat 0.2 CONFIG REQUIRED)  # also finds Vulkan (Vulkan::Headers)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

# volk: its own CMake package where installed from upstream (volk::volk, the loader compiled),
# else Debian's libvulkan-volk-dev, which ships volk.h and volk.c alone: compiled here.
find_package(volk CONFIG QUIET)
if(TARGET volk::volk)
  set(volk_target volk::volk)
else()
  find_path(VOLK_INCLUDE_DIR volk.h REQUIRED)
  find_file(VOLK_SOURCE volk.c PATHS ${VOLK_INCLUDE_DIR} NO_DEFAULT_PATH REQUIRED)
  add_library(example_volk STATIC ${VOLK_SOURCE})
  target_include_directories(example_volk PUBLIC ${VOLK_INCLUDE_DIR})
  target_compile_definitions(example_volk PUBLIC VK_NO_PROTOTYPES)
  target_link_libraries(example_volk PUBLIC Vulkan::Headers PRIVATE ${CMAKE_DL_LIBS})
  set(volk_target example_volk)
endif()

# The mesh shaders are examples/host's.
set(generated ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${generated})
foreach(stage vert frag)
  add_custom_command(OUTPUT ${generated}/mesh_${stage}_spv.h
    COMMAND ${GLSLANG_VALIDATOR} -V --quiet --vn mesh_${stage}_spv -o ${generated}/mesh_${stage}_spv.h
            ${CMAKE_CURRENT_SOURCE_DIR}/../host/mesh.${stage}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/../host/mesh.${stage} VERBATIM)
endforeach()

add_executable(psplat_volk_host main.cpp gpu.cpp vma.cpp ${generated}/mesh_vert_spv.h ${generated}/mesh_frag_spv.h)
target_include_directories(psplat_volk_host PRIVATE ${generated})
target_compile_options(psplat_volk_host PRIVATE -fno-exceptions)
# VMA's implementation is third-party code: its warnings are not the example's.
set_source_files_properties(vma.cpp PROPERTIES COMPILE_OPTIONS "-w")
target_link_libraries(psplat_volk_host PRIVATE psplat::engine ${volk_target})

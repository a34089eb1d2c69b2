# Every shader is compiled to SPIR-V by glslangValidator into the build tree and embedded in the
# engine as a uint32 array (generated header `<name>_spv.h`, array `psplat_<name>_spv`).
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

set(PSPLAT_SHADER_HEADERS ${PROJECT_SOURCE_DIR}/core/splat_shared.h ${PROJECT_SOURCE_DIR}/core/splat_math.glsl ${PROJECT_SOURCE_DIR}/core/spherical_harmonics.glsl ${CMAKE_CURRENT_SOURCE_DIR}/splat_common.glsl ${CMAKE_CURRENT_SOURCE_DIR}/splat_vert.glsl ${CMAKE_CURRENT_SOURCE_DIR}/splat_frag.glsl
    ${PROJECT_SOURCE_DIR}/core/compute_shared.h ${PROJECT_SOURCE_DIR}/core/composite.glsl)
set(PSPLAT_SHADER_OUT ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${PSPLAT_SHADER_OUT})

# An optional second argument names the target environment (default vulkan1.3). The compute
# shaders take their workgroup size from specialization constants, which SPIR-V 1.6 expresses as
# LocalSizeId and would need the maintenance4 feature; vulkan1.2 keeps the older WorkgroupSize form.
function(psplat_compile_shader source)
  set(env vulkan1.3)
  if(ARGC GREATER 1)
    set(env ${ARGV1})
  endif()
  get_filename_component(name ${source} NAME)
  string(REPLACE "." "_" var ${name})
  set(out ${PSPLAT_SHADER_OUT}/${var}_spv.h)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${GLSLANG_VALIDATOR} -V --target-env ${env} --quiet
            -I${PROJECT_SOURCE_DIR} --vn psplat_${var}_spv -o ${out} ${CMAKE_CURRENT_SOURCE_DIR}/${source}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${source} ${PSPLAT_SHADER_HEADERS}
    COMMENT "glslangValidator ${name}"
    VERBATIM)
  set(PSPLAT_SPV_HEADERS ${PSPLAT_SPV_HEADERS} ${out} PARENT_SCOPE)
endfunction()

psplat_compile_shader(splat.vert)
psplat_compile_shader(splat.frag)
psplat_compile_shader(splat_layers.vert)
psplat_compile_shader(splat_layers.frag)
psplat_compile_shader(layer_depth.frag)
psplat_compile_shader(fill.vert)
psplat_compile_shader(fill.frag)
psplat_compile_shader(splat_tiles.comp vulkan1.2)

add_custom_target(psplat_shaders_spv DEPENDS ${PSPLAT_SPV_HEADERS})
add_library(psplat_shaders INTERFACE)
add_dependencies(psplat_shaders psplat_shaders_spv)
target_include_directories(psplat_shaders INTERFACE ${PSPLAT_SHADER_OUT})

# The ground truth every error is measured against: the splats' continuous image integrated
# over each pixel, in float64, with the kernels' line integrals in closed form. No Vulkan, no
# footprint table, no float32 (docs/reference.md).
add_library(psplat_reference STATIC
  ground_truth.cpp
  line_integral.cpp
)
target_include_directories(psplat_reference PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(psplat_reference PUBLIC psplat_core Threads::Threads)
# Its float64 instance of core/splat_math.glsl rounds as the float32 one is written: no FMA.
psplat_exact_float(psplat_reference)

# The paper's splat hardware, simulated bit for bit, and its float64 reference. No Vulkan.
find_package(OpenEXR REQUIRED)

add_library(psplat_hwmodel STATIC
  number_format.cpp
  exact_sum.cpp
  blend_unit.cpp
  draw_list.cpp
  splat_stages.cpp
  splat_unit.cpp
  simulation_setup.cpp
  model_pass.cpp
  reference_pass.cpp
  format_reuse.cpp
  error_metrics.cpp
  advisor.cpp
  stage_advisor.cpp
  compute_model.cpp
  stage_knobs.cpp
  stage_model.cpp
  early_termination.cpp
  work_counters.cpp
)
target_include_directories(psplat_hwmodel PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(psplat_hwmodel PUBLIC psplat_core Threads::Threads PRIVATE OpenEXR::OpenEXR)
# The splat and blend units model float32 GPU arithmetic operation by operation: no FMA.
psplat_exact_float(psplat_hwmodel)


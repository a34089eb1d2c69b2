# Benchmarks, measuring tools and the side-by-side comparison with VTK (vtk_compare.sh);
# docs/performance.md gives their output. The Google Benchmark programs are built when Debian's
# libbenchmark-dev is installed.
find_package(benchmark QUIET)

# Load + classify timings of the data sets (reads ../shared/data beside the clone, where it is).
get_filename_component(PSPLAT_SHARED_DIR_FOR_TIMING "${PROJECT_SOURCE_DIR}/../shared" ABSOLUTE)
add_executable(psplat_loader_timing loader_timing.cpp)
target_link_libraries(psplat_loader_timing PRIVATE psplat_loaders)
target_compile_definitions(psplat_loader_timing PRIVATE PSPLAT_SHARED_DIR="${PSPLAT_SHARED_DIR_FOR_TIMING}"
  PSPLAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(benchmark_FOUND)
  # Throughput of the hardware model and the reference.
  add_executable(psplat_hw_bench hw_bench.cpp)
  target_link_libraries(psplat_hw_bench PRIVATE psplat_hwmodel psplat_loaders benchmark::benchmark)
  psplat_exact_float(psplat_hw_bench)
  # What each stage knob costs the model.
  add_executable(psplat_stage_knobs_bench stage_knobs_bench.cpp)
  target_link_libraries(psplat_stage_knobs_bench PRIVATE psplat_hwmodel psplat_loaders benchmark::benchmark)
  psplat_exact_float(psplat_stage_knobs_bench)
  # What early termination and merging cost the model.
  add_executable(psplat_et_bench et_bench.cpp)
  target_link_libraries(psplat_et_bench PRIVATE psplat_hwmodel psplat_loaders benchmark::benchmark)
  psplat_exact_float(psplat_et_bench)
endif()

if(benchmark_FOUND AND TARGET psplat_app)
  # The CPU prepare of a frame: cull, project, sort, and the draw-order cache.
  add_executable(psplat_prepare_bench prepare_bench.cpp)
  target_link_libraries(psplat_prepare_bench PRIVATE psplat_core psplat_app benchmark::benchmark)
  psplat_exact_float(psplat_prepare_bench)
  target_compile_definitions(psplat_prepare_bench PRIVATE PSPLAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

if(TARGET psplat_app)
  # Upload once: a frame's CPU cost and bytes for a static and a moving view (upload_once_compare.sh).
  add_executable(psplat_upload_once upload_once.cpp)
  target_link_libraries(psplat_upload_once PRIVATE psplat_app)
endif()

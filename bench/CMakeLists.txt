# Benchmarks and the side-by-side comparison with VTK (vtk_compare.py); docs/performance.md
# gives their output. Built when Google Benchmark (Debian libbenchmark-dev) is installed.
find_package(benchmark QUIET)
if(benchmark_FOUND AND TARGET psplat_app)
  # The CPU prepare of a frame: cull, project, sort, and the draw-order cache.
  add_executable(psplat_prepare_bench prepare_bench.cpp)
  target_link_libraries(psplat_prepare_bench PRIVATE psplat_core psplat_app benchmark::benchmark)
  target_compile_definitions(psplat_prepare_bench PRIVATE PSPLAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# The application on top of the engine (not installed): headless targets and one-call
# rendering, image files, the bench, the fly-through, the trade-off and its plot, the psplat
# program (app/cli/) and the interactive viewer (app/viewer/).
find_package(PNG REQUIRED)
find_package(OpenEXR REQUIRED)
# Debian 12: libcli11-dev (2.1), header-only, config in /usr/share/cmake/CLI11.
find_package(CLI11 CONFIG REQUIRED)

add_library(psplat_app STATIC
  headless.cpp
  render.cpp
  image_io.cpp
  image_read.cpp
  compare.cpp
  bench.cpp
  flythrough.cpp
  frame_sequence.cpp
)
target_include_directories(psplat_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(psplat_app
  PUBLIC psplat_engine psplat_loaders Vulkan::Vulkan
  PRIVATE psplat_shaders PNG::PNG OpenEXR::OpenEXR)
psplat_exact_float(psplat_app)

# The trade-off measurement (psplat tradeoff): the engine, the hardware model and the ground
# truth side by side, and its plot, drawn with cairo (text needs a font fontconfig finds).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
add_library(psplat_tradeoff STATIC tradeoff.cpp tradeoff_tables.cpp popping.cpp plot.cpp counters_output.cpp)
target_include_directories(psplat_tradeoff PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(psplat_tradeoff PUBLIC psplat_app psplat_hwmodel psplat_reference PRIVATE PkgConfig::CAIRO)
psplat_exact_float(psplat_tradeoff)

add_executable(psplat
  cli/main.cpp
  cli/command_line.cpp
  cli/scene_flags.cpp
  cli/engine_flags.cpp
  cli/render_command.cpp
  cli/bench_command.cpp
  cli/hw_command.cpp
  cli/hw_advise_stages.cpp
  cli/hw_stages.cpp
  cli/et_flags.cpp
  cli/hw_counters.cpp
  cli/flythrough_command.cpp
  cli/tradeoff_command.cpp
  cli/compare_command.cpp
)
target_link_libraries(psplat PRIVATE psplat_app psplat_hwmodel psplat_tradeoff CLI11::CLI11)
psplat_exact_float(psplat)
# build/psplat in psplat's own binary folder, also inside a parent project.
set_target_properties(psplat PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The interactive viewer (psplat view), built into the program.
add_subdirectory(viewer)
target_sources(psplat PRIVATE cli/view_command.cpp)
target_link_libraries(psplat PRIVATE psplat_viewer)

# psplat_mpi, the distributed renderer on MPI and IceT (-DPSPLAT_MPI=ON, docs/distributed.md): a
# program of its own, so that psplat and the engine never link MPI. It shares the psplat
# program's option parsing (app/cli/), compiled into it again.
if(PSPLAT_MPI)
  add_executable(psplat_mpi
    mpi/main.cpp
    mpi/render_distributed.cpp
    mpi/composite.cpp
    cli/command_line.cpp
    cli/scene_flags.cpp
    cli/engine_flags.cpp
  )
  target_link_libraries(psplat_mpi PRIVATE psplat_app psplat::icet MPI::MPI_CXX CLI11::CLI11 nlohmann_json::nlohmann_json)
  psplat_exact_float(psplat_mpi)
  set_target_properties(psplat_mpi PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endif()

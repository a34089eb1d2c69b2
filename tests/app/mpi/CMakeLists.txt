# psplat_mpi under mpirun (docs/distributed.md): 1, 2 and 3 ranks on lavapipe with the validation
# layer on, against psplat's single-process image. Registered only with -DPSPLAT_MPI=ON, under
# the label `mpi` (ctest -L mpi; .ci/run runs them in a build of their own).
psplat_add_test(test_mpi SOURCES mpi_render_test.cpp LIBS psplat_app nlohmann_json::nlohmann_json LABELS "mpi")
add_dependencies(test_mpi psplat psplat_mpi)
target_compile_definitions(test_mpi PRIVATE PSPLAT_MPIEXEC="${PSPLAT_MPIEXEC}")

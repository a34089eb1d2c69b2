# One libFuzzer target per loader (needs clang): configure with
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DPSPLAT_FUZZ=ON -DPSPLAT_SANITIZE=ON -DPSPLAT_BUILD_ENGINE=OFF
# and run each for a fixed count as tests/fuzz/README.md shows.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "PSPLAT_FUZZ needs clang (libFuzzer); configure with CXX=clang++")
endif()
# Coverage feedback from the loaders themselves.
target_compile_options(psplat_loaders PRIVATE -fsanitize=fuzzer-no-link)

foreach(format nrrd nifti inv3 npz ply spz splat gltf)
  add_executable(psplat_fuzz_${format} fuzz_${format}.cpp)
  target_link_libraries(psplat_fuzz_${format} PRIVATE psplat_loaders)
  target_compile_options(psplat_fuzz_${format} PRIVATE -fsanitize=fuzzer)
  target_link_options(psplat_fuzz_${format} PRIVATE -fsanitize=fuzzer)
endforeach()

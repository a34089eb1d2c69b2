# Loader tests: small files written by the tests, the Debian packages' data (skipped when not
# installed) and the shared data sets (skipped when ../shared/data is absent). CI runs them
# under AddressSanitizer: ctest -L loaders.
find_package(ZLIB REQUIRED)
find_package(zstd REQUIRED)
psplat_add_test(psplat_loaders_test
  SOURCES nrrd_test.cpp nifti_test.cpp inv3_test.cpp npz_test.cpp ply_test.cpp gltf_test.cpp gltf_conformance_test.cpp classification_test.cpp
    sources_test.cpp scene_file_test.cpp robust_extent_test.cpp splat_formats_test.cpp
  LIBS psplat_loaders psplat_reference ZLIB::ZLIB zstd::libzstd_shared
  LABELS loaders)

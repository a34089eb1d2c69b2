# The scene model: ellipsoidal shapes from covariances, scales and rotations. Run under the
# sanitizers with the loaders (ctest -L loaders), whose shapes it builds.
find_package(ZLIB REQUIRED)
psplat_add_test(test_model SOURCES ellipsoid_test.cpp LIBS psplat_model ZLIB::ZLIB LABELS "fast;loaders")

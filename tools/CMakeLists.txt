# Small measuring programs for the docs, not part of the psplat program.
find_package(PNG REQUIRED)

# The footprint mappings' error over angle and distance (docs/kernels.md).
add_executable(psplat_footprint_error footprint_error.cpp)
target_link_libraries(psplat_footprint_error PRIVATE psplat_app)
psplat_exact_float(psplat_footprint_error)

# A region of a PNG, enlarged: for figures (docs/make_figures.sh).
add_executable(psplat_png_crop png_crop.cpp)
target_link_libraries(psplat_png_crop PRIVATE psplat_core PNG::PNG)

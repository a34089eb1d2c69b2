# The scene model, scene files, generators and data loaders. No Vulkan.
find_package(ZLIB REQUIRED)
find_package(TinyGLTF REQUIRED)
add_library(psplat_scenes STATIC
  scene.cpp
  ellipsoid.cpp
  json_fields.cpp
  scene_loader.cpp
  robust_extent.cpp
  generators.cpp
  sources.cpp
  loaders/raw_data.cpp
  loaders/nrrd.cpp
  loaders/nifti.cpp
  loaders/inv3.cpp
  loaders/npz.cpp
  loaders/classification.cpp
  loaders/terrain.cpp
  loaders/ply.cpp
  loaders/mesh_sampling.cpp
  loaders/gltf.cpp
)
target_include_directories(psplat_scenes PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(psplat_scenes PUBLIC glm::glm nlohmann_json::nlohmann_json PRIVATE ZLIB::ZLIB TinyGLTF::TinyGLTF)

# Load + classify timings for docs/performance.md: a measuring tool, not a test.
get_filename_component(PSPLAT_SHARED_DIR_FOR_TIMING "${PROJECT_SOURCE_DIR}/../shared" ABSOLUTE)
add_executable(psplat_loader_timing bench/loader_timing.cpp)
target_link_libraries(psplat_loader_timing PRIVATE psplat_scenes)
target_compile_definitions(psplat_loader_timing PRIVATE PSPLAT_SHARED_DIR="${PSPLAT_SHARED_DIR_FOR_TIMING}"
  PSPLAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Scene files, generators and data loaders (psplat::loaders once installed, an optional
# component: find_package(psplat COMPONENTS loaders)). No Vulkan.
find_package(ZLIB REQUIRED)
find_package(TinyGLTF REQUIRED)
# SPZ version 4 streams are zstd (Debian: libzstd-dev, which ships a CMake package).
find_package(zstd REQUIRED)
add_library(psplat_loaders STATIC
  json_fields.cpp
  scene_loader.cpp
  robust_extent.cpp
  generators.cpp
  sources.cpp
  loaders/raw_data.cpp
  loaders/nrrd.cpp
  loaders/nifti.cpp
  loaders/tar.cpp
  loaders/plist.cpp
  loaders/inv3.cpp
  loaders/zip.cpp
  loaders/npz.cpp
  loaders/classification.cpp
  loaders/terrain.cpp
  loaders/ply.cpp
  loaders/gaussian_records.cpp
  loaders/sh_rotation.cpp
  loaders/spz.cpp
  loaders/splat_file.cpp
  loaders/mesh_sampling.cpp
  loaders/gltf.cpp
  loaders/gltf_accessor.cpp
  loaders/gltf_files.cpp
)
target_include_directories(psplat_loaders PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
# nlohmann_json is in the build tree's interface only: psplat's own code includes the internal
# headers here (scene_loader.h takes a json), an installed host only psplat/loaders.h.
target_link_libraries(psplat_loaders
  PUBLIC psplat_model glm::glm $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>
  PRIVATE ZLIB::ZLIB TinyGLTF::TinyGLTF zstd::libzstd_shared)
# The public facade, psplat/loaders.h: no exceptions, a psplat::Result (from psplat/psplat.h,
# whose Status names a VkResult: Vulkan's headers, not its loader). Built where the engine is;
# the Vulkan-free build (PSPLAT_BUILD_ENGINE=OFF) has the internal headers alone.
if(PSPLAT_BUILD_ENGINE)
  target_sources(psplat_loaders PRIVATE loaders_api.cpp)
  target_link_libraries(psplat_loaders PUBLIC Vulkan::Headers)
endif()
set_target_properties(psplat_loaders PROPERTIES EXPORT_NAME loaders)
add_library(psplat::loaders ALIAS psplat_loaders)

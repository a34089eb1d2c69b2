// glTF 2.0 (.gltf, .glb) through tinygltf: POINTS primitives (POSITION, COLOR_0) become splats;
// primitives with the ratified KHR_gaussian_splatting attributes become gaussian splats with
// ellipsoids in scene.shapes (SCALE linear, ROTATION x y z w, identity when absent, OPACITY
// linear, colour from SH_DEGREE_0_COEF_0 or COLOR_0): the support node-matrix * R * diag(3 SCALE);
// a record whose support is singular (a zero quaternion or scale) is skipped, and one warning per
// primitive counts them (all skipped: an Error); triangle primitives become surface splats
// (scenes/loaders/mesh_sampling.h). Node transforms apply. Accessors are read as the
// specification defines them (scenes/loaders/gltf_accessor.h); buffers and images are settled
// before tinygltf reads the file (scenes/loaders/gltf_files.h): docs/loaders.md lists each case.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "scenes/loaders/classification.h"
#include <psplat/scene.h>

namespace psplat {

struct GltfParams {
  std::size_t surfaceSamples = 200000;  // splats spread over all triangle meshes together
  std::uint64_t seed = 1;
  Shading shading;                      // for surface splats
};

// `baseDir` resolves external buffers and images. A buffer that cannot be read is an Error naming
// its URI; an image that cannot be read or decoded is a warning, and the base colour is used.
void parseGltf(const std::uint8_t* data, std::size_t size, const std::string& origin, const std::string& baseDir,
               const GltfParams& params, Scene& scene);

void loadGltf(const std::string& path, const GltfParams& params, Scene& scene);

}  // namespace psplat

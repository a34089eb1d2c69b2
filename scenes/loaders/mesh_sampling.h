// Triangle meshes to surface splats: samples placed at random on the surface with probability
// proportional to area (so the splat density is uniform), each coloured by the base colour, the
// vertex colours and the base-colour texture at its texture coordinate, then diffusely shaded.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "scenes/loaders/classification.h"
#include <psplat/scene.h>

namespace psplat {

// An 8-bit image, rows top to bottom, sampled bilinearly with repeat wrapping (glTF's default).
struct TextureImage {
  int width = 0, height = 0, components = 4;
  const std::vector<unsigned char>* pixels = nullptr;
  glm::vec4 sample(glm::vec2 uv) const;
};

struct SurfaceMesh {
  std::vector<glm::dvec3> positions;  // world space
  std::vector<glm::vec3> normals;     // world space, per vertex; empty: the face normal
  std::vector<glm::vec2> uvs;         // empty: no texture lookup
  std::vector<glm::vec4> colors;      // empty: white
  std::vector<std::uint32_t> indices; // three per triangle, each < positions.size()
  glm::vec4 baseColor{1.0f};
  TextureImage texture;               // pixels == nullptr: none
};

// Append `samples` surface splats (deterministic for a given seed). Sets scene.spacing to
// sqrt(area / samples), the spacing of a square grid with the same density, and the kernel
// radius to two spacings. A mesh set with no area adds a warning and no splats. Adds no shapes:
// a caller whose scene has shapes gives the new splats spheres (completeShapes, parseGltf does).
void sampleSurface(const std::vector<SurfaceMesh>& meshes, std::size_t samples, std::uint64_t seed,
                   const Shading& shading, const std::string& origin, Scene& scene);

}  // namespace psplat

// Keeping a scene's view-dependent colour (Scene::shDegree, Scene::sh) one set of coefficients
// per splat while loaders and generators add splats: the coefficients' layout and the padding
// of splats that carry none (zeros: their colour is Splat::color from every side).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <psplat/scene.h>

namespace psplat {

// The most degree psplat draws.
constexpr std::uint32_t kMaxShDegree = 3;

// Floats a splat holds at `degree`: 3 ((degree + 1)^2 - 1).
inline std::size_t shFloatsPerSplat(std::uint32_t degree) {
  return 3 * (std::size_t(degree + 1) * (degree + 1) - 1);
}

// Give the splats from `first` on (scene.splats[first..]) the coefficients `coefficients` of
// `degree` (shFloatsPerSplat(degree) each, the splats in order). The scene's degree becomes the
// larger of its own and `degree`: coefficients it lacks are zeros, and splats before `first`
// without any get zeros.
void setSh(Scene& scene, std::size_t first, std::uint32_t degree, const std::vector<float>& coefficients);

// Zeros for every splat that has no coefficients yet (splats appended after the last setSh), so
// that Scene::sh holds one set per splat; nothing when the scene has no view-dependent colour.
void completeSh(Scene& scene);

}  // namespace psplat

#include "model/view_colour.h"

#include <algorithm>

namespace psplat {

namespace {

// The scene's coefficients laid out for `degree` >= its own, for its first `splats` splats.
std::vector<float> widened(const Scene& scene, std::size_t splats, std::uint32_t degree) {
  const std::size_t from = shFloatsPerSplat(scene.shDegree), to = shFloatsPerSplat(degree);
  std::vector<float> out(splats * to, 0.0f);
  const std::size_t have = from == 0 ? 0 : std::min(splats, scene.sh.size() / from);
  for (std::size_t i = 0; i < have; ++i)
    std::copy_n(scene.sh.begin() + std::ptrdiff_t(i * from), from, out.begin() + std::ptrdiff_t(i * to));
  return out;
}

}  // namespace

void setSh(Scene& scene, std::size_t first, std::uint32_t degree, const std::vector<float>& coefficients) {
  const std::uint32_t target = std::max(scene.shDegree, degree);
  std::vector<float> sh = widened(scene, first, target);
  const std::size_t given = shFloatsPerSplat(degree), to = shFloatsPerSplat(target);
  const std::size_t count = given == 0 ? 0 : coefficients.size() / given;
  sh.resize((first + count) * to, 0.0f);
  for (std::size_t i = 0; i < count; ++i)
    std::copy_n(coefficients.begin() + std::ptrdiff_t(i * given), given,
                sh.begin() + std::ptrdiff_t((first + i) * to));
  scene.shDegree = target;
  scene.sh = std::move(sh);
}

void completeSh(Scene& scene) {
  if (scene.shDegree == 0) return;
  scene.sh.resize(scene.splats.size() * shFloatsPerSplat(scene.shDegree), 0.0f);
}

}  // namespace psplat

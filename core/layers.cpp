#include "core/layers.h"

#include "core/primitive.h"
#include "model/error.h"

namespace psplat {

double layerDepth(const View& view, const glm::dvec3& position) { return glm::dot(position - view.eye, view.forward); }

glm::dvec3 layerNormal(const Scene& scene, std::size_t index, const glm::dvec3& eye) {
  const Splat& s = scene.splats[index];
  glm::dvec3 n(s.normal);
  if (n == glm::dvec3(0.0) && !scene.shapes.empty()) {
    const SplatShape& shape = scene.shapes[index];
    int shortest = 0;
    for (int a = 1; a < 3; ++a)
      if (shape.radii[a] < shape.radii[shortest]) shortest = a;
    n = glm::dvec3(shape.axes[shortest]);
  }
  const double length = glm::length(n);
  if (!(length > 0.0)) return glm::dvec3(0.0);
  n /= length;
  return glm::dot(n, eye - s.position) < 0.0 ? -n : n;
}

}  // namespace psplat

#include "core/layers.h"

#include <sstream>

#include "core/primitive.h"
#include "model/error.h"

namespace psplat {

LayerSet parseLayers(const std::string& list, const std::string& what) {
  LayerSet set;
  std::stringstream in(list);
  std::string name;
  bool any = false;
  while (std::getline(in, name, ',')) {
    bool* flag = name == "depth" ? &set.depth : name == "normal" ? &set.normal : name == "id" ? &set.id : nullptr;
    if (!flag)
      throw Error(what + " names the layer \"" + name + "\" in \"" + list +
                  "\"; the layers are depth, normal and id, separated by commas");
    if (*flag) throw Error(what + " names the layer \"" + name + "\" twice in \"" + list + "\"");
    *flag = any = true;
  }
  if (!any || (!list.empty() && list.back() == ','))
    throw Error(what + " is \"" + list + "\"; give one or more of depth, normal and id, separated by commas");
  return set;
}

std::string toString(const LayerSet& layers) {
  std::string s;
  for (auto [on, name] : {std::pair{layers.depth, "depth"}, {layers.normal, "normal"}, {layers.id, "id"}})
    if (on) s += (s.empty() ? "" : ",") + std::string(name);
  return s;
}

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

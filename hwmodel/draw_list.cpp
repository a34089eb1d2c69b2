#include "hwmodel/draw_list.h"

namespace psplat::hw {

PrimitiveSettings sceneSettings(const Scene& scene) { return {scene.aa, scene.footprint, scene.kernel.type}; }

DrawList prepareDrawList(const Scene& scene, bool showK, double maxPointSize) {
  DrawOrder order = prepareDrawOrder(scene, sceneSettings(scene), scene.composite, showK, maxPointSize);
  DrawList list;
  list.frame = order.frame;
  list.composite = scene.composite;
  list.splatsInput = scene.splats.size();
  list.items.reserve(order.entries.size());
  for (const DrawOrderEntry& entry : order.entries) {
    const Splat& s = scene.splats[entry.index];
    DrawItem item;
    item.index = entry.index;
    item.path = entry.path;
    item.projected = projectSplat(list.frame, scene, entry.index);
    item.color = glm::dvec3(s.color);
    item.alpha = s.alpha;
    if (entry.atK) {
      // The paper's black line at k; white in X-ray mode, where black would add nothing.
      item.color = glm::dvec3(scene.composite == Composite::Over ? 0.0 : 1.0);
      item.alpha = 1.0;
    }
    item.splatF = gpuSplat(scene, entry.index, list.frame.view);
    item.splatF.colorAlpha = glm::vec4(glm::vec3(item.color), float(item.alpha));
    if (list.frame.ellipsoids) item.shapeF = gpuShape(scene, entry.index);
    list.items.push_back(item);
  }
  return list;
}

}  // namespace psplat::hw

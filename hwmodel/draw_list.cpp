#include "hwmodel/draw_list.h"

#include "core/parallel.h"

namespace psplat::hw {

PrimitiveSettings sceneSettings(const Scene& scene) { return {scene.aa, scene.footprint, scene.kernel.type}; }

DrawList prepareDrawList(const Scene& scene, bool showK, double maxPointSize) {
  DrawOrder order = prepareDrawOrder(scene, sceneSettings(scene), scene.composite, showK, maxPointSize);
  DrawList list;
  list.frame = order.frame;
  list.composite = scene.composite;
  list.splatsInput = scene.splats.size();
  // Each item depends on its entry alone: filled in contiguous chunks, one per thread.
  list.items.resize(order.entries.size());
  const std::size_t n = list.items.size();
  constexpr std::size_t kItemsPerThread = 50000;  // below this a thread costs more than it saves
  const unsigned threads = partsFor(n, kItemsPerThread);
  parallelFor(threads, [&](unsigned t) {
    const auto [begin, end] = partOf(n, t, threads);
    for (std::size_t i = begin; i < end; ++i) {
      const DrawOrderEntry& entry = order.entries[i];
      const Splat& s = scene.splats[entry.index];
      DrawItem& item = list.items[i];
      item.index = entry.index;
      item.path = entry.path;
      item.projected = projectSplat(list.frame, scene, entry.index);
      item.color = glm::dvec3(s.color);
      item.alpha = s.alpha;
      if (entry.atK) {
        // The paper's black line at k; white in X-ray mode, where black would add nothing.
        item.color = glm::dvec3(scene.composite != Composite::Xray ? 0.0 : 1.0);
        item.alpha = 1.0;
      }
      item.splatF = gpuSplat(scene, entry.index, list.frame.view);
      item.splatF.colorAlpha = glm::vec4(glm::vec3(item.color), float(item.alpha));
      if (list.frame.ellipsoids) item.shapeF = gpuShape(scene, entry.index);
    }
  });
  return list;
}

}  // namespace psplat::hw

#include "hwmodel/draw_list.h"

#include <algorithm>
#include <thread>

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
  auto fill = [&](std::size_t begin, std::size_t end) {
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
  };
  const std::size_t n = list.items.size();
  constexpr std::size_t kItemsPerThread = 50000;  // below this a thread costs more than it saves
  const std::size_t threads =
      std::clamp<std::size_t>(n / kItemsPerThread, 1, std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::thread> workers;
  for (std::size_t t = 1; t < threads; ++t) workers.emplace_back(fill, n * t / threads, n * (t + 1) / threads);
  fill(0, n / threads);
  for (auto& w : workers) w.join();
  return list;
}

}  // namespace psplat::hw

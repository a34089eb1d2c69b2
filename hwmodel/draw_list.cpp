#include "hwmodel/draw_list.h"

#include "core/parallel.h"

namespace psplat::hw {

PrimitiveSettings sceneSettings(const Scene& scene) {
  PrimitiveSettings settings{scene.aa, scene.footprint, scene.kernel.type};
  settings.shDegree = scene.maxShDegree;
  return settings;
}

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
      // The colour seen from the eye: in double for the reference, in float32 as the vertex stage
      // computes it for the model (the same as Splat::color without view-dependent colour).
      const std::uint32_t degree = list.frame.shDegree;
      item.color = viewColour64(scene, entry.index, list.frame.view.eye, degree);
      item.alpha = s.alpha;
      item.splatF = gpuSplat(scene, entry.index, list.frame.view);
      glm::vec3 colourF = viewColour32(scene, entry.index, glm::vec3(item.splatF.relPosition), degree);
      if (entry.atK) {
        // The paper's black line at k; white in X-ray mode, where black would add nothing.
        item.color = glm::dvec3(scene.composite != Composite::Xray ? 0.0 : 1.0);
        item.alpha = 1.0;
        colourF = glm::vec3(item.color);
      }
      item.splatF.colorAlpha = glm::vec4(colourF, float(item.alpha));
      if (list.frame.ellipsoids) item.shapeF = gpuShape(scene, entry.index);
    }
  });
  return list;
}

}  // namespace psplat::hw

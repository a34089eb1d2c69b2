#include "core/draw_order.h"

#include <algorithm>
#include <functional>
#include <thread>

namespace psplat {

DrawOrder prepareDrawOrder(const Scene& scene, const PrimitiveSettings& settings, Composite composite, bool showK,
                           double maxPointSize) {
  DrawOrder order;
  order.frame = makePrimitiveFrame(scene, settings);
  const View& view = order.frame.view;
  // Project in contiguous chunks, one per thread, and join them in chunk order: the result is
  // the same whatever the number of threads.
  auto project = [&](std::size_t begin, std::size_t end, std::vector<DrawOrderEntry>& out) {
    out.reserve(end - begin);
    for (std::size_t i = begin; i < end; ++i) {
      const ProjectedSplat p = projectSplat(order.frame, scene, i);
      if (!p.visible) continue;
      const bool centreOnScreen = p.centerPx.x >= kCentreMargin && p.centerPx.x <= view.width - kCentreMargin &&
                                  p.centerPx.y >= kCentreMargin && p.centerPx.y <= view.height - kCentreMargin;
      const bool fitsPoint = 2.0 * p.coverPx <= maxPointSize;
      // This splat's spacing, in proportion to its k (Eq. 3 per splat).
      const double spacing = scene.spacing * p.k / order.frame.k;
      out.push_back({p.depth, std::uint32_t(i), centreOnScreen && fitsPoint ? DrawPath::Point : DrawPath::Quad,
                     showK && atKDistance(p.depth, p.k, spacing)});
    }
  };
  const std::size_t n = scene.splats.size();
  constexpr std::size_t kSplatsPerThread = 50000;  // below this a thread costs more than it saves
  const std::size_t threads =
      std::clamp<std::size_t>(n / kSplatsPerThread, 1, std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::vector<DrawOrderEntry>> chunks(threads);
  {
    std::vector<std::thread> workers;
    for (std::size_t t = 1; t < threads; ++t)
      workers.emplace_back(project, n * t / threads, n * (t + 1) / threads, std::ref(chunks[t]));
    project(0, n / threads, chunks[0]);
    for (auto& w : workers) w.join();
  }
  auto& entries = order.entries;
  entries = std::move(chunks[0]);
  for (std::size_t t = 1; t < threads; ++t) entries.insert(entries.end(), chunks[t].begin(), chunks[t].end());

  if (composite == Composite::Over) {
    // Back to front by eye depth; equal depths keep input order.
    std::sort(entries.begin(), entries.end(), [](const DrawOrderEntry& a, const DrawOrderEntry& b) {
      return a.depth != b.depth ? a.depth > b.depth : a.index < b.index;
    });
  } else if (composite == Composite::Under) {
    // Front to back: exactly over's order reversed, so that under draws the same image.
    std::sort(entries.begin(), entries.end(), [](const DrawOrderEntry& a, const DrawOrderEntry& b) {
      return a.depth != b.depth ? a.depth < b.depth : a.index > b.index;
    });
  } else {
    // Additive: order does not matter up to rounding; group by path to draw twice at most.
    std::stable_partition(entries.begin(), entries.end(), [](const DrawOrderEntry& a) { return a.path == DrawPath::Point; });
  }
  // The line at k goes on top: last back to front, first front to back.
  if (showK && composite == Composite::Under)
    std::stable_partition(entries.begin(), entries.end(), [](const DrawOrderEntry& a) { return a.atK; });
  else if (showK)
    std::stable_partition(entries.begin(), entries.end(), [](const DrawOrderEntry& a) { return !a.atK; });
  return order;
}

}  // namespace psplat

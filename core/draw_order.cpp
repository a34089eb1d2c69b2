#include "core/draw_order.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <new>

#ifdef __linux__
#include <sys/mman.h>
#endif

#include "core/parallel.h"
#include "core/radix_sort.h"

namespace psplat {

namespace scratch_detail {

namespace {
constexpr std::size_t kHugePage = std::size_t(2) << 20;
}  // namespace

void* allocate(std::size_t bytes, std::size_t& alignment) {
  const bool huge = bytes >= kHugePage;
  const std::size_t size = huge ? (bytes + kHugePage - 1) / kHugePage * kHugePage : bytes;
  if (huge) alignment = kHugePage;
  void* p = ::operator new(size, std::align_val_t(alignment));
#ifdef __linux__
  if (huge) madvise(p, size, MADV_HUGEPAGE);  // a hint: ignored where huge pages are off
#endif
  return p;
}

void release(void* p, std::size_t alignment) { ::operator delete(p, std::align_val_t(alignment)); }

}  // namespace scratch_detail

namespace {

constexpr std::size_t kSplatsPerThread = 50000;  // below this a thread costs more than it saves

// The sort key of a depth: an unsigned integer that orders as the depth does backwards (greater
// depth, smaller key), so that an ascending sort of keys is a back-to-front sort of depths.
// IEEE 754 doubles order as their bit patterns once negative ones have every bit flipped and
// positive ones the sign bit set; -0 becomes +0 first, so the two compare equal as doubles do.
struct BackToFrontKey {
  std::uint64_t operator()(const DrawOrderEntry& e) const { return backToFrontKey(e.depth); }
};

}  // namespace

std::uint64_t backToFrontKey(double depth) {
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(depth + 0.0);
  const std::uint64_t ascending = bits >> 63 ? ~bits : bits | (std::uint64_t(1) << 63);
  return ~ascending;
}

bool classifySplat(const PrimitiveFrame& frame, const Scene& scene, std::size_t i, double maxPointSize, bool showK,
                   DrawOrderEntry& entry) {
  const ProjectedSplat p = projectSplat(frame, scene, i);
  if (!p.visible) return false;
  const View& view = frame.view;
  const bool centreOnScreen = p.centerPx.x >= kCentreMargin && p.centerPx.x <= view.width - kCentreMargin &&
                              p.centerPx.y >= kCentreMargin && p.centerPx.y <= view.height - kCentreMargin;
  const bool fitsPoint = 2.0 * p.coverPx <= maxPointSize;
  // This splat's spacing, in proportion to its k (Eq. 3 per splat).
  const double spacing = scene.spacing * p.k / frame.k;
  entry = {p.depth, std::uint32_t(i), centreOnScreen && fitsPoint ? DrawPath::Point : DrawPath::Quad,
           showK && atKDistance(frame, p.depth, p.k, spacing)};
  return true;
}

void sortBackToFront(std::vector<DrawOrderEntry>& entries, DrawOrderScratch& scratch) {
  radixSortByKey(entries.data(), scratch.reserve(entries.size()), entries.size(), BackToFrontKey{});
}

void sortBackToFront(std::vector<DrawOrderEntry>& entries) {
  DrawOrderScratch scratch;
  sortBackToFront(entries, scratch);
}

void prepareDrawOrder(const Scene& scene, const PrimitiveSettings& settings, Composite composite, bool showK,
                      double maxPointSize, DrawOrder& order, DrawOrderScratch& scratch, const FrameCamera* camera) {
  order.frame = makePrimitiveFrame(scene, settings, camera);
  const PrimitiveFrame& frame = order.frame;
  const std::size_t n = scene.splats.size();
  auto& entries = order.entries;
  entries.resize(n);
  DrawOrderEntry* out = entries.data();

  // Project in contiguous chunks, one per thread, each written where its splats start, and
  // joined in chunk order: the result is the same whatever the number of threads.
  const unsigned threads = partsFor(n, kSplatsPerThread);
  std::vector<std::size_t> visible(threads, 0);
  parallelFor(threads, [&](unsigned t) {
    const auto [begin, end] = partOf(n, t, threads);
    std::size_t count = 0;
    for (std::size_t i = begin; i < end; ++i)
      if (classifySplat(frame, scene, i, maxPointSize, showK, out[begin + count])) ++count;
    visible[t] = count;
  });
  std::size_t total = visible[0];
  for (unsigned t = 1; t < threads; ++t) {
    const DrawOrderEntry* part = out + partOf(n, t, threads).begin;
    std::memmove(static_cast<void*>(out + total), part, visible[t] * sizeof(DrawOrderEntry));
    total += visible[t];
  }
  entries.resize(total);
  if (total == 0) return;
  DrawOrderEntry* work = scratch.reserve(total);

  if (composite == Composite::Over || composite == Composite::Under) {
    // Back to front by eye depth; equal depths keep input order (the radix sort is stable).
    radixSortByKey(entries.data(), work, total, BackToFrontKey{});
    // Under, front to back: exactly over's order reversed, so that under draws the same image.
    if (composite == Composite::Under) std::reverse(entries.begin(), entries.end());
  } else {
    // Additive: order does not matter up to rounding; group by path to draw twice at most.
    std::memcpy(static_cast<void*>(work), entries.data(), total * sizeof(DrawOrderEntry));
    stablePartition(work, entries.data(), total, [](const DrawOrderEntry& a) { return a.path == DrawPath::Point; });
  }
  // The line at k goes on top: last back to front, first front to back.
  if (showK) {
    std::memcpy(static_cast<void*>(work), entries.data(), total * sizeof(DrawOrderEntry));
    if (composite == Composite::Under)
      stablePartition(work, entries.data(), total, [](const DrawOrderEntry& a) { return a.atK; });
    else
      stablePartition(work, entries.data(), total, [](const DrawOrderEntry& a) { return !a.atK; });
  }
}

DrawOrder prepareDrawOrder(const Scene& scene, const PrimitiveSettings& settings, Composite composite, bool showK,
                           double maxPointSize) {
  DrawOrder order;
  DrawOrderScratch scratch;
  prepareDrawOrder(scene, settings, composite, showK, maxPointSize, order, scratch);
  return order;
}

}  // namespace psplat

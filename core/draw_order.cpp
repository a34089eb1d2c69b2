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

namespace psplat {

namespace {
constexpr std::size_t kHugePage = std::size_t(2) << 20;
}  // namespace

DrawOrderEntry* DrawOrderScratch::reserve(std::size_t count) {
  if (count > capacity_) {
    release();
    // Raw storage, never initialised: every entry is written before it is read. Large buffers
    // ask for transparent huge pages: a fresh 16 MB buffer otherwise takes 4096 page faults on
    // first touch, which measured a fifth of a 1M-splat prepare on this virtual machine.
    const std::size_t bytes = count * sizeof(DrawOrderEntry);
    const bool huge = bytes >= kHugePage;
    const std::size_t size = huge ? (bytes + kHugePage - 1) / kHugePage * kHugePage : bytes;
    alignment_ = huge ? kHugePage : alignof(DrawOrderEntry);
    void* p = ::operator new(size, std::align_val_t(alignment_));
#ifdef __linux__
    if (huge) madvise(p, size, MADV_HUGEPAGE);  // a hint: ignored where huge pages are off
#endif
    storage_ = static_cast<DrawOrderEntry*>(p);
    capacity_ = count;
  }
  return storage_;
}

void DrawOrderScratch::release() {
  if (storage_) ::operator delete(storage_, std::align_val_t(alignment_));
  storage_ = nullptr;
  capacity_ = 0;
}

DrawOrderScratch::~DrawOrderScratch() { release(); }

DrawOrderScratch& DrawOrderScratch::operator=(DrawOrderScratch&& other) noexcept {
  std::swap(storage_, other.storage_);
  std::swap(capacity_, other.capacity_);
  std::swap(alignment_, other.alignment_);
  return *this;
}

namespace {

constexpr std::size_t kSplatsPerThread = 50000;  // below this a thread costs more than it saves
// 11-bit digits: six passes at most over a 64-bit key, and four for a depth range within a
// factor of about 1.001 (the bench scene); a pass's 2048 buckets stay within the L2 cache.
constexpr int kDigitBits = 11;
constexpr int kDigits = (64 + kDigitBits - 1) / kDigitBits;
constexpr std::size_t kBuckets = std::size_t(1) << kDigitBits;
using Histograms = std::array<std::array<std::uint32_t, kBuckets>, kDigits>;

// The sort key of a depth: an unsigned integer that orders as the depth does backwards (greater
// depth, smaller key), so that an ascending sort of keys is a back-to-front sort of depths.
// IEEE 754 doubles order as their bit patterns once negative ones have every bit flipped and
// positive ones the sign bit set; -0 becomes +0 first, so the two compare equal as doubles do.
std::uint64_t backToFrontKey(double depth) {
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(depth + 0.0);
  const std::uint64_t ascending = bits >> 63 ? ~bits : bits | (std::uint64_t(1) << 63);
  return ~ascending;
}

std::size_t digit(std::uint64_t key, int d) { return (key >> (d * kDigitBits)) & (kBuckets - 1); }

void addToHistograms(const DrawOrderEntry* entries, std::size_t count, Histograms& h) {
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint64_t key = backToFrontKey(entries[i].depth);
    for (int d = 0; d < kDigits; ++d) ++h[d][digit(key, d)];
  }
}

// The digits on which the keys differ: a digit that every key shares would move nothing.
std::vector<int> activeDigits(const Histograms& h, std::size_t count) {
  std::vector<int> active;
  for (int d = 0; d < kDigits; ++d)
    if (*std::max_element(h[d].begin(), h[d].end()) < count) active.push_back(d);
  return active;
}

// One stable counting-sort pass of a least-significant-digit radix sort on digit `d`.
void scatterByDigit(const DrawOrderEntry* from, DrawOrderEntry* to, std::size_t count, const Histograms& h, int d) {
  std::array<std::size_t, kBuckets> offset;
  std::size_t sum = 0;
  for (std::size_t b = 0; b < kBuckets; ++b) {
    offset[b] = sum;
    sum += h[d][b];
  }
  for (std::size_t i = 0; i < count; ++i) to[offset[digit(backToFrontKey(from[i].depth), d)]++] = from[i];
}

// Sort `count` entries at `work` back to front into `out`, equal depths in their order (each
// pass is stable), `work` serving as the other buffer; `h` counts every digit of every key.
void radixSortBackToFront(DrawOrderEntry* work, DrawOrderEntry* out, std::size_t count, const Histograms& h) {
  if (count == 0) return;
  const std::vector<int> digits = activeDigits(h, count);
  // The passes alternate between the buffers: start where an even number of them ends in `out`.
  DrawOrderEntry* from = work;
  DrawOrderEntry* to = out;
  if (digits.size() % 2 == 0) {
    std::memcpy(static_cast<void*>(out), work, count * sizeof(DrawOrderEntry));
    std::swap(from, to);
  }
  for (int d : digits) {
    scatterByDigit(from, to, count, h, d);
    std::swap(from, to);
  }
}

// Stable partition from `in` into `out`: the entries for which `first` holds, then the others.
template <class Predicate>
void stablePartition(const DrawOrderEntry* in, DrawOrderEntry* out, std::size_t count, Predicate first) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < count; ++i)
    if (first(in[i])) out[n++] = in[i];
  for (std::size_t i = 0; i < count; ++i)
    if (!first(in[i])) out[n++] = in[i];
}

}  // namespace

void sortBackToFront(std::vector<DrawOrderEntry>& entries, DrawOrderScratch& scratch) {
  Histograms histograms{};
  addToHistograms(entries.data(), entries.size(), histograms);
  DrawOrderEntry* work = scratch.reserve(entries.size());
  if (!entries.empty()) std::memcpy(static_cast<void*>(work), entries.data(), entries.size() * sizeof(DrawOrderEntry));
  radixSortBackToFront(work, entries.data(), entries.size(), histograms);
}

void sortBackToFront(std::vector<DrawOrderEntry>& entries) {
  DrawOrderScratch scratch;
  sortBackToFront(entries, scratch);
}

void prepareDrawOrder(const Scene& scene, const PrimitiveSettings& settings, Composite composite, bool showK,
                      double maxPointSize, DrawOrder& order, DrawOrderScratch& scratch, const FrameCamera* camera) {
  order.frame = makePrimitiveFrame(scene, settings, camera);
  const PrimitiveFrame& frame = order.frame;
  const View& view = frame.view;
  const std::size_t n = scene.splats.size();
  DrawOrderEntry* work = scratch.reserve(n);

  // Project in contiguous chunks, one per thread, each written where its splats start, and
  // joined in chunk order: the result is the same whatever the number of threads. Each thread
  // also counts its keys' digits for the sort.
  const unsigned threads = partsFor(n, kSplatsPerThread);
  const bool sorting = composite == Composite::Over || composite == Composite::Under;
  std::vector<std::size_t> visible(threads, 0);
  std::vector<Histograms> histograms(sorting ? threads : 0);
  parallelFor(threads, [&](unsigned t) {
    const auto [begin, end] = partOf(n, t, threads);
    DrawOrderEntry* out = work + begin;
    std::size_t count = 0;
    for (std::size_t i = begin; i < end; ++i) {
      const ProjectedSplat p = projectSplat(frame, scene, i);
      if (!p.visible) continue;
      const bool centreOnScreen = p.centerPx.x >= kCentreMargin && p.centerPx.x <= view.width - kCentreMargin &&
                                  p.centerPx.y >= kCentreMargin && p.centerPx.y <= view.height - kCentreMargin;
      const bool fitsPoint = 2.0 * p.coverPx <= maxPointSize;
      // This splat's spacing, in proportion to its k (Eq. 3 per splat).
      const double spacing = scene.spacing * p.k / frame.k;
      out[count++] = {p.depth, std::uint32_t(i), centreOnScreen && fitsPoint ? DrawPath::Point : DrawPath::Quad,
                      showK && atKDistance(p.depth, p.k, spacing)};
    }
    visible[t] = count;
    if (sorting) addToHistograms(out, count, histograms[t]);
  });
  std::size_t total = visible[0];
  for (unsigned t = 1; t < threads; ++t) {
    const DrawOrderEntry* part = work + partOf(n, t, threads).begin;
    std::memmove(static_cast<void*>(work + total), part, visible[t] * sizeof(DrawOrderEntry));
    total += visible[t];
  }
  auto& entries = order.entries;
  entries.resize(total);
  if (total == 0) return;

  if (sorting) {
    // Back to front by eye depth; equal depths keep input order (the radix sort is stable).
    for (unsigned t = 1; t < threads; ++t)
      for (int d = 0; d < kDigits; ++d)
        for (std::size_t b = 0; b < kBuckets; ++b) histograms[0][d][b] += histograms[t][d][b];
    radixSortBackToFront(work, entries.data(), total, histograms.front());
    // Under, front to back: exactly over's order reversed, so that under draws the same image.
    if (composite == Composite::Under) std::reverse(entries.begin(), entries.end());
  } else {
    // Additive: order does not matter up to rounding; group by path to draw twice at most.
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

// A stable radix sort by a 64-bit unsigned key, ascending, on every core, whose cost grows
// linearly with the count: the draw order's back-to-front sort (core/draw_order.cpp) and the
// compute backend's binner (core/tile_bins.cpp) sort with it.
//
// One most-significant-digit pass on the keys' highest 11 varying bits (the bits above them
// every key shares) scatters the entries into 2048 buckets, each thread its own contiguous
// chunk to the places the prefix sums over (bucket, chunk) give it, so that equal keys keep
// their order whatever the number of threads. Each bucket, a 2048th of the entries for keys
// spread over their range, then fits in the cache, where it is sorted on its remaining bits
// least-significant digit first, the buckets shared out among the threads. A least-significant
// digit sort of the whole array instead (what the draw order did before) scatters every pass
// over all of memory: on this project's 2-core development machine it grew 4.3x from 1 M to
// 4 M entries and ran on one core (docs/performance.md, "Linear cost").
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "core/parallel.h"

namespace psplat {
namespace radix_detail {

constexpr int kTopBits = 11;  // the first pass: 2048 buckets, within the L2 cache
constexpr int kDigitBits = 8;  // in the cache: 256 buckets a pass
constexpr std::size_t kInsertionBelow = 48;

inline int bitWidth(std::uint64_t x) { return x ? 64 - std::countl_zero(x) : 0; }

// Stable insertion sort of [first, first + count) by key.
template <class Entry, class KeyOf>
void insertionSort(Entry* first, std::size_t count, const KeyOf& keyOf) {
  for (std::size_t i = 1; i < count; ++i) {
    const Entry e = first[i];
    const std::uint64_t key = keyOf(e);
    std::size_t j = i;
    for (; j > 0 && keyOf(first[j - 1]) > key; --j) first[j] = first[j - 1];
    first[j] = e;
  }
}

// Sort the `count` entries at `from` (which it may overwrite) by the key bits below `bits`
// (every higher bit equal among them), stable, into `to`.
template <class Entry, class KeyOf>
void sortSmall(Entry* from, Entry* to, std::size_t count, int bits, const KeyOf& keyOf) {
  if (count < kInsertionBelow || bits == 0) {
    std::memcpy(static_cast<void*>(to), from, count * sizeof(Entry));
    if (bits > 0) insertionSort(to, count, keyOf);
    return;
  }
  std::uint64_t lo = ~std::uint64_t(0), hi = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint64_t k = keyOf(from[i]);
    lo = std::min(lo, k);
    hi = std::max(hi, k);
  }
  const int varying = bitWidth(lo ^ hi);
  Entry* src = from;
  Entry* dst = to;
  for (int shift = 0; shift < varying; shift += kDigitBits) {
    std::array<std::uint32_t, std::size_t(1) << kDigitBits> offset{};
    for (std::size_t i = 0; i < count; ++i) ++offset[(keyOf(src[i]) >> shift) & ((1u << kDigitBits) - 1)];
    if (*std::max_element(offset.begin(), offset.end()) == count) continue;  // one digit: nothing moves
    std::uint32_t sum = 0;
    for (std::uint32_t& o : offset) sum += std::exchange(o, sum);
    for (std::size_t i = 0; i < count; ++i) dst[offset[(keyOf(src[i]) >> shift) & ((1u << kDigitBits) - 1)]++] = src[i];
    std::swap(src, dst);
  }
  if (src != to) std::memcpy(static_cast<void*>(to), src, count * sizeof(Entry));
}

}  // namespace radix_detail

// Sort the `count` entries at `data` by keyOf(entry), ascending and stable (equal keys keep
// their order), on up to `threads` threads (0: all cores); `scratch` holds `count` entries
// of working storage. The result is in `data`, the same whatever the number of threads.
template <class Entry, class KeyOf>
void radixSortByKey(Entry* data, Entry* scratch, std::size_t count, const KeyOf& keyOf, int threads = 0) {
  using namespace radix_detail;
  if (count < 2) return;
  const unsigned parts = partsFor(count, 65536, threads);
  // The keys' range: the bits above its highest differing one are every key's.
  std::vector<std::uint64_t> lows(parts, ~std::uint64_t(0)), highs(parts, 0);
  parallelFor(parts, [&](unsigned t) {
    const auto [begin, end] = partOf(count, t, parts);
    std::uint64_t lo = lows[t], hi = highs[t];
    for (std::size_t i = begin; i < end; ++i) {
      const std::uint64_t k = keyOf(data[i]);
      lo = std::min(lo, k);
      hi = std::max(hi, k);
    }
    lows[t] = lo;
    highs[t] = hi;
  });
  const int varying =
      bitWidth(*std::min_element(lows.begin(), lows.end()) ^ *std::max_element(highs.begin(), highs.end()));
  if (varying == 0) return;  // every key equal: already in order
  const int shift = std::max(0, varying - kTopBits);
  const std::size_t buckets = std::size_t(1) << (varying - shift);
  auto bucketOf = [&](const Entry& e) { return std::size_t(keyOf(e) >> shift) & (buckets - 1); };

  // The first pass: per chunk, its count in each bucket, then where each chunk's share of each
  // bucket starts.
  std::vector<std::size_t> offsets(buckets * parts, 0);
  parallelFor(parts, [&](unsigned t) {
    const auto [begin, end] = partOf(count, t, parts);
    std::size_t* mine = &offsets[buckets * t];
    for (std::size_t i = begin; i < end; ++i) ++mine[bucketOf(data[i])];
  });
  std::vector<std::size_t> bucketStart(buckets + 1, 0);
  std::size_t sum = 0;
  for (std::size_t b = 0; b < buckets; ++b) {
    bucketStart[b] = sum;
    for (unsigned t = 0; t < parts; ++t) sum += std::exchange(offsets[buckets * t + b], sum);
  }
  bucketStart[buckets] = sum;
  parallelFor(parts, [&](unsigned t) {
    const auto [begin, end] = partOf(count, t, parts);
    std::size_t* next = &offsets[buckets * t];
    for (std::size_t i = begin; i < end; ++i) scratch[next[bucketOf(data[i])]++] = data[i];
  });

  // Each bucket, in the cache: its remaining bits, from `scratch` back into `data`.
  std::vector<std::size_t> filled;
  filled.reserve(buckets);
  for (std::size_t b = 0; b < buckets; ++b)
    if (bucketStart[b + 1] > bucketStart[b]) filled.push_back(b);
  const unsigned workers = partsFor(count, 65536, threads);
  // Contiguous runs of buckets of about equal size per work item, handed out in order.
  const std::size_t perItem = std::max<std::size_t>(count / (std::size_t(workers) * 32), 1);
  std::vector<std::size_t> itemFirst;  // index into `filled`
  for (std::size_t f = 0, size = perItem; f < filled.size(); ++f) {
    if (size >= perItem) {
      itemFirst.push_back(f);
      size = 0;
    }
    size += bucketStart[filled[f] + 1] - bucketStart[filled[f]];
  }
  itemFirst.push_back(filled.size());
  parallelForEach(itemFirst.size() - 1, workers, [&](std::size_t item, unsigned) {
    for (std::size_t f = itemFirst[item]; f < itemFirst[item + 1]; ++f) {
      const std::size_t first = bucketStart[filled[f]], n = bucketStart[filled[f] + 1] - first;
      sortSmall(scratch + first, data + first, n, shift, keyOf);
    }
  });
}

// Stable partition of `count` entries from `in` into `out`: those for which `first` holds, then
// the others, each in their order (the draw orders' xray and --show-k rules).
template <class Entry, class Predicate>
void stablePartition(const Entry* in, Entry* out, std::size_t count, const Predicate& first) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < count; ++i)
    if (first(in[i])) out[n++] = in[i];
  for (std::size_t i = 0; i < count; ++i)
    if (!first(in[i])) out[n++] = in[i];
}

}  // namespace psplat

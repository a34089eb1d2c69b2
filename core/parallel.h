// Loops whose iterations are independent, run on threads started and joined per call: the one
// place psplat starts threads (the draw order, the compute backend's tile bins, the hardware
// model's draw list and tiles, the float64 reference).
#pragma once

#include <cstddef>
#include <functional>

namespace psplat {

// `requested` when it is positive; otherwise one per hardware thread (at least one).
unsigned threadCount(int requested = 0);

// body(t) for every t in [0, threads), each on a thread of its own (the calling thread runs
// t = 0), all finished before it returns. The first exception a body throws is rethrown then.
void parallelFor(unsigned threads, const std::function<void(unsigned)>& body);

// Part `part` of `count` items cut into `parts` contiguous parts of nearly equal size:
// [count * part / parts, count * (part + 1) / parts).
struct IndexRange {
  std::size_t begin = 0, end = 0;
};
IndexRange partOf(std::size_t count, unsigned part, unsigned parts);

// How many parts `count` items are cut into when each part should have at least `minimum`
// items (below that a thread costs more than it saves): from 1 to threadCount(requested).
unsigned partsFor(std::size_t count, std::size_t minimum, int requested = 0);

// body(item, thread) for every item in [0, count), handed out in increasing order from a shared
// counter to min(threads, count) threads numbered from 0 (per-thread scratch can be indexed by
// it), so that items of uneven cost balance. Once a body throws, no further items are handed
// out, and the first exception is rethrown when every thread has finished. `progress(done)`,
// when given, is called from a worker now and then, one call at a time: at most every half
// second, and when the last item is done.
void parallelForEach(std::size_t count, unsigned threads, const std::function<void(std::size_t, unsigned)>& body,
                     const std::function<void(std::size_t)>& progress = {});

}  // namespace psplat

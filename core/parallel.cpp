#include "core/parallel.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace psplat {

unsigned threadCount(int requested) {
  if (requested > 0) return unsigned(requested);
  return std::max(1u, std::thread::hardware_concurrency());
}

void parallelFor(unsigned threads, const std::function<void(unsigned)>& body) {
  std::exception_ptr failure;
  std::mutex failureMutex;
  auto run = [&](unsigned t) {
    try {
      body(t);
    } catch (...) {
      const std::lock_guard<std::mutex> lock(failureMutex);
      if (!failure) failure = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(threads > 1 ? threads - 1 : 0);
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(run, t);
  run(0);
  for (std::thread& th : pool) th.join();
  if (failure) std::rethrow_exception(failure);
}

IndexRange partOf(std::size_t count, unsigned part, unsigned parts) {
  return {count * part / parts, count * (std::size_t(part) + 1) / parts};
}

unsigned partsFor(std::size_t count, std::size_t minimum, int requested) {
  return unsigned(std::clamp<std::size_t>(count / std::max<std::size_t>(minimum, 1), 1, threadCount(requested)));
}

void parallelForEach(std::size_t count, unsigned threads, const std::function<void(std::size_t, unsigned)>& body,
                     const std::function<void(std::size_t)>& progress) {
  using Clock = std::chrono::steady_clock;
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex progressMutex;
  Clock::time_point lastReport = Clock::now();
  const unsigned workers = unsigned(std::clamp<std::size_t>(count, 1, std::max(threads, 1u)));
  parallelFor(workers, [&](unsigned thread) {
    try {
      for (std::size_t item; (item = next.fetch_add(1)) < count;) {
        body(item, thread);
        const std::size_t finished = ++done;
        if (!progress) continue;
        const std::lock_guard<std::mutex> lock(progressMutex);
        const Clock::time_point now = Clock::now();
        if (now - lastReport > std::chrono::milliseconds(500) || finished == count) {
          lastReport = now;
          progress(finished);
        }
      }
    } catch (...) {
      next = count;  // the other threads take no further items
      throw;
    }
  });
}

}  // namespace psplat

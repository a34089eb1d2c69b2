// The CPU prepare of a frame (cull, project, sort back to front, choose the path), the radix
// sort against std::sort, the draw-order cache's hit and the frame key it is built on. Run:
// build/psplat_prepare_bench (docs/performance.md).
#include <benchmark/benchmark.h>

#include <algorithm>

#include "core/draw_order.h"
#include "core/draw_order_cache.h"
#include "app/bench.h"
#include "scenes/scene_loader.h"

namespace psplat {
namespace {

const PrimitiveSettings kSettings{AAMode::None, FootprintMode::Plane, KernelType::Gaussian};

// psplat bench's scene: N random splats of 4 px across at 512x512, one depth band before k.
const Scene& benchScene(std::size_t count) {
  static std::vector<std::pair<std::size_t, Scene>> scenes;
  for (auto& [n, scene] : scenes)
    if (n == count) return scene;
  scenes.emplace_back(count, makeBenchScene(count, 4.0, {512, 512}, 1));
  return scenes.back().second;
}

const Scene& headCt() {
  static const Scene scene = loadScene(PSPLAT_SOURCE_DIR "/scenes/head_ct.json");
  return scene;
}

void report(benchmark::State& state, std::size_t splats) {
  state.counters["splats_per_s"] = benchmark::Counter(double(splats), benchmark::Counter::kIsIterationInvariantRate);
}

void current(benchmark::State& state) {
  const Scene& scene = benchScene(std::size_t(state.range(0)));
  for (auto _ : state) {
    const DrawOrder order = prepareDrawOrder(scene, kSettings, Composite::Over, false, 255.0);
    benchmark::DoNotOptimize(order.entries.data());
  }
  report(state, scene.splats.size());
}

// The storage kept between frames, as a renderer preparing every frame (a moving camera) does.
void currentReusingStorage(benchmark::State& state) {
  const Scene& scene = benchScene(std::size_t(state.range(0)));
  DrawOrder order;
  DrawOrderScratch scratch;
  for (auto _ : state) {
    prepareDrawOrder(scene, kSettings, Composite::Over, false, 255.0, order, scratch);
    benchmark::DoNotOptimize(order.entries.data());
  }
  report(state, scene.splats.size());
}

// The sort alone, on the bench scene's visible entries in input order (the copy is timed too,
// in both).
std::vector<DrawOrderEntry> unsortedEntries(const Scene& scene) {
  DrawOrder order = prepareDrawOrder(scene, kSettings, Composite::Xray, false, 255.0);
  std::sort(order.entries.begin(), order.entries.end(),
            [](const DrawOrderEntry& a, const DrawOrderEntry& b) { return a.index < b.index; });
  return order.entries;
}

void sortWithStdSort(benchmark::State& state) {
  const std::vector<DrawOrderEntry> input = unsortedEntries(benchScene(std::size_t(state.range(0))));
  std::vector<DrawOrderEntry> entries;
  for (auto _ : state) {
    entries = input;
    std::sort(entries.begin(), entries.end(), [](const DrawOrderEntry& a, const DrawOrderEntry& b) {
      return a.depth != b.depth ? a.depth > b.depth : a.index < b.index;
    });
    benchmark::DoNotOptimize(entries.data());
  }
  report(state, input.size());
}

void sortRadix(benchmark::State& state) {
  const std::vector<DrawOrderEntry> input = unsortedEntries(benchScene(std::size_t(state.range(0))));
  std::vector<DrawOrderEntry> entries;
  DrawOrderScratch scratch;
  for (auto _ : state) {
    entries = input;
    sortBackToFront(entries, scratch);
    benchmark::DoNotOptimize(entries.data());
  }
  report(state, input.size());
}

void headCtCurrent(benchmark::State& state) {
  const Scene& scene = headCt();
  const PrimitiveSettings settings{scene.aa, scene.footprint, scene.kernel.type};
  DrawOrder order;
  DrawOrderScratch scratch;
  for (auto _ : state) {
    prepareDrawOrder(scene, settings, scene.composite, false, 255.0, order, scratch);
    benchmark::DoNotOptimize(order.entries.data());
  }
  report(state, scene.splats.size());
}

// What SplatRenderer::prepare does after the draw order: each entry's GpuSplat, in draw order,
// into host memory here (mapped device memory there). Not part of prepareDrawOrder; measured to
// show what is left of the renderer's prepare.
void gpuSplats(benchmark::State& state) {
  const Scene& scene = benchScene(std::size_t(state.range(0)));
  const DrawOrder order = prepareDrawOrder(scene, kSettings, Composite::Over, false, 255.0);
  std::vector<gpu::GpuSplat> out(order.entries.size());
  for (auto _ : state) {
    for (std::size_t n = 0; n < order.entries.size(); ++n) out[n] = gpuSplat(scene, order.entries[n].index, order.frame.view);
    benchmark::DoNotOptimize(out.data());
  }
  report(state, scene.splats.size());
}

// A static camera: every frame after the first is a hit.
void cacheHit(benchmark::State& state) {
  const Scene& scene = benchScene(std::size_t(state.range(0)));
  DrawOrderCache cache;
  cache.get(scene, kSettings, Composite::Over, false, 255.0);
  for (auto _ : state) {
    const DrawOrder& order = cache.get(scene, kSettings, Composite::Over, false, 255.0);
    if (!cache.lastWasHit()) state.SkipWithError("the cache missed on an unchanged camera");
    benchmark::DoNotOptimize(order.entries.data());
  }
  report(state, scene.splats.size());
}

// The frame key alone (core/draw_order_cache.h), which every prepare of either backend builds
// first, hit or miss: one pass over the splats (and shapes) to hash them.
void frameKey(benchmark::State& state) {
  const Scene& scene = benchScene(std::size_t(state.range(0)));
  for (auto _ : state) {
    const FrameKey key(scene, kSettings, Composite::Over, false, 255.0);
    benchmark::DoNotOptimize(&key);
  }
  report(state, scene.splats.size());
}

void frameKeyHeadCt(benchmark::State& state) {
  const Scene& scene = headCt();
  const PrimitiveSettings settings{scene.aa, scene.footprint, scene.kernel.type};
  for (auto _ : state) {
    const FrameKey key(scene, settings, scene.composite, false, 255.0);
    benchmark::DoNotOptimize(&key);
  }
  report(state, scene.splats.size());
}

// Argument: splats.
BENCHMARK(current)->Arg(100000)->Arg(400000)->Arg(1000000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(currentReusingStorage)->Arg(100000)->Arg(400000)->Arg(1000000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(sortWithStdSort)->Arg(400000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(sortRadix)->Arg(400000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(headCtCurrent)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(gpuSplats)->Arg(400000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(cacheHit)->Arg(400000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(frameKey)->Arg(400000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(frameKeyHeadCt)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace psplat

BENCHMARK_MAIN();

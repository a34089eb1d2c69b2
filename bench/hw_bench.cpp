// Throughput of the hardware model and of the float64 reference on the paper's checkerboard
// (Fig. 7, 256x256): splat-fragments per second per core, single-threaded and over all cores.
// Run: build/psplat_hw_bench (numbers in docs/performance.md).
#include <benchmark/benchmark.h>

#include "core/parallel.h"
#include "hwmodel/splat_unit.h"
#include "scenes/scene_loader.h"

namespace psplat::hw {
namespace {

const DrawList& checkerboard() {
  static const DrawList list = [] {
    const Scene scene = loadScene("checkerboard");
    return prepareDrawList(scene, false, 255.0);
  }();
  return list;
}

void run(benchmark::State& state, const char* format, ArithmeticPolicy policy, bool model, int threads) {
  SplatUnitConfig config;
  const NumberFormat f = parseNumberFormat(format, "bench");
  config.formats = {f, f, f, f};
  config.policy = policy;
  config.model = model;
  config.reference = !model;
  config.threads = int(threadCount(threads));
  std::size_t fragments = 0;
  for (auto _ : state) {
    const SimulationResult r = simulate(checkerboard(), KernelType::Gaussian, BlendOperator::OverPremultiplied, config);
    fragments += model ? r.modelFragments : r.referenceFragments;
    benchmark::DoNotOptimize(r.codes.data());
  }
  state.counters["fragments_per_s_per_core"] =
      benchmark::Counter(double(fragments) / config.threads, benchmark::Counter::kIsRate);
  state.counters["threads"] = config.threads;
}

void modelExactUnorm8(benchmark::State& s) { run(s, "unorm8", ArithmeticPolicy::Exact, true, int(s.range(0))); }
void modelLavapipeUnorm8(benchmark::State& s) { run(s, "unorm8", ArithmeticPolicy::Lavapipe, true, int(s.range(0))); }
void modelLavapipeFp32(benchmark::State& s) { run(s, "fp32", ArithmeticPolicy::Lavapipe, true, int(s.range(0))); }
void modelExactE5m6(benchmark::State& s) { run(s, "e5m6", ArithmeticPolicy::Exact, true, int(s.range(0))); }
void modelRoundEachUnorm12(benchmark::State& s) { run(s, "unorm12", ArithmeticPolicy::RoundEach, true, int(s.range(0))); }
void reference(benchmark::State& s) { run(s, "fp32", ArithmeticPolicy::Exact, false, int(s.range(0))); }

// Argument: threads (0: all hardware threads).
BENCHMARK(modelExactUnorm8)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(modelLavapipeUnorm8)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(modelLavapipeFp32)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(modelExactE5m6)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(modelRoundEachUnorm12)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(reference)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace psplat::hw

BENCHMARK_MAIN();

// What early termination and merging cost the hardware model (hwmodel/early_termination.h) on
// the paper's checkerboard (Fig. 7, 256x256): fragments per second per core, every fragment the
// fragment stage hands on counted (blended or killed), with each knob at its default and not.
// Run: build/psplat_et_bench (numbers in docs/hwmodel.md, "Early termination and merging").
#include <benchmark/benchmark.h>

#include "hwmodel/compute_model.h"
#include "hwmodel/splat_unit.h"
#include "scenes/scene_loader.h"

namespace psplat::hw {
namespace {

const DrawList& checkerboard(Composite composite) {
  static const DrawList over = [] { return prepareDrawList(loadScene("checkerboard"), false, 255.0); }();
  static const DrawList under = [] {
    Scene scene = loadScene("checkerboard");
    scene.composite = Composite::Under;
    return prepareDrawList(scene, false, 255.0);
  }();
  return composite == Composite::Under ? under : over;
}

struct Knobs {
  const char* accum = "unorm8";
  ArithmeticPolicy policy = ArithmeticPolicy::Lavapipe;
  Composite composite = Composite::Over;
  bool compute = false;
  EarlyTermination et;
  Merge merge;
};

void run(benchmark::State& state, const Knobs& k) {
  SplatUnitConfig config;
  const NumberFormat f = parseNumberFormat(k.accum, "bench");
  config.formats = {f, f, f, f};
  config.policy = k.policy;
  config.reference = false;
  config.threads = 1;
  config.earlyTermination = k.et;
  config.merge = k.merge;
  const DrawList& list = checkerboard(k.composite);
  std::size_t fragments = 0;
  for (auto _ : state) {
    const SimulationResult r = k.compute ? simulateCompute(list, KernelType::Gaussian, f, config)
                                         : simulate(list, KernelType::Gaussian, blendOperatorFor(k.composite), config);
    fragments += r.et.fragmentsBlended + r.et.fragmentsKilledEt;
    benchmark::DoNotOptimize(r.codes.data());
  }
  state.counters["fragments_per_s_per_core"] = benchmark::Counter(double(fragments), benchmark::Counter::kIsRate);
}

EarlyTermination et(double threshold, EtGranularity g = EtGranularity::Pixel, int latency = 0,
                    NumberFormat format = binary32Format()) {
  EarlyTermination e;
  e.threshold = threshold;
  e.granularity = g;
  e.latency = latency;
  e.format = format;
  return e;
}

const Knobs kOver{}, kUnder{"fp32", ArithmeticPolicy::Exact, Composite::Under};
Knobs with(Knobs k, EarlyTermination e) { return k.et = e, k; }
Knobs merged(Knobs k, const char* m) { return k.merge = parseMerge(m, "bench"), k; }
Knobs computed(const char* accum, EarlyTermination e = {}) {
  Knobs k{accum, ArithmeticPolicy::Exact, Composite::Under, true};
  return k.et = e, k;
}

void lavapipeUnorm8Over(benchmark::State& s) { run(s, kOver); }
void lavapipeUnorm8OverMerge4Fp16(benchmark::State& s) { run(s, merged(kOver, "4:fp16")); }
void exactFp32Under(benchmark::State& s) { run(s, kUnder); }
void exactFp32UnderEtPixel(benchmark::State& s) { run(s, with(kUnder, et(0x1p-10))); }
void exactFp32UnderEtQuadLatency32(benchmark::State& s) { run(s, with(kUnder, et(0x1p-10, EtGranularity::Quad, 32))); }
void exactFp32UnderEtTileFp16(benchmark::State& s) {
  run(s, with(kUnder, et(0x1p-10, EtGranularity::Tile, 0, binary16Format())));
}
void exactFp32UnderMerge4Fp32(benchmark::State& s) { run(s, merged(kUnder, "4:fp32")); }
void computeFp32Default(benchmark::State& s) { run(s, computed("fp32")); }
void computeFp32EtOff(benchmark::State& s) { run(s, computed("fp32", et(0.0))); }
void computeFp32EtQuadLatency32(benchmark::State& s) { run(s, computed("fp32", et(0x1p-10, EtGranularity::Quad, 32))); }

BENCHMARK(lavapipeUnorm8Over)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(lavapipeUnorm8OverMerge4Fp16)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(exactFp32Under)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(exactFp32UnderEtPixel)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(exactFp32UnderEtQuadLatency32)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(exactFp32UnderEtTileFp16)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(exactFp32UnderMerge4Fp32)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(computeFp32Default)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(computeFp32EtOff)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(computeFp32EtQuadLatency32)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace psplat::hw

BENCHMARK_MAIN();

// What each stage knob (hwmodel/stage_knobs.h) costs the hardware model: splat-fragments per
// second on one core on the paper's checkerboard (Fig. 7, 256x256), the lavapipe policy in
// unorm8, with every knob at its default and with one knob changed at a time. The rate is per
// second of the thread's CPU time, which other work on a shared machine does not inflate.
// Run: build/psplat_stage_knobs_bench (numbers in docs/hwmodel.md, "Pipeline stages as knobs").
#include <benchmark/benchmark.h>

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

void run(benchmark::State& state, const char* key, const char* value, const char* scope = "global") {
  SplatUnitConfig config;
  config.formats = {unormFormat(8), unormFormat(8), unormFormat(8), unormFormat(8)};
  config.policy = ArithmeticPolicy::Lavapipe;
  config.reference = false;
  config.threads = 1;
  if (*key) setStageKnob(config, key, value, key);
  setStageKnob(config, "sort_scope", scope, "sort_scope");
  std::size_t fragments = 0;
  for (auto _ : state) {
    const SimulationResult r = simulate(checkerboard(), KernelType::Gaussian, BlendOperator::OverPremultiplied, config);
    fragments += r.modelFragments;
    benchmark::DoNotOptimize(r.codes.data());
  }
  state.counters["fragments_per_s_per_core"] = benchmark::Counter(double(fragments), benchmark::Counter::kIsRate);
}

void defaults(benchmark::State& s) { run(s, "", ""); }
void setupFp16(benchmark::State& s) { run(s, "setup_format", "fp16"); }
void setupFixed8(benchmark::State& s) { run(s, "setup_format", "fixed8"); }
void sortKey12Global(benchmark::State& s) { run(s, "sort_key_bits", "12"); }
void sortKey12Tile(benchmark::State& s) { run(s, "sort_key_bits", "12", "tile"); }
void alphaTable256(benchmark::State& s) { run(s, "alpha_eval", "table:256"); }
void alphaPwl16(benchmark::State& s) { run(s, "alpha_eval", "pwl:16"); }
void alphaExact(benchmark::State& s) { run(s, "alpha_eval", "exact"); }
void subpixel4(benchmark::State& s) { run(s, "subpixel_bits", "4"); }

BENCHMARK(defaults)->Unit(benchmark::kMillisecond);
BENCHMARK(setupFp16)->Unit(benchmark::kMillisecond);
BENCHMARK(setupFixed8)->Unit(benchmark::kMillisecond);
BENCHMARK(sortKey12Global)->Unit(benchmark::kMillisecond);
BENCHMARK(sortKey12Tile)->Unit(benchmark::kMillisecond);
BENCHMARK(alphaTable256)->Unit(benchmark::kMillisecond);
BENCHMARK(alphaPwl16)->Unit(benchmark::kMillisecond);
BENCHMARK(alphaExact)->Unit(benchmark::kMillisecond);
BENCHMARK(subpixel4)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace psplat::hw

BENCHMARK_MAIN();

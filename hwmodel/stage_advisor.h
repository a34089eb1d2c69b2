// psplat hw advise --stages: for a tolerance, the fewest bits at each stage of the splat pipeline
// that keep a scene within it (docs/hwmodel.md, "The advisor across stages"), and which stages the
// scene does not need at all.
//
// Each stage is searched alone, every other stage at its default and the accumulator in fp32 (the
// exact policy), so that the error is the stage's:
// - sort_key_bits: a linear depth key of 1..32 bits, else the engine's 64-bit key; not needed for
//   additive compositing (xray), which is order-free;
// - setup_format: minifloats with 8 exponent bits (e8m1..e8m22; e8m23 is fp32, the default), then
//   fixedN (fixed16.N, N = 1..16) only below the minifloat's bits;
// - alpha_eval: footprint tables of 2, 4, 8, ... entries up to the scene's own (the default);
// - et_format: the transmittance early termination reads, unorm1..unorm24 (else fp32), at the
//   compute backend's threshold 2^-10 per pixel; front to back (under) only, and not needed when
//   no pixel's transmittance falls below the threshold (nothing becomes opaque);
// - accum: advise()'s sweep (hwmodel/advisor.h), with the other stages at their defaults.
// The search is a bisection over each family's values, which assumes the error does not grow as
// bits are added; the float64 reference is drawn once and every trial runs the model alone, and a
// trial that needs only its verdict stops at the first tile past the tolerance (its error is then
// ErrorMetrics::partial, a lower bound).
// Then the answers are checked together; while the combination exceeds the tolerance, the stage
// whose error alone is largest is tightened by one step (its next value) and the check repeated,
// at most kMaxTightenings times.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "hwmodel/error_metrics.h"
#include "hwmodel/splat_unit.h"

namespace psplat::hw {

struct StageTrial {
  std::string value;  // as the stage's option reads it: "12", "e8m9", "table:256", "unorm8"
  int bits = 0;
  ErrorMetrics error;
  bool withinTolerance = false;
};

struct StageAdvice {
  std::string stage;     // sort_key_bits, setup_format, alpha_eval, et_format, accum
  bool needed = true;    // false: the scene does not use the stage (`reason` says why)
  bool found = false;    // a value within the tolerance was found
  std::string value;     // the answer, as the stage's option reads it
  int bits = 0;          // its width: key bits, format bits, log2 of the table's entries
  std::string reason;    // why the stage is not needed, or why no value was found
  ErrorMetrics error;    // the answer's error, alone
  std::uint64_t fragmentsKilledEt = 0, fragmentsBlended = 0;  // et_format: what the answer saves
  std::vector<StageTrial> trials;  // in the order tried
  // The value in the combination (StagesAdvice::combined): `value`, or a tighter one.
  std::string together;
};

inline constexpr int kMaxTightenings = 8;

struct StagesAdvice {
  double toleranceLsb8 = 1.0;
  std::vector<StageAdvice> stages;  // sort_key_bits, setup_format, alpha_eval, et_format, accum
  SplatUnitConfig combined;         // every answer together
  ErrorMetrics combinedError;
  bool combinedWithin = false;
  std::vector<std::string> tightened;  // "sort_key_bits 12 -> 13", in order; the stages keep their answers alone
  int modelRuns = 0;                   // simulations of the model (the accumulator's sweep apart)
  int accumFormats = 0;                // formats the accumulator's sweep tried
  int stoppedEarly = 0;                // trials that stopped at the first tile past the tolerance
  double referenceMs = 0.0, searchMs = 0.0, accumMs = 0.0, combineMs = 0.0;
};

// `base` gives the policy (exact or round-each), rounding, the scene's table and threads; its
// knobs are ignored (every stage starts at its default). `progress` is told each trial.
StagesAdvice adviseStages(const DrawList& list, KernelType kernel, BlendOperator op, const SplatUnitConfig& base,
                          double toleranceLsb8, const std::function<void(const std::string&)>& progress);

}  // namespace psplat::hw

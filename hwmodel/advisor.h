// What a hardware designer asks of the model: how many accumulation bits a scene needs, and
// whether the model reproduces a real device's read-back bit for bit.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "hwmodel/error_metrics.h"
#include "hwmodel/splat_unit.h"

namespace psplat::hw {

struct AdviceRow {
  std::string family;  // "unorm" or "minifloat"
  NumberFormat format;
  ErrorMetrics error;
  bool withinTolerance = false;
};

struct Advice {
  double toleranceLsb8 = 1.0;
  std::vector<AdviceRow> rows;  // every format tried, in the order tried
  // The fewest bits (sign included) within tolerance per family; 0 when none tried passed.
  int requiredUnormBits = 0;
  int requiredMinifloatBits = 0;
  std::string requiredUnorm, requiredMinifloat;  // those formats' names
};

// Sweep unorm4..unorm24, and minifloats with 4, 5, 6 and 8 exponent bits and growing
// mantissas, each up to the first format whose image stays within `toleranceLsb8` steps of an
// 8-bit output of the float64 reference (once a minifloat passed, the later exponent widths
// only below its bits). `base` gives the policy, rounding and any fixed
// colour format (base.formats[0] is kept for colour when `keepColor`). `progress` is told
// each format as it starts. The draw list is prepared, and the float64 reference drawn, once
// for all formats (PreparedSimulation).
Advice advise(const DrawList& list, KernelType kernel, BlendOperator op, const SplatUnitConfig& base, bool keepColor,
              double toleranceLsb8, const std::function<void(const NumberFormat&)>& progress);

struct TargetComparison {
  std::size_t mismatchedPixels = 0;
  std::uint64_t maxLsbDiff = 0;  // largest difference of a channel's code
  std::size_t firstMismatch = 0; // pixel index of the first mismatch (when any)
};

// Compare the model's codes with a target's read-back bytes: RGBA, rows tightly packed, each
// channel `bytesPerChannel` little-endian bytes holding the code (unorm integer or IEEE bits).
TargetComparison compareWithReadback(const SimulationResult& result, const std::vector<std::uint8_t>& raw,
                                     int bytesPerChannel, const ChannelFormats& formats);

}  // namespace psplat::hw

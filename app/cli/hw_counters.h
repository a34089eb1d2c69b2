// psplat hw's work counters (docs/hwmodel.md "Work counters"): --counters FILE.json,
// --tile-heatmap FILE.png, --trace FILE, --cost-table FILE.json and --counter-tile N.
#pragma once

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "app/cli/command_line.h"
#include "hwmodel/splat_unit.h"

namespace psplat::cli {

struct CounterFlags {
  std::string counters, heatmap, trace, costTable;
  int tileSize = 16;
  bool any() const { return !counters.empty() || !heatmap.empty() || !trace.empty() || !costTable.empty(); }
};

void addCounterFlags(CLI::App& app, CounterFlags& f);

// Refuses, before any work is done, an output file whose name does not say its format and a
// cost table that is not one.
void checkCounterFiles(const CounterFlags& f);

// What the policy's simulation measured, beside its result.
struct CountedRun {
  const hw::DrawList* list = nullptr;
  KernelType kernel = KernelType::Gaussian;
  const hw::SplatUnitConfig* config = nullptr;
  const hw::SimulationResult* result = nullptr;
  bool compute = false;
  std::uint64_t killedEt = 0;
  std::string sceneName, policy;
};

// Counts the work, prints a summary, writes the files asked for, and adds "counters" (and its
// "cost") to `stats`.
void writeCounterOutputs(const CounterFlags& f, const CountedRun& run, nlohmann::json& stats);

}  // namespace psplat::cli

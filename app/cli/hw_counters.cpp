#include "app/cli/hw_counters.h"

#include <cstdio>

#include "app/cli/scene_flags.h"
#include "app/counters_output.h"
#include "app/image_io.h"
#include "hwmodel/work_counters.h"
#include "model/error.h"

namespace psplat::cli {
namespace {

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() > tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

void addCounterFlags(CLI::App& app, CounterFlags& f) {
  startGroup(app, "Work counters");
  addValueOption(app, "--counters", "FILE.json", "write the work counted per stage and per tile",
                 [&](const std::string& v) { f.counters = v; });
  addValueOption(app, "--tile-heatmap", "FILE.png", "draw the fragments per tile with their colour scale",
                 [&](const std::string& v) { f.heatmap = v; });
  addValueOption(app, "--trace", "FILE", "write the fragment stream per tile, as text (docs/hwmodel.md)",
                 [&](const std::string& v) { f.trace = v; });
  addValueOption(app, "--cost-table", "FILE.json",
                 "per-operation costs for the time and energy estimate (default: the documented table)",
                 [&](const std::string& v) { f.costTable = v; });
  addValueOption(app, "--counter-tile", "N", "the counters' and the trace's tile side in pixels (default: 16)",
                 [&](const std::string& v) { f.tileSize = int(parseInteger(v, "--counter-tile", 1, 4096)); });
}

void checkCounterFiles(const CounterFlags& f) {
  if (!f.counters.empty() && !endsWith(f.counters, ".json"))
    throw Error(f.counters + ": the counters file is JSON; give it a .json name");
  if (!f.heatmap.empty() && !endsWith(f.heatmap, ".png"))
    throw Error(f.heatmap + ": the tile heat map is a PNG image; give it a .png name");
  if (!f.costTable.empty()) readCostTable(f.costTable);  // a bad table is refused before any work
}

void writeCounterOutputs(const CounterFlags& f, const CountedRun& run, nlohmann::json& stats) {
  const hw::CostTable table = f.costTable.empty() ? hw::defaultCostTable() : readCostTable(f.costTable);
  hw::WorkCounterOptions options;
  options.tileSize = f.tileSize;
  options.compute = run.compute;
  const hw::WorkCounters counters =
      hw::countWork(*run.list, *run.config, options, {run.result->modelFragments, run.killedEt});
  const hw::CostEstimate cost = hw::estimateCost(counters, table);
  std::printf("fragments        generated %llu, shaded %llu, blended %llu, killed_et %llu\n",
              static_cast<unsigned long long>(counters.fragmentsGenerated),
              static_cast<unsigned long long>(counters.fragmentsShaded),
              static_cast<unsigned long long>(counters.fragmentsBlended),
              static_cast<unsigned long long>(counters.fragmentsKilledEt));
  std::printf("per_tile         %dx%d: mean %.1f, max %llu fragments\n", counters.perTile.tileSize,
              counters.perTile.tileSize, counters.perTile.mean, static_cast<unsigned long long>(counters.perTile.max));
  std::printf("cost_estimate    %.4g ms, %.4g mJ (%s)\n", cost.timeNs * 1e-6, cost.energyPj * 1e-9, table.source.c_str());
  nlohmann::json j = countersJson(counters, options.bytes);
  j["cost"] = costJson(cost, table);
  stats["counters"] = j;
  if (!f.counters.empty()) writeTextFile(f.counters, j.dump(2) + "\n");
  if (!f.heatmap.empty()) writeTileHeatmap(f.heatmap, counters.perTile, run.sceneName);
  if (!f.trace.empty()) writeTrace(f.trace, *run.list, run.kernel, *run.config, f.tileSize, run.sceneName, run.policy);
}

}  // namespace psplat::cli

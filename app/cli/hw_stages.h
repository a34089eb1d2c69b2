// psplat hw's stage knobs (hwmodel/stage_knobs.h): --setup-format, --subpixel-bits,
// --sort-key-bits, --sort-scope and --alpha-eval, read after parsing so that a bad value is an
// error in the input (exit status 1), and the error each knob alone adds, for --stats.
#pragma once

#include <functional>
#include <map>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "hwmodel/splat_unit.h"

namespace psplat::cli {

struct StageFlags {
  std::map<std::string, std::string> given;  // knob key (sort_key_bits) -> the option's text
  bool subpixelGiven() const { return given.count("subpixel_bits") != 0; }
};

// --setup-format, --sort-key-bits, --sort-scope, --alpha-eval and --subpixel-bits.
void addStageFlags(CLI::App& app, StageFlags& flags);

// Set the knobs given into `config`; throws Error with one sentence naming the option.
void applyStageFlags(const StageFlags& flags, hw::SplatUnitConfig& config);

// Refuse knobs that --compare-gpu cannot model (the engine draws the default pipeline) and the
// depth sort with --show-k (whose line at k is drawn on top, out of depth order).
void checkStageFlags(const hw::SplatUnitConfig& config, bool compareGpu, bool showK);

// The knobs' values ("stages") and, when any differs from its default, the error against the
// float64 reference of the defaults and of each changed knob alone ("stage_errors"), each
// simulated by `simulate` (`all`, config's result, serves a knob changed alone); prints one
// line per entry.
void addStageStats(const hw::SplatUnitConfig& config, const hw::SimulationResult& all,
                   const std::function<hw::SimulationResult(const hw::SplatUnitConfig&)>& simulate,
                   nlohmann::json& stats);

}  // namespace psplat::cli

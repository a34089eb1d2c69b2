// psplat hw's early-termination and merging options (--et-threshold, --et-format,
// --et-granularity, --et-latency, --merge): read after parsing like --accum (a bad value is an
// error in the input, exit code 1), checked against the run, and reported in the stats file.
// hwmodel/early_termination.h is the model they set.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "app/cli/command_line.h"
#include "hwmodel/splat_unit.h"

namespace psplat::cli {

struct EtFlags {
  std::string threshold, format, granularity, latency, merge;
  // The first of the early-termination options given ("" for none).
  std::string firstEtFlag() const;
};

void addEtFlags(CLI::App& app, EtFlags& flags);

// Parse the values into `config`; throws Error naming the option and the value.
void applyEtFlags(const EtFlags& flags, hw::SplatUnitConfig& config);

// Refuse, naming the option, what the run cannot model: early termination other than under,
// the blend unit's knobs without --et-threshold, merging with the compute policy, and any of
// them with --compare-gpu (the device implements only its policy's default).
void checkEtFlags(const EtFlags& flags, hw::BlendOperator op, bool computePolicy, bool compareGpu);

// The stats file's "early_termination" and "merge" objects and the human lines.
nlohmann::json etStats(const hw::SimulationResult& result, const hw::SplatUnitConfig& config, bool computePolicy);
void printEt(const hw::SimulationResult& result, const hw::SplatUnitConfig& config, bool computePolicy);

}  // namespace psplat::cli

// psplat hw advise --stages: the fewest bits at each stage of the splat pipeline for a
// tolerance, one line per stage or --json (hwmodel/stage_advisor.h; docs/hwmodel.md, "The advisor
// across stages").
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "hwmodel/splat_unit.h"
#include <psplat/scene.h>

namespace psplat::cli {

struct AdviseStagesFlags {
  bool stages = false;  // --stages
  bool json = false;    // --json: the answer as JSON on stdout
};

void addAdviseStagesFlags(CLI::App& app, AdviseStagesFlags& flags);

// Run the advisor; `statsPath` (when not empty) receives the JSON too.
int runAdviseStages(const Scene& scene, const hw::DrawList& list, hw::BlendOperator op, const hw::SplatUnitConfig& config,
                    double tolerance, bool json, const std::string& statsPath);

}  // namespace psplat::cli

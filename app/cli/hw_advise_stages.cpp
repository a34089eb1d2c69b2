#include "app/cli/hw_advise_stages.h"

#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "app/cli/command_line.h"
#include "app/image_io.h"
#include "hwmodel/stage_advisor.h"
#include "hwmodel/stage_knobs.h"

namespace psplat::cli {
namespace {

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json errorJson(const hw::ErrorMetrics& e) {
  return {{"max_error_lsb8", number(e.maxErrorLsb8())}, {"rms_error", number(e.rmsError)}, {"psnr_db", number(e.psnrDb)}};
}

nlohmann::json stageJson(const hw::StageAdvice& a) {
  nlohmann::json j = {{"needed", a.needed}, {"found", a.found}};
  if (a.found) {
    j["value"] = a.value;
    j["bits"] = a.bits;
    j.update(errorJson(a.error));
    j["together"] = a.together;
  } else {
    j["value"] = nullptr;
  }
  if (!a.reason.empty()) j["reason"] = a.reason;
  if (a.stage == "et_format" && a.fragmentsBlended + a.fragmentsKilledEt > 0) {
    j["fragments_killed_et"] = a.fragmentsKilledEt;
    j["fragments_blended"] = a.fragmentsBlended;
  }
  nlohmann::json trials = nlohmann::json::array();
  for (const hw::StageTrial& t : a.trials) {
    nlohmann::json tj = {{"value", t.value}, {"bits", t.bits}, {"within_tolerance", t.withinTolerance}};
    tj.update(errorJson(t.error));
    tj["stopped_early"] = t.error.partial;
    trials.push_back(tj);
  }
  j["trials"] = trials;
  return j;
}

}  // namespace

void addAdviseStagesFlags(CLI::App& app, AdviseStagesFlags& f) {
  startGroup(app, "advise --stages");
  addSwitch(app, "--stages",
            "advise: the fewest bits at every stage (sort key, set-up, alpha evaluation, early termination's "
            "transmittance, accumulator), and which stages the scene does not need",
            f.stages);
  addSwitch(app, "--json", "advise --stages: print the answer as JSON (a \"stages\" object) instead of lines", f.json);
}

int runAdviseStages(const Scene& scene, const hw::DrawList& list, hw::BlendOperator op, const hw::SplatUnitConfig& config,
                    double tolerance, bool json, const std::string& statsPath) {
  const hw::StagesAdvice advice = hw::adviseStages(list, scene.kernel.type, op, config, tolerance,
                                                   [&](const std::string& what) {
                                                     if (!json) std::fprintf(stderr, "psplat hw advise: trying %s\n", what.c_str());
                                                   });
  nlohmann::json stages = nlohmann::json::object();
  for (const hw::StageAdvice& a : advice.stages) stages[a.stage] = stageJson(a);
  nlohmann::json combined = nlohmann::json::object();
  for (const std::string& key : hw::knobKeys()) combined[key] = hw::stageKnobValue(advice.combined, key);
  combined["accum"] = advice.combined.formats[3].name();
  const nlohmann::json doc = {
      {"scene", scene.name},
      {"operator", toString(op)},
      {"policy", toString(config.policy)},
      {"tolerance_lsb8", tolerance},
      {"stages", stages},
      {"combined", {{"config", combined},
                    {"within_tolerance", advice.combinedWithin},
                    {"tightened", advice.tightened},
                    {"max_error_lsb8", advice.combinedError.maxErrorLsb8()},
                    {"rms_error", advice.combinedError.rmsError}}},
      {"model_runs", advice.modelRuns},
      {"accum_formats", advice.accumFormats},
      {"stopped_early", advice.stoppedEarly},
      {"ms", {{"reference", advice.referenceMs}, {"stages", advice.searchMs}, {"accum", advice.accumMs},
              {"combined", advice.combineMs}}},
  };
  if (!statsPath.empty()) writeTextFile(statsPath, doc.dump(2) + "\n");
  if (json) {
    std::printf("%s\n", doc.dump(2).c_str());
    return 0;
  }
  std::printf("scene %s, %s, policy %s, tolerance %.3g steps of an 8-bit output; each stage alone, the others at "
              "their defaults (the accumulator in fp32)\n",
              scene.name.c_str(), toString(op), toString(config.policy), tolerance);
  for (const hw::StageAdvice& a : advice.stages) {
    if (!a.needed) {
      std::printf("%-14s not needed: %s\n", a.stage.c_str(), a.reason.c_str());
    } else if (!a.found) {
      std::printf("%-14s none: %s\n", a.stage.c_str(), a.reason.c_str());
    } else {
      std::printf("%-14s %-10s %2d bits, max_error_lsb8 %.3g, rms_error %.3g (%zu tried)", a.stage.c_str(),
                  a.value.c_str(), a.bits, a.error.maxErrorLsb8(), a.error.rmsError, a.trials.size());
      if (a.stage == "et_format")
        std::printf(", %.1f%% of fragments killed",
                    100.0 * double(a.fragmentsKilledEt) / double(std::max<std::uint64_t>(1, a.fragmentsKilledEt + a.fragmentsBlended)));
      if (!a.reason.empty()) std::printf("; %s", a.reason.c_str());
      if (a.together != a.value) std::printf("; together %s", a.together.c_str());
      std::printf("\n");
    }
  }
  std::string tightened;
  for (const std::string& t : advice.tightened) tightened += (tightened.empty() ? "" : ", ") + t;
  std::printf("together       max_error_lsb8 %.3g, rms_error %.3g: %s%s\n", advice.combinedError.maxErrorLsb8(),
              advice.combinedError.rmsError, advice.combinedWithin ? "within the tolerance" : "beyond the tolerance",
              tightened.empty() ? "" : (" after tightening " + tightened).c_str());
  std::printf("searched       %d model runs and %d accumulation formats by bisection, %d stopped at the first tile past "
              "the tolerance; reference %.0f ms, stages %.0f ms, accumulator %.0f ms, together %.0f ms\n",
              advice.modelRuns, advice.accumFormats, advice.stoppedEarly, advice.referenceMs, advice.searchMs,
              advice.accumMs, advice.combineMs);
  return 0;
}

}  // namespace psplat::cli

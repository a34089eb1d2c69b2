#include "app/cli/hw_stages.h"

#include <cmath>
#include <cstdio>

#include "app/cli/command_line.h"
#include "core/raster_rules.h"
#include "hwmodel/error_metrics.h"
#include "model/error.h"

namespace psplat::cli {
namespace {

struct StageOption {
  const char* key;
  const char* option;
  const char* value;
  const char* help;
};

constexpr StageOption kOptions[] = {
    {"setup_format", "--setup-format", "FORMAT",
     "format the vertex stage stores the footprint's set-up in: fp32, fp16, bf16, eXmY, fixedN, fixedI.F (default: fp32)"},
    {"subpixel_bits", "--subpixel-bits", "N",
     "rasterizer sub-pixel precision, 0 to 16 (default: the device's with --compare-gpu, else 8, lavapipe's)"},
    {"sort_key_bits", "--sort-key-bits", "N",
     "width of the depth key the sort reads: 1 to 32 (linear over the depth range) or 64 (the float64 key) "
     "(default: 64)"},
    {"sort_scope", "--sort-scope", "SCOPE", "global (one order) or tile (one order per tile) (default: global)"},
    {"alpha_eval", "--alpha-eval", "MODE",
     "footprint evaluation: table:N (N entries), pwl:N (N linear segments in u^2) or exact (default: table:LUT)"},
};

const char* optionOf(const std::string& key) {
  for (const StageOption& o : kOptions)
    if (key == o.key) return o.option;
  return "?";
}

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

void addStageFlags(CLI::App& app, StageFlags& flags) {
  startGroup(app, "Pipeline stages (docs/hwmodel.md#pipeline-stages-as-knobs)");
  for (const StageOption& o : kOptions) {
    const std::string key = o.key;
    addValueOption(app, o.option, o.value, o.help, [&flags, key](const std::string& v) { flags.given[key] = v; });
  }
}

void applyStageFlags(const StageFlags& flags, hw::SplatUnitConfig& config) {
  for (const auto& [key, value] : flags.given) hw::setStageKnob(config, key, value, optionOf(key));
}

void checkStageFlags(const hw::SplatUnitConfig& config, bool compareGpu, bool showK) {
  if (showK && config.knobs.resorts())
    throw Error("--sort-key-bits " + std::to_string(config.knobs.sortKeyBits) + " sorts every splat by its depth key, "
                "and --show-k draws the line at k on top of that order; drop one of them");
  if (!compareGpu) return;
  for (const std::string& key : hw::changedStageKnobs(config)) {
    if (key == "subpixel_bits") continue;  // the device's, checked against it
    std::string hint = "drop it";
    if (key == "alpha_eval" && config.knobs.alphaEval.mode == hw::AlphaEvalMode::Table)
      hint = "give --lut-entries " + std::to_string(config.knobs.alphaEval.count) + " instead, which the engine draws";
    throw Error(std::string("--compare-gpu renders with the engine, which has no ") + optionOf(key) + " " +
                hw::stageKnobValue(config, key) + "; " + hint);
  }
}

void addStageStats(const hw::SplatUnitConfig& config, const hw::SimulationResult& all,
                   const std::function<hw::SimulationResult(const hw::SplatUnitConfig&)>& simulate,
                   nlohmann::json& stats) {
  nlohmann::json stages = nlohmann::json::object();
  for (const std::string& key : hw::stageKnobKeys()) {
    const std::string v = hw::stageKnobValue(config, key);
    const bool count = key == "subpixel_bits" || key == "sort_key_bits";
    stages[key] = count ? nlohmann::json(std::stoi(v)) : nlohmann::json(v);
  }
  stats["stages"] = stages;
  const std::vector<std::string> changed = hw::changedStageKnobs(config);
  if (changed.empty()) return;
  // The defaults first: each knob's "added" error is its error less theirs.
  nlohmann::json errors = nlohmann::json::object();
  double baseLsb8 = 0.0, baseRms = 0.0;
  std::vector<std::string> entries{""};
  entries.insert(entries.end(), changed.begin(), changed.end());
  for (const std::string& key : entries) {
    const bool alone = changed.size() == 1 && key == changed[0];
    const hw::ErrorMetrics e = hw::measureError(alone ? all : simulate(hw::withOnlyStageKnob(config, key)));
    if (key.empty()) baseLsb8 = e.maxErrorLsb8(), baseRms = e.rmsError;
    nlohmann::json row = {{"value", key.empty() ? "defaults" : hw::stageKnobValue(config, key)},
                          {"max_abs_error", e.maxAbsError},
                          {"max_error_lsb8", e.maxErrorLsb8()},
                          {"rms_error", e.rmsError},
                          {"psnr_db", number(e.psnrDb)},
                          {"vanished_splats", e.vanishedSplats}};
    if (!key.empty()) {
      row["added_max_error_lsb8"] = e.maxErrorLsb8() - baseLsb8;
      row["added_rms_error"] = e.rmsError - baseRms;
    }
    std::printf("stage %-13s %-10s max_error_lsb8 %.4g, rms_error %.4g", key.empty() ? "defaults" : key.c_str(),
                key.empty() ? "" : hw::stageKnobValue(config, key).c_str(), e.maxErrorLsb8(), e.rmsError);
    if (!key.empty()) std::printf(" (adds %+.4g, %+.4g)", e.maxErrorLsb8() - baseLsb8, e.rmsError - baseRms);
    std::printf("\n");
    errors[key.empty() ? "defaults" : key] = row;
  }
  stats["stage_errors"] = errors;
}

}  // namespace psplat::cli

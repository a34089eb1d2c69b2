#include "app/cli/et_flags.h"

#include <cstdio>

#include "model/error.h"

namespace psplat::cli {

std::string EtFlags::firstEtFlag() const {
  if (!threshold.empty()) return "--et-threshold";
  if (!format.empty()) return "--et-format";
  if (!granularity.empty()) return "--et-granularity";
  if (!latency.empty()) return "--et-latency";
  return "";
}

void addEtFlags(CLI::App& app, EtFlags& f) {
  startGroup(app, "Early termination and merging (front to back: --composite under)");
  addValueOption(app, "--et-threshold", "X",
                 "stop a region once its transmittance is below X, 0 for never (default: the compute policy "
                 "2^-10, the blend unit never)",
                 [&](const std::string& v) { f.threshold = v; });
  addValueOption(app, "--et-format", "FORMAT", "format of the transmittance the decision reads (default: fp32)",
                 [&](const std::string& v) { f.format = v; });
  addValueOption(app, "--et-granularity", "G",
                 "pixel, quad (2x2), bin (the compute backend's), tile (16x16): what stops together (default: pixel)",
                 [&](const std::string& v) { f.granularity = v; });
  addValueOption(app, "--et-latency", "N",
                 "fragments of the 16x16 tile already in flight when a stop bit is set, which still blend (default: 0)",
                 [&](const std::string& v) { f.latency = v; });
  addValueOption(app, "--merge", "K:FORMAT",
                 "composite each pixel's fragments in batches of K in the accumulation format and merge the partial "
                 "pairs in FORMAT (default: none)",
                 [&](const std::string& v) { f.merge = v; });
}

void applyEtFlags(const EtFlags& f, hw::SplatUnitConfig& config) {
  hw::EarlyTermination& et = config.earlyTermination;
  if (!f.threshold.empty()) et.threshold = hw::parseEtThreshold(f.threshold, "--et-threshold");
  if (!f.format.empty()) et.format = hw::parseNumberFormat(f.format, "--et-format");
  if (!f.granularity.empty()) et.granularity = hw::parseEtGranularity(f.granularity, "--et-granularity");
  if (!f.latency.empty()) et.latency = hw::parseEtLatency(f.latency, "--et-latency");
  if (!f.merge.empty()) config.merge = hw::parseMerge(f.merge, "--merge");
}

void checkEtFlags(const EtFlags& f, hw::BlendOperator op, bool computePolicy, bool compareGpu) {
  const std::string first = f.firstEtFlag();
  if (!first.empty() && op != hw::BlendOperator::Under)
    throw Error(first + " applies to front-to-back compositing (--composite under), not " + toString(op) +
                (op == hw::BlendOperator::Additive ? ", which has no transmittance"
                                                   : ", which composites back to front, where no fragment knows what "
                                                     "will lie in front of it"));
  if (!first.empty() && first != "--et-threshold" && !computePolicy)
    throw Error(first + " shapes the blend unit's early termination, which it does only with --et-threshold X");
  if (!f.merge.empty() && computePolicy)
    throw Error("--merge models the blend unit's batches; --policy compute accumulates each pixel in float32 "
                "registers");
  if (compareGpu && (!first.empty() || !f.merge.empty()))
    throw Error("--compare-gpu checks the device, which has only its policy's default early termination and no "
                "merging; drop " + (first.empty() ? std::string("--merge") : first));
}

nlohmann::json etStats(const hw::SimulationResult& r, const hw::SplatUnitConfig& config, bool computePolicy) {
  const hw::EarlyTermination& et = config.earlyTermination;
  return {
      {"early_termination",
       {{"threshold", r.et.terminates ? et.thresholdFor(computePolicy) : 0.0},
        {"format", et.format.name()},
        {"granularity", hw::toString(et.granularity)},
        {"latency", et.latency},
        {"fragments_blended", r.et.fragmentsBlended},
        {"fragments_killed_et", r.et.fragmentsKilledEt},
        {"fragments_in_flight_after_stop", r.et.fragmentsInFlightAfterStop}}},
      {"merge",
       {{"batch", config.merge.batch},
        {"format", config.merge.enabled() ? nlohmann::json(config.merge.format.name()) : nlohmann::json(nullptr)},
        {"merges", r.et.merges}}},
  };
}

void printEt(const hw::SimulationResult& r, const hw::SplatUnitConfig& config, bool computePolicy) {
  const hw::EarlyTermination& et = config.earlyTermination;
  if (r.et.terminates)
    std::printf("early_termination below %.6g in %s per %s, latency %d: %llu fragments killed, %llu blended (%llu in "
                "flight after the stop)\n",
                et.thresholdFor(computePolicy), et.format.name().c_str(), hw::toString(et.granularity), et.latency,
                static_cast<unsigned long long>(r.et.fragmentsKilledEt),
                static_cast<unsigned long long>(r.et.fragmentsBlended),
                static_cast<unsigned long long>(r.et.fragmentsInFlightAfterStop));
  if (config.merge.enabled())
    std::printf("merge            batches of %d in %s merged in %s: %llu fragments blended, %llu merges\n",
                config.merge.batch, config.formats[3].name().c_str(), config.merge.format.name().c_str(),
                static_cast<unsigned long long>(r.et.fragmentsBlended), static_cast<unsigned long long>(r.et.merges));
}

}  // namespace psplat::cli

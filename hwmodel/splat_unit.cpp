// simulate() and PreparedSimulation from the simulation's parts (hwmodel/simulation.h): the
// frame set up once, the float64 reference's pass, then the model's pass for the formats.
#include "hwmodel/splat_unit.h"

#include <optional>

#include "core/compute_shared.h"
#include "hwmodel/simulation.h"

namespace psplat::hw {
namespace sim {

// The model's half of a simulation into `result`, given the reference's (when it ran).
void runModel(const Preparation& p, const DrawList& list, const ColorFacts& facts, const BlendUnit& unit,
              const SplatUnitConfig& config, TilePool& pool, const Flags* referenceChanged,
              const std::vector<TileFragments>* cache, SimulationResult& result) {
  const kernels::ChannelPlan plan = channelPlan(facts, unit.op(), config);
  result.channelsComputed = plan.count;
  result.codes.assign(std::size_t(p.width) * p.height * 4, 0);
  Flags modelChanged(list.items.size());
  // Early termination and merging (et_state.h) put their gate in front of the blend kernel.
  const double threshold = config.earlyTermination.thresholdFor(false);
  std::optional<EtState> et;
  std::optional<MergeState> merge;
  if (threshold > 0.0 || config.merge.enabled()) et.emplace(p.width, p.height, threshold, config.earlyTermination, PSPLAT_BIN_WIDTH);
  if (config.merge.enabled()) merge.emplace(p.width, p.height, config.merge, unit.op(), config.formats, config.rounding);
  EtState* gate = et ? &*et : nullptr;
  MergeState* merging = merge ? &*merge : nullptr;
  TileStop stop(p, config);
  TileStop* stopping = stop.enabled() ? &stop : nullptr;
  if (config.model && cache)
    result.modelFragments = drawModelCached(p, *cache, unit, plan, config, pool, result.codes.data(),
                                            modelChanged.data(), gate, merging, stopping);
  else if (config.model)
    result.modelFragments =
        drawModel(p, unit, plan, config, pool, result.codes.data(), modelChanged.data(), gate, merging, stopping);
  result.stopped = stop.stopped();
  result.stoppedAtLsb8 = result.stopped ? stop.worstLsb8() : 0.0;
  result.et.fragmentsBlended = result.modelFragments;
  if (et) result.et = et->counts(), result.modelFragments = result.et.fragmentsBlended;
  if (merge && config.model) {
    result.model = merge->finish(result.codes.data());  // the codes and values are the totals'
    result.et.merges = merge->merges();
  } else {
    result.model.resize(result.codes.size());
    for (std::size_t i = 0; i < result.codes.size(); ++i) result.model[i] = config.formats[i % 4].decode(result.codes[i]);
  }
  if (config.model && referenceChanged)
    for (std::size_t n = 0; n < list.items.size(); ++n)
      if ((*referenceChanged)[n].load() && !modelChanged[n].load()) {
        result.vanished.push_back(list.items[n].index);
        result.vanishedDepthOverK.push_back(list.items[n].projected.depth / list.frame.k);
      }
}

}  // namespace sim

SimulationResult simulate(const DrawList& list, KernelType kernel, BlendOperator op, const SplatUnitConfig& config) {
  checkEarlyTermination(config.earlyTermination, op, false, config.tileSize);
  const BlendUnit blend(op, config.policy, config.formats, config.rounding, config.roundingGiven);
  const sim::Preparation p = sim::prepare(list, kernel, config);
  SimulationResult result = sim::emptyResult(list, p);
  sim::TilePool pool(p, config, int(config.model) + int(config.reference));
  result.reference.assign(std::size_t(p.width) * p.height * 4, 0.0);
  sim::Flags referenceChanged(list.items.size());
  if (config.reference)
    result.referenceFragments =
        sim::drawReference(p, list, op, pool, result.reference.data(), referenceChanged.data());
  sim::runModel(p, list, sim::colorFacts(list, p), blend, config, pool, config.reference ? &referenceChanged : nullptr,
                nullptr, result);
  return result;
}

PreparedSimulation::PreparedSimulation(const DrawList& list, KernelType kernel, BlendOperator op,
                                       const SplatUnitConfig& base)
    : state_(new State{list, op, base, sim::prepare(list, kernel, base), {}, sim::Flags(list.items.size()), 0, {}, {},
                       {}}) {
  State& s = *state_;
  checkEarlyTermination(base.earlyTermination, op, false, base.tileSize);
  s.facts = sim::colorFacts(list, s.p);
  SplatUnitConfig quiet = base;
  quiet.progress = nullptr;
  s.reference.assign(std::size_t(s.p.width) * s.p.height * 4, 0.0);
  if (base.reference) {
    sim::TilePool pool(s.p, quiet, 1);
    s.referenceFragments = sim::drawReference(s.p, list, op, pool, s.reference.data(), s.referenceChanged.data());
  }
  if (base.model && sim::fragmentBound(s.p) * sizeof(sim::Fragment) <= base.fragmentCacheBytes) {
    sim::TilePool pool(s.p, quiet, 1);
    s.fragments = sim::shadeFragments(s.p, pool);
  }
}

PreparedSimulation::~PreparedSimulation() = default;

SimulationResult PreparedSimulation::run(const ChannelFormats& formats) const {
  const State& s = *state_;
  SplatUnitConfig config = s.config;
  config.formats = formats;
  const BlendUnit blend(s.op, config.policy, config.formats, config.rounding, config.roundingGiven);
  SimulationResult result = sim::emptyResult(s.list, s.p);
  result.reference = s.reference;
  result.referenceFragments = s.referenceFragments;
  sim::TilePool pool(s.p, config, 1);
  sim::runModel(s.p, s.list, s.facts, blend, config, pool, config.reference ? &s.referenceChanged : nullptr,
                s.fragments.empty() ? nullptr : &s.fragments, result);
  return result;
}

}  // namespace psplat::hw

// PreparedSimulation::measure: one format after another, reusing an earlier run where a
// minifloat differs from its format only in having more exponent bits.
#include <algorithm>
#include <cmath>

#include "hwmodel/error_metrics.h"
#include "hwmodel/exact_blender.h"
#include "hwmodel/simulation.h"

namespace psplat::hw {
namespace {

// The formats with each minifloat's exponent bits left out: runs with equal keys differ only
// in the minifloats' exponent bits.
std::string reuseKey(const ChannelFormats& formats) {
  std::string key;
  for (const NumberFormat& f : formats) {
    NumberFormat g = f;
    if (g.family == FormatFamily::Minifloat) g.exponentBits = 8;
    key += g.name() + (f.family == FormatFamily::Minifloat ? "~" : "") + "/";
  }
  return key;
}

// The code of a normal (or zero) value of `from` in `to`, a minifloat with the same mantissa
// and at least as many exponent bits.
std::uint32_t widen(std::uint32_t code, const NumberFormat& from, const NumberFormat& to) {
  if (from == to || code == 0) return code;
  const int biasFrom = (1 << (from.exponentBits - 1)) - 1, biasTo = (1 << (to.exponentBits - 1)) - 1;
  return code + (std::uint32_t(biasTo - biasFrom) << from.mantissaBits);
}

}  // namespace

// With the exact policy rounding to nearest even, measure() also notes per pixel whether every
// blend there was normalOnly (blend_kernels.h): every minifloat value it produced was zero or a
// normal number of its format, rounded without overflow. A later format that differs only in
// having more exponent bits on those minifloats (e5m6 after e4m6, say) has at least that normal
// range and the same mantissa, so at such a pixel it rounds every exact value to the same value,
// step by step from the same start (zero): the pixel's values, and whether each fragment changed
// its code, are the earlier run's. Only the other pixels are blended again; the codes of the
// reused ones are the earlier codes with the exponent rebiased.
ErrorMetrics PreparedSimulation::measure(const ChannelFormats& formats) { return measure(formats, INFINITY); }

ErrorMetrics PreparedSimulation::measure(const ChannelFormats& formats, double stopAboveLsb8) {
  State& s = *state_;
  SplatUnitConfig config = s.config;
  config.formats = formats;
  const BlendUnit blend(s.op, config.policy, config.formats, config.rounding, config.roundingGiven);
  SimulationResult& result = s.scratch;
  result.vanished.clear();
  result.vanishedDepthOverK.clear();
  sim::TilePool pool(s.p, config, 1);
  const bool anyMinifloat = std::any_of(formats.begin(), formats.end(),
                                        [](const NumberFormat& f) { return f.family == FormatFamily::Minifloat; });
  const bool tracked = anyMinifloat && !config.merge.enabled() && config.model && !s.fragments.empty() && config.policy == ArithmeticPolicy::Exact &&
                       config.rounding.mode == RoundingMode::NearestEven &&
                       (s.op == BlendOperator::OverPremultiplied || s.op == BlendOperator::Additive ||
                        s.op == BlendOperator::OverStraight);
  if (!tracked) {
    if (std::isfinite(stopAboveLsb8)) config.stopReference = &s.reference, config.stopAboveLsb8 = stopAboveLsb8;
    sim::runModel(s.p, s.list, s.facts, blend, config, pool, config.reference ? &s.referenceChanged : nullptr,
                  s.fragments.empty() ? nullptr : &s.fragments, result);
    return result.stopped ? stoppedError(result.stoppedAtLsb8)
                          : measureError(result.model, s.reference, result.vanished.size());
  }

  // An earlier run this one can reuse: equal formats but for more exponent bits here.
  const std::string key = reuseKey(formats);
  const State::Earlier* before = nullptr;
  if (const auto it = s.earlier.find(key); it != s.earlier.end()) {
    bool wider = true;
    for (int c = 0; c < 4; ++c) wider = wider && it->second.formats[c].exponentBits <= formats[c].exponentBits;
    if (wider) before = &it->second;
  }
  State::Earlier now = std::move(s.spare);  // its buffers' capacity, not their contents
  now.formats = formats;
  const std::size_t pixels = std::size_t(s.p.width) * s.p.height;
  now.codes.assign(pixels * 4, 0);
  now.normal.assign(pixels, 1);
  now.changed.resize(s.fragments.size());
  sim::Flags modelChanged(s.list.items.size());
  const kernels::ChannelPlan plan = sim::channelPlan(s.facts, s.op, config);
  auto draw = [&](const auto& kernel) {
    return pool.run([&](std::uint32_t tile) {
      const sim::TileFragments& t = s.fragments[tile];
      const std::vector<std::uint32_t>& splats = s.p.modelSplats(tile);
      std::vector<std::uint64_t>& changed = now.changed[tile];
      changed.assign((t.fragments.size() + 63) / 64, 0);
      const std::uint64_t* earlierChanged = before ? before->changed[tile].data() : nullptr;
      std::uint64_t word = 0;  // the bits of fragments 64 (i / 64) to i
      std::uint32_t begin = 0;
      for (std::size_t j = 0; j < splats.size(); ++j) {
        const std::uint32_t n = splats[j], end = t.ends[j];
        if (begin == end) continue;
        const glm::vec4 colorAlpha = s.p.draws[n].colorAlpha;
        bool splatChanged = false;
        for (std::uint32_t i = begin; i < end; ++i) {
          const sim::Fragment& f = t.fragments[i];
          bool fragmentChanged;
          if (before && before->normal[f.pixel]) {
            fragmentChanged = (earlierChanged[i / 64] >> (i % 64)) & 1;
          } else {
            bool normalOnly;
            fragmentChanged = kernel.blendTracked(&now.codes[std::size_t(f.pixel) * 4], colorAlpha, f.alpha,
                                                  (std::uint64_t(f.pixel) << 32) | n, normalOnly);
            if (!normalOnly) now.normal[f.pixel] = 0;
          }
          word |= std::uint64_t(fragmentChanged) << (i % 64);
          if (i % 64 == 63) changed[i / 64] = word, word = 0;
          splatChanged |= fragmentChanged;
        }
        begin = end;
        if (splatChanged && !modelChanged[n].load(std::memory_order_relaxed))
          modelChanged[n].store(1, std::memory_order_relaxed);
      }
      if (t.fragments.size() % 64) changed[t.fragments.size() / 64] = word;
      return t.fragments.size();
    });
  };
  using Op = BlendOperator;
  if (s.op == Op::OverPremultiplied) result.modelFragments = draw(kernels::ExactBlender<Op::OverPremultiplied>(blend, plan));
  else if (s.op == Op::Additive) result.modelFragments = draw(kernels::ExactBlender<Op::Additive>(blend, plan));
  else result.modelFragments = draw(kernels::ExactBlender<Op::OverStraight>(blend, plan));
  if (before)
    for (std::size_t pixel = 0; pixel < pixels; ++pixel) {
      if (!before->normal[pixel]) continue;
      for (int c = 0; c < 4; ++c)
        now.codes[pixel * 4 + c] = widen(before->codes[pixel * 4 + c], before->formats[c], formats[c]);
    }

  result.channelsComputed = plan.count;
  result.model.resize(now.codes.size());
  for (std::size_t i = 0; i < now.codes.size(); ++i) result.model[i] = formats[i % 4].decode(now.codes[i]);
  std::size_t vanished = 0;
  if (config.reference)
    for (std::size_t n = 0; n < s.list.items.size(); ++n)
      vanished += s.referenceChanged[n].load() && !modelChanged[n].load();
  const ErrorMetrics error = measureError(result.model, s.reference, vanished);
  // Keep this run for a wider format, within the memory allowed (it replaces the earlier run
  // of its key, whose buffers the next run takes over).
  const auto kept = s.earlier.find(key);
  const std::size_t replaced = kept != s.earlier.end() ? kept->second.bytes() : 0;
  if (s.earlierBytes - replaced + now.bytes() <= config.fragmentCacheBytes) {
    s.earlierBytes = s.earlierBytes - replaced + now.bytes();
    std::swap(s.earlier[key], now);
  }
  s.spare = std::move(now);
  return error;
}

}  // namespace psplat::hw

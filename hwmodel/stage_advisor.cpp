// The advisor across stages (hwmodel/stage_advisor.h).
#include "hwmodel/stage_advisor.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>

#include "core/compute_shared.h"

namespace psplat::hw {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// One value of a stage: its option's text, its width, and how it sets a configuration.
struct Candidate {
  std::string value;
  int bits = 0;
  std::function<void(SplatUnitConfig&)> apply;
};

constexpr double kEtThreshold = PSPLAT_UNDER_TERMINATION;  // 2^-10, the compute backend's
// The accumulator's formats share the shaded fragments (8 bytes each) up to this much memory
// (the head CT's 39 M fragments take 311 MB), so that each format costs only its blends.
constexpr std::size_t kAccumCacheBytes = std::size_t(1) << 30;

std::string lsb(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", x);
  return text;
}

// The trials of every stage: the reference drawn once, each trial the model alone.
class Trials {
 public:
  Trials(const DrawList& list, KernelType kernel, BlendOperator op, const SplatUnitConfig& base, double tolerance,
         const std::function<void(const std::string&)>& progress, StagesAdvice& out)
      : list_(list), kernel_(kernel), op_(op), tolerance_(tolerance), progress_(progress), out_(out) {
    defaults_.policy = base.policy;
    defaults_.rounding = base.rounding;
    defaults_.roundingGiven = base.roundingGiven;
    defaults_.lutEntries = base.lutEntries;
    defaults_.tableFormat = base.tableFormat;
    defaults_.attenuationFormat = base.attenuationFormat;
    defaults_.subpixelBits = base.subpixelBits;
    defaults_.maxPointSize = base.maxPointSize;
    defaults_.threads = base.threads;
    const NumberFormat fp32 = binary32Format();
    defaults_.formats = {fp32, fp32, fp32, fp32};
    const auto start = Clock::now();
    if (progress_) progress_("the float64 reference");
    SplatUnitConfig reference = defaults_;
    reference.model = false;
    reference_ = simulate(list, kernel, op, reference).reference;
    out_.referenceMs = msSince(start);
    defaults_.reference = false;
  }

  const SplatUnitConfig& defaults() const { return defaults_; }

  // Every stage at its default: drawn once, when an answer is a default.
  const ErrorMetrics& defaultsError() {
    if (!defaultsError_) {
      if (progress_) progress_("every stage at its default");
      defaultsError_ = measure(defaults_);
    }
    return *defaultsError_;
  }

  // Run `config` and measure it against the reference; `stoppable`: a pass-or-fail trial, which
  // stops at the first tile past the tolerance (its error is then partial, a lower bound).
  ErrorMetrics measure(SplatUnitConfig config, EtCounts* et = nullptr, bool stoppable = false) {
    if (stoppable) config.stopReference = &reference_, config.stopAboveLsb8 = tolerance_;
    const SimulationResult r = simulate(list_, kernel_, op_, config);
    ++out_.modelRuns;
    if (et) *et = r.et;
    out_.stoppedEarly += r.stopped;
    return r.stopped ? stoppedError(r.stoppedAtLsb8) : measureError(r.model, reference_, 0);
  }

  // Try candidate `c` on the defaults, noting the trial in `advice`; a trial that needs only its
  // verdict stops at the first tile past the tolerance, one that must count its fragments (`et`)
  // draws every tile.
  StageTrial run(StageAdvice& advice, const Candidate& c, EtCounts* et = nullptr) {
    if (progress_) progress_(advice.stage + " " + c.value);
    SplatUnitConfig config = defaults_;
    c.apply(config);
    StageTrial t{c.value, c.bits, measure(config, et, et == nullptr), false};
    t.withinTolerance = !t.error.partial && t.error.maxErrorLsb8() <= tolerance_;
    advice.trials.push_back(t);
    return t;
  }

  // The first of `cands` within the tolerance, by bisection. The last is the stage's default
  // when `lastPasses` (within the tolerance without a trial: the defaults are); else the last is
  // tried first, and when it fails none is (past the end: cands.size()). `errors` holds each
  // tried index's error.
  std::size_t firstWithin(StageAdvice& advice, const std::vector<Candidate>& cands, bool lastPasses,
                          std::map<std::size_t, ErrorMetrics>& errors) {
    std::ptrdiff_t lo = -1, hi = std::ptrdiff_t(cands.size()) - 1;
    if (!lastPasses && hi >= 0) {
      const StageTrial t = run(advice, cands[std::size_t(hi)]);
      errors[std::size_t(hi)] = t.error;
      if (!t.withinTolerance) return cands.size();
    }
    while (hi - lo > 1) {
      const std::ptrdiff_t mid = lo + (hi - lo) / 2;
      const StageTrial t = run(advice, cands[std::size_t(mid)]);
      errors[std::size_t(mid)] = t.error;
      (t.withinTolerance ? hi : lo) = mid;
    }
    return std::size_t(hi);
  }

  double tolerance() const { return tolerance_; }
  const DrawList& list() const { return list_; }
  KernelType kernel() const { return kernel_; }
  BlendOperator op() const { return op_; }
  const std::function<void(const std::string&)>& progress() const { return progress_; }

 private:
  const DrawList& list_;
  KernelType kernel_;
  BlendOperator op_;
  double tolerance_;
  const std::function<void(const std::string&)>& progress_;
  StagesAdvice& out_;
  SplatUnitConfig defaults_;
  std::vector<double> reference_;
  std::optional<ErrorMetrics> defaultsError_;
};

// A stage's search: its candidates (fewest bits first), the answer's index, and what is known of
// each candidate's error alone, for the combination's tightening.
struct Search {
  std::vector<Candidate> cands;
  std::size_t index = 0;
  bool active = false;  // the answer takes part in the combination
  std::map<std::size_t, ErrorMetrics> errors;
};

// Take candidate `index` as the stage's answer; an untried one is the default (`t`'s defaults).
void answer(StageAdvice& a, Search& s, std::size_t index, Trials* t) {
  s.index = index;
  s.active = true;
  a.found = true;
  a.value = s.cands[index].value;
  a.bits = s.cands[index].bits;
  const auto it = s.errors.find(index);
  a.error = it != s.errors.end() ? it->second : t ? t->defaultsError() : ErrorMetrics{};
  s.errors[index] = a.error;
}

Search sortStage(Trials& t, StageAdvice& a) {
  Search s;
  if (t.op() == BlendOperator::Additive) {
    a.needed = false;
    a.reason = "additive compositing (xray) sums in any order: no sort";
    return s;
  }
  for (int n = 1; n <= kMaxLinearSortKeyBits; ++n)
    s.cands.push_back({std::to_string(n), n, [n](SplatUnitConfig& c) { c.knobs.sortKeyBits = n; }});
  s.cands.push_back({"64", 64, [](SplatUnitConfig& c) { c.knobs.sortKeyBits = kExactSortKeyBits; }});
  answer(a, s, t.firstWithin(a, s.cands, true, s.errors), &t);
  if (a.bits == 64) a.reason = "no linear key of 1 to 32 bits is within the tolerance: the engine's 64-bit key";
  return s;
}

Search setupStage(Trials& t, StageAdvice& a) {
  Search mini, fixed;
  for (int m = 1; m <= 23; ++m) {
    const NumberFormat f = minifloatFormat(8, m, true, false);
    mini.cands.push_back({m == 23 ? "fp32" : f.name(), f.bits(), [f](SplatUnitConfig& c) { c.knobs.setupFormat = f; }});
  }
  answer(a, mini, t.firstWithin(a, mini.cands, true, mini.errors), &t);
  // Fixed point only where it can take fewer bits: fixed16.N holds 16 + N bits and a sign.
  for (int n = 1; n <= 16 && 17 + n < a.bits; ++n) {
    const NumberFormat f = fixedFormat(16, n);
    fixed.cands.push_back({"fixed" + std::to_string(n), 17 + n, [f](SplatUnitConfig& c) { c.knobs.setupFormat = f; }});
  }
  if (fixed.cands.empty()) return mini;
  const std::size_t i = t.firstWithin(a, fixed.cands, false, fixed.errors);
  if (i == fixed.cands.size()) return mini;
  answer(a, fixed, i, &t);
  return fixed;
}

Search alphaStage(Trials& t, StageAdvice& a) {
  Search s;
  const int lut = t.defaults().lutEntries;
  for (int n = 2; n < lut; n *= 2)
    s.cands.push_back({"table:" + std::to_string(n), int(std::lround(std::log2(n))),
                       [n](SplatUnitConfig& c) { c.knobs.alphaEval = {AlphaEvalMode::Table, n}; }});
  s.cands.push_back({"table:" + std::to_string(lut), int(std::ceil(std::log2(double(lut)))),
                     [](SplatUnitConfig& c) { c.knobs.alphaEval = {}; }});
  answer(a, s, t.firstWithin(a, s.cands, true, s.errors), &t);
  return s;
}

Search etStage(Trials& t, StageAdvice& a) {
  Search s;
  if (t.op() != BlendOperator::Under) {
    a.needed = false;
    a.reason = t.op() == BlendOperator::Additive
                   ? "additive compositing (xray) has no transmittance: no early termination"
                   : "back to front (over), no fragment knows what will lie in front of it: no early termination";
    return s;
  }
  auto at = [](const NumberFormat& f) {
    return [f](SplatUnitConfig& c) {
      c.earlyTermination.threshold = kEtThreshold;
      c.earlyTermination.format = f;
    };
  };
  for (int n = 1; n <= 24; ++n) s.cands.push_back({"unorm" + std::to_string(n), n, at(unormFormat(n))});
  s.cands.push_back({"fp32", 32, at(binary32Format())});
  EtCounts et;
  const StageTrial full = t.run(a, s.cands.back(), &et);
  s.errors[s.cands.size() - 1] = full.error;
  a.fragmentsKilledEt = et.fragmentsKilledEt;
  a.fragmentsBlended = et.fragmentsBlended;
  if (et.fragmentsKilledEt == 0) {
    a.needed = false;
    a.reason = "no pixel's transmittance falls below 2^-10: nothing becomes opaque, no early termination";
    return s;
  }
  if (!full.withinTolerance) {
    a.reason = "early termination at 2^-10 alone is " + lsb(full.error.maxErrorLsb8()) +
               " steps off, beyond the tolerance: leave it off";
    return s;
  }
  answer(a, s, t.firstWithin(a, s.cands, true, s.errors), &t);
  if (a.bits < 32) {  // what the answer itself saves
    SplatUnitConfig c = t.defaults();
    s.cands[s.index].apply(c);
    t.measure(c, &et);
    a.fragmentsKilledEt = et.fragmentsKilledEt;
    a.fragmentsBlended = et.fragmentsBlended;
  }
  return s;
}

// The accumulator: advise()'s families (hwmodel/advisor.h: unorm4..unorm24, and minifloats with
// subnormals and saturation of 4, 5, 6 and 8 exponent bits, each only below the best bits so far)
// over one PreparedSimulation, as advise() draws them, but each family searched by bisection.
Search accumStage(Trials& t, StageAdvice& a, StagesAdvice& out) {
  SplatUnitConfig config = t.defaults();
  config.reference = true;
  config.fragmentCacheBytes = kAccumCacheBytes;
  PreparedSimulation prepared(t.list(), t.kernel(), t.op(), config);
  std::vector<Search> families;
  auto search = [&](std::vector<NumberFormat> formats) {
    Search s;
    for (const NumberFormat& f : formats)
      s.cands.push_back({f.name(), f.bits(), [f](SplatUnitConfig& c) { c.formats = {f, f, f, f}; }});
    auto trial = [&](std::size_t i) {
      const NumberFormat& f = formats[i];
      if (t.progress()) t.progress()("accum " + f.name());
      StageTrial r{f.name(), f.bits(), prepared.measure({f, f, f, f}, t.tolerance()), false};
      r.withinTolerance = !r.error.partial && r.error.maxErrorLsb8() <= t.tolerance();
      out.stoppedEarly += r.error.partial;
      a.trials.push_back(r);
      ++out.accumFormats;
      s.errors[i] = r.error;
      return r.withinTolerance;
    };
    // The family's widest first: when it fails, so do the others.
    std::ptrdiff_t lo = -1, hi = std::ptrdiff_t(formats.size()) - 1;
    if (!trial(std::size_t(hi))) hi = std::ptrdiff_t(formats.size());
    while (hi - lo > 1 && hi < std::ptrdiff_t(formats.size())) {
      const std::ptrdiff_t mid = lo + (hi - lo) / 2;
      (trial(std::size_t(mid)) ? hi : lo) = mid;
    }
    s.index = std::size_t(hi);
    if (hi < std::ptrdiff_t(formats.size())) families.push_back(std::move(s));
  };
  std::vector<NumberFormat> unorms;
  for (int bits = 4; bits <= 24; ++bits) unorms.push_back(unormFormat(bits));
  search(unorms);
  auto best = [&] {
    int bits = 1 << 20;
    for (const Search& s : families) bits = std::min(bits, s.cands[s.index].bits);
    return bits;
  };
  for (int exponent : {4, 5, 6, 8}) {
    std::vector<NumberFormat> minis;
    for (int mantissa = 2; mantissa <= 23 && 1 + exponent + mantissa < best(); ++mantissa)
      minis.push_back(minifloatFormat(exponent, mantissa, true, true));
    if (!minis.empty()) search(minis);
  }
  if (families.empty()) {
    a.reason = "no unorm up to 24 bits nor minifloat is within the tolerance";
    return {};
  }
  std::size_t chosen = 0;  // the fewest bits; unorm first on a tie
  for (std::size_t i = 1; i < families.size(); ++i)
    if (families[i].cands[families[i].index].bits < families[chosen].cands[families[chosen].index].bits) chosen = i;
  Search s = std::move(families[chosen]);
  answer(a, s, s.index, nullptr);
  return s;
}

}  // namespace

StagesAdvice adviseStages(const DrawList& list, KernelType kernel, BlendOperator op, const SplatUnitConfig& base,
                          double toleranceLsb8, const std::function<void(const std::string&)>& progress) {
  StagesAdvice out;
  out.toleranceLsb8 = toleranceLsb8;
  Trials t(list, kernel, op, base, toleranceLsb8, progress, out);
  auto start = Clock::now();
  std::vector<Search> searches;
  for (const char* name : {"sort_key_bits", "setup_format", "alpha_eval", "et_format", "accum"}) {
    out.stages.push_back({});
    out.stages.back().stage = name;
  }
  searches.push_back(sortStage(t, out.stages[0]));
  searches.push_back(setupStage(t, out.stages[1]));
  searches.push_back(alphaStage(t, out.stages[2]));
  searches.push_back(etStage(t, out.stages[3]));
  out.searchMs = msSince(start);
  start = Clock::now();
  searches.push_back(accumStage(t, out.stages[4], out));
  out.accumMs = msSince(start);

  // Every answer together; tighten the worst stage while the combination exceeds the tolerance.
  start = Clock::now();
  auto combine = [&] {
    SplatUnitConfig c = t.defaults();
    for (const Search& s : searches)
      if (s.active) s.cands[s.index].apply(c);
    return c;
  };
  for (int round = 0;; ++round) {
    out.combined = combine();
    if (progress) progress("every answer together");
    out.combinedError = t.measure(out.combined, nullptr, true);
    out.combinedWithin = !out.combinedError.partial && out.combinedError.maxErrorLsb8() <= toleranceLsb8;
    if (out.combinedWithin) break;
    if (round == kMaxTightenings) {
      out.combinedError = t.measure(out.combined);  // the error reported: the whole image's
      break;
    }
    // The worst stage that has a next value: its error alone, known or (not tried) assumed half
    // of the value before's.
    std::ptrdiff_t worst = -1;
    double worstError = -1.0;
    for (std::size_t i = 0; i < searches.size(); ++i) {
      Search& s = searches[i];
      if (!s.active || s.index + 1 >= s.cands.size()) continue;
      const auto it = s.errors.find(s.index);
      const double e = it != s.errors.end() ? it->second.maxErrorLsb8() : 0.0;
      if (e > worstError) worstError = e, worst = std::ptrdiff_t(i);
    }
    if (worst < 0) {
      out.combinedError = t.measure(out.combined);
      break;
    }
    Search& s = searches[std::size_t(worst)];
    const StageAdvice& a = out.stages[std::size_t(worst)];
    const std::string before = s.cands[s.index].value;
    if (!s.errors.count(s.index + 1)) {  // assumed: one step halves the error
      ErrorMetrics guess = s.errors[s.index];
      guess.maxAbsError *= 0.5;
      s.errors[s.index + 1] = guess;
    }
    ++s.index;
    out.tightened.push_back(a.stage + " " + before + " -> " + s.cands[s.index].value);
  }
  out.combineMs = msSince(start);
  for (std::size_t i = 0; i < searches.size(); ++i)
    if (searches[i].active) out.stages[i].together = searches[i].cands[searches[i].index].value;
  return out;
}

}  // namespace psplat::hw

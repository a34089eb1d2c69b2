// The stage knobs' parsers and their registry by name (hwmodel/stage_knobs.h).
#include "hwmodel/stage_knobs.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <optional>

#include "core/raster_rules.h"
#include "hwmodel/splat_unit.h"
#include "model/error.h"

namespace psplat::hw {
namespace {

// A whole number of at most 9 digits, or -1.
long parseCount(const std::string& text) {
  if (text.empty() || text.size() > 9) return -1;
  for (char c : text)
    if (!std::isdigit(static_cast<unsigned char>(c))) return -1;
  return std::stol(text);
}

constexpr int kMaxAlphaCount = 1 << 20;

}  // namespace

NumberFormat parseSetupFormat(const std::string& text, const std::string& what) {
  if (text.rfind("fixed", 0) == 0 && text.find('.') == std::string::npos) {
    const long n = parseCount(text.substr(5));
    if (n < 1 || n > 16)
      throw Error(what + " \"" + text + "\" is not a set-up format: fixedN takes 1 to 16 fraction bits (fixed16.N)");
    return fixedFormat(16, int(n));
  }
  const NumberFormat f = parseNumberFormat(text, what);
  if (f.family == FormatFamily::Unorm)
    throw Error(what + " \"" + text + "\" is not a set-up format: set-up values are pixel positions and sizes, "
                "beyond unorm's [0, 1]; give a minifloat (fp16, bf16, eXmY) or fixed point (fixedN, fixedI.F)");
  return f;
}

int parseSortKeyBits(const std::string& text, const std::string& what) {
  const long n = parseCount(text);
  if (!(n >= 1 && n <= kMaxLinearSortKeyBits) && n != kExactSortKeyBits)
    throw Error(what + " is \"" + text + "\"; it must be 1 to 32 (a linear depth key of that many bits) or 64 (the "
                "engine's float64 key, the default)");
  return int(n);
}

SortScope parseSortScope(const std::string& text, const std::string& what) {
  if (text == "global") return SortScope::Global;
  if (text == "tile") return SortScope::Tile;
  throw Error(what + " is \"" + text + "\"; it must be global (one order for the frame) or tile (one order per tile)");
}

AlphaEval parseAlphaEval(const std::string& text, const std::string& what) {
  if (text == "exact") return {AlphaEvalMode::Exact, 0};
  const auto colon = text.find(':');
  const std::string mode = text.substr(0, colon);
  const long n = colon == std::string::npos ? -1 : parseCount(text.substr(colon + 1));
  if (mode == "table" && n >= 2 && n <= kMaxAlphaCount) return {AlphaEvalMode::Table, int(n)};
  if (mode == "pwl" && n >= 1 && n <= kMaxAlphaCount) return {AlphaEvalMode::Pwl, int(n)};
  if (mode == "table" || mode == "pwl")
    throw Error(what + " is \"" + text + "\"; " + mode + ":N takes " + (mode == "table" ? "2" : "1") +
                " to 1048576 " + (mode == "table" ? "table entries" : "segments") + ", as in " + mode + ":16");
  throw Error(what + " is \"" + text + "\"; it must be table:N (a footprint table of N entries), pwl:N (N linear "
              "segments in u^2) or exact");
}

std::string toString(SortScope scope) { return scope == SortScope::Tile ? "tile" : "global"; }

std::string toString(const AlphaEval& eval, int lutEntries) {
  switch (eval.mode) {
    case AlphaEvalMode::Table: return "table:" + std::to_string(eval.count ? eval.count : lutEntries);
    case AlphaEvalMode::Pwl: return "pwl:" + std::to_string(eval.count);
    case AlphaEvalMode::Exact: return "exact";
  }
  return "?";
}

const std::vector<std::string>& stageKnobKeys() {
  static const std::vector<std::string> keys = {"setup_format", "subpixel_bits", "sort_key_bits", "sort_scope",
                                                "alpha_eval"};
  return keys;
}

const std::vector<std::string>& etKnobKeys() {
  static const std::vector<std::string> keys = {"et_threshold", "et_format", "et_granularity", "et_latency", "merge"};
  return keys;
}

const std::vector<std::string>& knobKeys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> all = stageKnobKeys();
    all.insert(all.end(), etKnobKeys().begin(), etKnobKeys().end());
    return all;
  }();
  return keys;
}

bool isStageKnob(const std::string& key) {
  const auto& keys = stageKnobKeys();
  return std::find(keys.begin(), keys.end(), key) != keys.end();
}

bool isKnob(const std::string& key) {
  const auto& keys = knobKeys();
  return std::find(keys.begin(), keys.end(), key) != keys.end();
}

namespace {

// The early-termination and merging knobs (etKnobKeys); false for another key.
bool setEtKnob(SplatUnitConfig& config, const std::string& key, const std::string& value, const std::string& what) {
  EarlyTermination& et = config.earlyTermination;
  if (key == "et_threshold") {
    et.threshold = value == "default" ? std::nullopt : std::optional<double>(parseEtThreshold(value, what));
  } else if (key == "et_format") {
    et.format = parseNumberFormat(value, what);
  } else if (key == "et_granularity") {
    et.granularity = parseEtGranularity(value, what);
  } else if (key == "et_latency") {
    et.latency = parseEtLatency(value, what);
  } else if (key == "merge") {
    config.merge = value == "none" ? Merge{} : parseMerge(value, what);
  } else {
    return false;
  }
  return true;
}

std::string shortest(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", x);
  for (int digits = 1; digits <= 17; ++digits) {  // the fewest digits that read back as x
    char t[32];
    std::snprintf(t, sizeof t, "%.*g", digits, x);
    if (std::strtod(t, nullptr) == x) return t;
  }
  return text;
}

}  // namespace

void setStageKnob(SplatUnitConfig& config, const std::string& key, const std::string& value, const std::string& what) {
  StageKnobs& k = config.knobs;
  if (key == "setup_format") {
    k.setupFormat = parseSetupFormat(value, what);
  } else if (key == "subpixel_bits") {
    const long n = parseCount(value);
    if (n < 0 || n > kMaxSubpixelBits)
      throw Error(what + " is \"" + value + "\"; it must be a whole number of sub-pixel bits from 0 to " +
                  std::to_string(kMaxSubpixelBits));
    config.subpixelBits = int(n);
  } else if (key == "sort_key_bits") {
    k.sortKeyBits = parseSortKeyBits(value, what);
  } else if (key == "sort_scope") {
    k.sortScope = parseSortScope(value, what);
  } else if (key == "alpha_eval") {
    k.alphaEval = parseAlphaEval(value, what);
  } else if (!setEtKnob(config, key, value, what)) {
    throw Error(what + ": \"" + key + "\" is not a stage knob; they are setup_format, subpixel_bits, sort_key_bits, "
                "sort_scope, alpha_eval, et_threshold, et_format, et_granularity, et_latency and merge");
  }
}

std::string stageKnobValue(const SplatUnitConfig& config, const std::string& key) {
  const StageKnobs& k = config.knobs;
  if (key == "setup_format") {
    const NumberFormat& f = k.setupFormat;
    if (f.family == FormatFamily::Fixed && f.intBits == 16) return "fixed" + std::to_string(f.fracBits);
    return f.name();
  }
  if (key == "subpixel_bits") return std::to_string(config.subpixelBits);
  if (key == "sort_key_bits") return std::to_string(k.sortKeyBits);
  if (key == "sort_scope") return toString(k.sortScope);
  if (key == "alpha_eval") return toString(k.alphaEval, config.lutEntries);
  const EarlyTermination& et = config.earlyTermination;
  if (key == "et_threshold") return et.threshold ? shortest(*et.threshold) : "default";
  if (key == "et_format") return et.format.name();
  if (key == "et_granularity") return toString(et.granularity);
  if (key == "et_latency") return std::to_string(et.latency);
  if (key == "merge") return toString(config.merge);
  throw Error("\"" + key + "\" is not a stage knob");
}

std::vector<std::string> changedStageKnobs(const SplatUnitConfig& config) {
  SplatUnitConfig defaults;
  defaults.lutEntries = config.lutEntries;  // the scene's table is no knob
  std::vector<std::string> changed;
  for (const std::string& key : stageKnobKeys())
    if (stageKnobValue(config, key) != stageKnobValue(defaults, key)) changed.push_back(key);
  return changed;
}

SplatUnitConfig withOnlyStageKnob(const SplatUnitConfig& config, const std::string& key) {
  SplatUnitConfig out = config;
  out.knobs = StageKnobs{};
  out.subpixelBits = SplatUnitConfig{}.subpixelBits;
  if (!key.empty()) setStageKnob(out, key, stageKnobValue(config, key), key);
  return out;
}

}  // namespace psplat::hw

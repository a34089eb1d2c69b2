// The splat pipeline's stages as knobs (docs/hwmodel.md, "Pipeline stages as knobs"): the
// format the vertex stage stores the footprint's set-up in, the sort's depth-key width and
// scope, and how the fragment stage evaluates the footprint. Each default is today's pipeline,
// bit for bit. Every knob is a value (StageKnobs) that the command line, psplat tradeoff's
// sweep and an advisor set through one registry of names (setStageKnob, stageKnobValue).
#pragma once

#include <string>
#include <vector>

#include "hwmodel/number_format.h"

namespace psplat::hw {

struct SplatUnitConfig;

// The draw order's depth key: the engine's float64 key (64 bits, the default) or a linear
// key of N bits over the depth range of the splats sorted together.
constexpr int kExactSortKeyBits = 64;
constexpr int kMaxLinearSortKeyBits = 32;

// One global order (every tile's list is the frame's order restricted to it), or one order
// per tile, its key's range that of the tile's own splats (as tile renderers sort).
enum class SortScope { Global, Tile };

// How the fragment stage turns the footprint coordinate u into the footprint's value:
// - Table: the footprint table of `count` entries sampled at u with linear interpolation (0:
//   the scene's --lut-entries, today's stage);
// - Pwl: a piecewise-linear function of t = u^2 (the squared distance a conic gives without a
//   square root) in `count` equal segments, its knots the exact footprint;
// - Exact: the footprint's line integral itself (core/footprint.h's footprintValue), rounded once
//   to float32.
enum class AlphaEvalMode { Table, Pwl, Exact };
struct AlphaEval {
  AlphaEvalMode mode = AlphaEvalMode::Table;
  int count = 0;
  bool operator==(const AlphaEval&) const = default;
};

struct StageKnobs {
  // The set-up the vertex stage stores for the rasterizer and the fragment stage (centre,
  // radius, sprite half-size, depth, the ellipsoid's conic or whitened axes), each value
  // rounded to nearest even in this format; fixed point holds the magnitude with a sign bit
  // beside it. binary32 (the default) stores them as computed.
  NumberFormat setupFormat = binary32Format();
  int sortKeyBits = kExactSortKeyBits;  // 1..32, or 64
  SortScope sortScope = SortScope::Global;
  AlphaEval alphaEval;
  bool operator==(const StageKnobs&) const = default;
  // Whether the draw order the model blends in differs from the draw list's.
  bool resorts() const { return sortKeyBits != kExactSortKeyBits; }
};

// Parsers: each throws Error with one sentence naming `what` (the option) and the bad value.
// setup: fp32, fp16, bf16, eXmY[-ftz][-sat], fixedI.F, or fixedN (fixed16.N: N fraction bits,
// 16 integer bits, enough for a 65,535-pixel image).
NumberFormat parseSetupFormat(const std::string& text, const std::string& what);
int parseSortKeyBits(const std::string& text, const std::string& what);
SortScope parseSortScope(const std::string& text, const std::string& what);
AlphaEval parseAlphaEval(const std::string& text, const std::string& what);
std::string toString(SortScope scope);
// "table:4096", "pwl:16", "exact"; `lutEntries` names the table a count of 0 means.
std::string toString(const AlphaEval& eval, int lutEntries);

// The knobs by name, as psplat tradeoff's sweep keys and the stats file spell them. The
// pipeline's stages: setup_format, subpixel_bits, sort_key_bits, sort_scope, alpha_eval (the
// stats file's "stages" and "stage_errors" list these).
const std::vector<std::string>& stageKnobKeys();
// Early termination and merging (hwmodel/early_termination.h): et_threshold, et_format,
// et_granularity, et_latency, merge.
const std::vector<std::string>& etKnobKeys();
// Both, stages first: every key setStageKnob and stageKnobValue name, in the order a trade-off
// row's key lists them.
const std::vector<std::string>& knobKeys();
bool isStageKnob(const std::string& key);  // one of stageKnobKeys()
bool isKnob(const std::string& key);       // one of knobKeys()
// Set knob `key` (any of knobKeys()) of `config` from text; throws Error naming `what` and the
// value. et_threshold takes "default" for the policy's own (unset); merge takes "none".
void setStageKnob(SplatUnitConfig& config, const std::string& key, const std::string& value, const std::string& what);
// The knob's value as setStageKnob reads it.
std::string stageKnobValue(const SplatUnitConfig& config, const std::string& key);
// The stage knobs (stageKnobKeys) whose value in `config` differs from a default SplatUnitConfig's.
std::vector<std::string> changedStageKnobs(const SplatUnitConfig& config);
// `config` with every stage knob but `key` at its default (key empty: every stage knob at its
// default); early termination and merging are left as they are.
SplatUnitConfig withOnlyStageKnob(const SplatUnitConfig& config, const std::string& key);

}  // namespace psplat::hw

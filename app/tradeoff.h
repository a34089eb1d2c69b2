// psplat tradeoff: every combination of the choices a user trades (AA scheme, footprint
// mapping, kernel, footprint-table size, target format, and through the hardware model the
// accumulation format), each timed and measured against the float64 ground truth
// (reference/ground_truth.h) with core/metrics.h's measures, the Pareto front of cost against
// error, and the cheapest configuration within a tolerance. docs/tradeoff.md describes it.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/metrics.h"
#include "engine/context.h"
#include "app/headless.h"
#include "hwmodel/splat_unit.h"
#include "reference/ground_truth.h"
#include <psplat/scene.h>

namespace psplat::tradeoff {

// The sweep's keys, in the order of a row's key string.
// Stage: one of the hardware model's knobs (hwmodel/stage_knobs.h's knobKeys(): setup_format,
// subpixel_bits, sort_key_bits, sort_scope, alpha_eval, et_threshold, et_format, et_granularity,
// et_latency, merge), which Axis::stage names.
enum class Key { Aa, Footprint, Kernel, Lut, ShDegree, Format, Accum, Stage };
const char* toString(Key key);

struct Axis {
  Key key;
  std::vector<std::string> values;  // as given, validated
  std::string stage;                 // Key::Stage: the knob's name
};

// "aa=none,swan" ... : every key known, every value valid, no key twice, no empty list, and not
// both format and accum (both choose the target's precision); a stage knob only with accum (it
// is the hardware model's); et_format, et_granularity and et_latency only with et_threshold (the
// blend unit terminates only with a threshold). Throws Error with one sentence.
std::vector<Axis> parseSweep(const std::vector<std::string>& items);

// One configuration: the scene's own choice where the sweep does not name a key.
struct Config {
  AAMode aa = AAMode::Swan;
  FootprintMode footprint = FootprintMode::Plane;
  KernelType kernel = KernelType::Gaussian;
  int lutEntries = 4096;
  int shDegree = 3;  // the highest degree of view-dependent colour drawn (the scene's render.sh_degree)
  TargetFormat format = TargetFormat::Rgba8;
  std::string accum;  // empty: drawn on the device; else through the hardware model in this format
  std::vector<std::pair<std::string, std::string>> stages;  // stage knobs swept, in sweep order (model rows)
  // "aa=swan footprint=plane kernel=gaussian lut=4096 format=rgba8" (and sh_degree=N below 3)
  std::string key() const;
};

// The Cartesian product of the axes, in order (the last axis varies fastest).
std::vector<Config> expand(const std::vector<Axis>& axes, const Config& base);

enum class Metric { Rmse, MaxAbs, Psnr, Energy };
// Model: the work counters' first-order time of a model row (hw::estimateCost with the default
// cost table, docs/hwmodel.md "Work counters"); device rows have none.
enum class Cost { Time, Bits, Bytes, Model };
Metric parseMetric(const std::string& text, const std::string& what);
Cost parseCost(const std::string& text, const std::string& what);
const char* toString(Metric metric);
const char* toString(Cost cost);

struct Row {
  Config config;
  bool hardware = false;       // through the hardware model
  double prepareMs = 0.0;      // device rows: CPU prepare, median over the frames
  double drawMs = 0.0;         // device rows: submission to fence; model rows: the simulation
  metrics::ImageErrors error;
  int bitsPerPixel = 0;        // the target's or the accumulation buffer's RGBA bits
  double bytesPerFrame = 0.0;  // model rows: blended fragments x read and write of a pixel; 0 otherwise
  std::uint64_t fragmentsBlended = 0, fragmentsKilledEt = 0;  // model rows: SimulationResult's counts
  double modelNs = 0.0, modelPj = 0.0;  // model rows: the work counters' estimate; 0 otherwise
  // Model rows with a camera path: the popping over it (app/popping.h), mean and max in 8-bit steps.
  std::optional<double> popping, poppingMaxLsb8;
  bool pareto = false;
  double frameMs() const { return prepareMs + drawMs; }
  double cost(Cost c) const;   // time: frame ms; bits; bytes; model: ns (0: not known)
  double errorIn(Metric m) const;  // psnr as -dB, so that smaller is better for every metric
};

struct Options {
  ref::GroundTruthOptions reference;
  int frames = 5;  // timed frames per device row (median)
  Metric metric = Metric::Rmse;
  Cost cost = Cost::Time;
  std::optional<double> tolerance;
};

// A model row's hardware model: the accumulation format in every channel, the table, the knobs.
hw::SplatUnitConfig modelConfig(const Config& config);
// Refuse, naming the row, a model row whose knobs cannot apply to the scene's compositing (early
// termination other than under), before anything renders.
void checkModelRows(const std::vector<Config>& configs, Composite composite);

// Render one configuration and measure it against the reference of its kernel; a model row with
// a `path` of cameras also measures its popping over the path (app/popping.h).
Row measureRow(Context& ctx, const Scene& scene, const Config& config, const ref::GroundTruth& reference, int frames,
               const std::vector<Camera>* path = nullptr);

// Mark the rows on the Pareto front of (cost, error): no other row is at most as costly and at
// most as wrong, and strictly better in one. Rows without the cost (bytes of a device row) or
// with a non-finite error take no part.
void markPareto(std::vector<Row>& rows, Cost cost, Metric metric);

// The cheapest row within the tolerance and the next cheaper row, which is not; either may be
// absent (none within it; it is already the cheapest).
struct Choice {
  std::optional<std::size_t> chosen, nextCheaper;
};
Choice choose(const std::vector<Row>& rows, Cost cost, Metric metric, double tolerance);

// Output. `header` holds the device, the scene and every option.
std::string markdownTable(const std::vector<Row>& rows);
std::string csvTable(const std::vector<Row>& rows);
nlohmann::json toJson(const Row& row);
Row rowFromJson(const nlohmann::json& j);  // for --resume; throws Error for a malformed row
// Points are labelled with the values of `swept` keys only (the others are the same in every row).
void writePlot(const std::string& path, const std::vector<Row>& rows, Cost cost, Metric metric, const std::string& title,
               const std::vector<Axis>& swept);

}  // namespace psplat::tradeoff

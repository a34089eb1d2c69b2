#include "app/tradeoff.h"
#include "model/scene_checks.h"

#include "engine/compute_renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "app/plot.h"
#include "app/popping.h"
#include "app/render.h"
#include "engine/splat_renderer.h"
#include "hwmodel/splat_unit.h"
#include "hwmodel/work_counters.h"
#include "model/names.h"
#include "model/error.h"

namespace psplat::tradeoff {

const char* toString(Key key) {
  switch (key) {
    case Key::Aa: return "aa";
    case Key::Footprint: return "footprint";
    case Key::Kernel: return "kernel";
    case Key::Lut: return "lut";
    case Key::ShDegree: return "sh_degree";
    case Key::Format: return "format";
    case Key::Accum: return "accum";
    case Key::Stage: return "stage";
  }
  return "?";
}

namespace {

std::vector<std::string> splitCommas(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) out.push_back(item);
  if (!text.empty() && text.back() == ',') out.push_back("");
  return out;
}

Key parseKey(const std::string& name, const std::string& item) {
  for (Key k : {Key::Aa, Key::Footprint, Key::Kernel, Key::Lut, Key::ShDegree, Key::Format, Key::Accum})
    if (name == toString(k)) return k;
  if (hw::isKnob(name)) return Key::Stage;
  throw Error("--sweep " + item + ": \"" + name + "\" is not a sweep key; the keys are aa, footprint, kernel, lut, sh_degree, "
              "format and accum, and the hardware model's stage knobs setup_format, subpixel_bits, sort_key_bits, sort_scope, "
              "alpha_eval, et_threshold, et_format, et_granularity, et_latency and merge");
}

// Check one value of a key (throws Error naming the item).
void checkValue(Key key, const std::string& stage, const std::string& value, const std::string& item) {
  const std::string what = "--sweep " + item + ":";
  hw::SplatUnitConfig unit;
  switch (key) {
    case Key::Stage: hw::setStageKnob(unit, stage, value, what + " " + stage); return;
    case Key::Aa: parseAAMode(value, what + " aa"); return;
    case Key::Footprint: parseFootprintMode(value, what + " footprint"); return;
    case Key::Kernel: parseKernelType(value, what + " kernel"); return;
    case Key::Format: parseTargetFormat(value, what + " format"); return;
    case Key::Accum: hw::parseNumberFormat(value, what + " accum"); return;
    case Key::ShDegree:
      if (value.size() != 1 || value[0] < '0' || value[0] > '3')
        throw Error(what + " sh_degree is \"" + value + "\"; it must be a degree of view-dependent colour, 0 to 3");
      return;
    case Key::Lut: {
      char* end = nullptr;
      const long n = std::strtol(value.c_str(), &end, 10);
      if (value.empty() || *end != '\0' || n < 2 || n > (1 << 20))
        throw Error(what + " lut is \"" + value + "\"; it must be a whole number of table entries in [2, 1048576]");
      return;
    }
  }
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0.0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

std::vector<Axis> parseSweep(const std::vector<std::string>& items) {
  std::vector<Axis> axes;
  std::set<std::string> seen;
  for (const std::string& item : items) {
    const auto eq = item.find('=');
    if (eq == std::string::npos)
      throw Error("--sweep " + item + ": expected KEY=V1,V2,... such as aa=none,swan");
    const std::string name = item.substr(0, eq);
    const Key key = parseKey(name, item);
    if (!seen.insert(name).second) throw Error("--sweep names " + name + " more than once");
    Axis axis{key, splitCommas(item.substr(eq + 1)), key == Key::Stage ? name : std::string()};
    if (axis.values.empty()) throw Error("--sweep " + item + ": the list of values is empty");
    for (const std::string& v : axis.values) {
      if (v.empty()) throw Error("--sweep " + item + ": the list has an empty value");
      checkValue(key, axis.stage, v, item);
    }
    axes.push_back(std::move(axis));
  }
  if (seen.count("format") && seen.count("accum"))
    throw Error("--sweep names both format and accum, which both choose the target's precision; sweep one of them");
  for (const Axis& axis : axes)
    if (axis.key == Key::Stage && !seen.count("accum"))
      throw Error("--sweep " + axis.stage + "=...: stage knobs are the hardware model's; sweep accum as well (accum=fp32 "
                  "shows the knob alone)");
  for (const char* knob : {"et_format", "et_granularity", "et_latency"})
    if (seen.count(knob) && !seen.count("et_threshold"))
      throw Error(std::string("--sweep ") + knob + "=...: the blend unit terminates early only with a threshold; sweep "
                  "et_threshold as well (et_threshold=0.0009765625 is the compute backend's 2^-10)");
  return axes;
}

std::string Config::key() const {
  std::string k = std::string("aa=") + psplat::toString(aa) + " footprint=" + psplat::toString(footprint) +
                  " kernel=" + psplat::toString(kernel) + " lut=" + std::to_string(lutEntries);
  if (shDegree != 3) k += " sh_degree=" + std::to_string(shDegree);  // keys without it stay as they were
  k += accum.empty() ? std::string(" format=") + psplat::toString(format) : " accum=" + accum;
  for (const std::string& knob : hw::knobKeys())  // in the registry's order, whatever the sweep's
    for (const auto& [name, value] : stages)
      if (name == knob) k += " " + name + "=" + value;
  return k;
}

std::vector<Config> expand(const std::vector<Axis>& axes, const Config& base) {
  std::vector<Config> configs{base};
  for (const Axis& axis : axes) {
    std::vector<Config> next;
    for (const Config& c : configs)
      for (const std::string& v : axis.values) {
        Config d = c;
        switch (axis.key) {
          case Key::Aa: d.aa = parseAAMode(v, "aa"); break;
          case Key::Footprint: d.footprint = parseFootprintMode(v, "footprint"); break;
          case Key::Kernel: d.kernel = parseKernelType(v, "kernel"); break;
          case Key::Lut: d.lutEntries = int(std::strtol(v.c_str(), nullptr, 10)); break;
          case Key::ShDegree: d.shDegree = v[0] - '0'; break;
          case Key::Format: d.format = parseTargetFormat(v, "format"); break;
          case Key::Accum: d.accum = hw::parseNumberFormat(v, "accum").name(); break;
          case Key::Stage: d.stages.emplace_back(axis.stage, v); break;
        }
        next.push_back(d);
      }
    configs = std::move(next);
  }
  return configs;
}

namespace {
constexpr Named<Metric> kMetricNames[] = {
    {Metric::Rmse, "rmse"}, {Metric::MaxAbs, "max"}, {Metric::Psnr, "psnr"}, {Metric::Energy, "energy"}};
constexpr Named<Cost> kCostNames[] = {
    {Cost::Time, "time"}, {Cost::Bits, "bits"}, {Cost::Bytes, "bytes"}, {Cost::Model, "model"}};
}  // namespace

Metric parseMetric(const std::string& text, const std::string& what) { return parseIn(kMetricNames, text, what); }
Cost parseCost(const std::string& text, const std::string& what) { return parseIn(kCostNames, text, what); }
const char* toString(Metric m) { return nameIn(kMetricNames, m); }
const char* toString(Cost c) { return nameIn(kCostNames, c); }

double Row::cost(Cost c) const {
  switch (c) {
    case Cost::Time: return frameMs();
    case Cost::Bits: return bitsPerPixel;
    case Cost::Bytes: return bytesPerFrame;
    case Cost::Model: return modelNs;
  }
  return 0.0;
}

double Row::errorIn(Metric m) const {
  switch (m) {
    case Metric::Rmse: return error.rmse;
    case Metric::MaxAbs: return error.maxAbs;
    case Metric::Psnr: return -error.psnrDb;
    case Metric::Energy: return std::abs(error.energyError);
  }
  return INFINITY;
}

hw::SplatUnitConfig modelConfig(const Config& config) {
  hw::SplatUnitConfig unit;
  const hw::NumberFormat format = hw::parseNumberFormat(config.accum, "accum");
  unit.formats = {format, format, format, format};
  unit.lutEntries = config.lutEntries;
  for (const auto& [name, value] : config.stages) hw::setStageKnob(unit, name, value, name);
  return unit;
}

void checkModelRows(const std::vector<Config>& configs, Composite composite) {
  for (const Config& c : configs) {
    if (c.accum.empty()) continue;
    const hw::SplatUnitConfig unit = modelConfig(c);
    try {
      hw::checkEarlyTermination(unit.earlyTermination, hw::blendOperatorFor(composite), false, unit.tileSize);
    } catch (const Error& e) {
      throw Error("--sweep " + c.key() + ": " + e.what());
    }
  }
}

Row measureRow(Context& ctx, const Scene& sceneIn, const Config& config, const ref::GroundTruth& reference, int frames,
               const std::vector<Camera>* path) {
  Scene scene = sceneIn;
  scene.aa = config.aa;
  scene.footprint = config.footprint;
  scene.kernel.type = config.kernel;
  scene.maxShDegree = std::uint32_t(config.shDegree);
  Row row;
  row.config = config;
  std::vector<double> image;
  if (config.accum.empty()) {
    RenderOptions options;  // the scene's choices, which are the configuration's above
    options.lutEntries = config.lutEntries;
    const RenderSettings settings = resolveSettings(scene, options);
    HeadlessTarget target(ctx, config.format, {scene.image.width, scene.image.height});
    std::vector<double> prepare, draw;
    auto measure = [&](auto& renderer, auto&& forget) {
      renderer.prepare(scene, settings);
      target.draw(renderer);  // warm-up: pipelines compile on first use
      for (int i = 0; i < frames; ++i) {
        forget(renderer);  // every frame timed as a moving view's
        prepare.push_back(renderer.prepare(scene, settings).prepareMs);
        draw.push_back(target.draw(renderer).gpuMs);
      }
    };
    if (settings.backend == Backend::Compute) {
      ComputeSplatRenderer renderer(ctx, vkFormat(config.format));
      measure(renderer, [](ComputeSplatRenderer& r) { r.invalidate(); });
    } else {
      SplatRenderer renderer(ctx, vkFormat(config.format));
      measure(renderer, [](SplatRenderer& r) { r.invalidate(); });
    }
    row.prepareMs = median(prepare);
    row.drawMs = median(draw);
    image = metrics::toDoubles(target.readback().rgba);
    row.bitsPerPixel = int(bytesPerPixel(config.format) * 8);
  } else {
    row.hardware = true;
    hw::SplatUnitConfig unit = modelConfig(config);
    const hw::NumberFormat format = unit.formats[3];
    unit.reference = false;  // measured against the ground truth instead
    const auto start = std::chrono::steady_clock::now();
    const hw::DrawList list = hw::prepareDrawList(scene, false, ctx.maxPointSize());
    const hw::SimulationResult result = hw::simulate(list, config.kernel, hw::blendOperatorFor(scene.composite), unit);
    row.drawMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    image = result.model;
    row.bitsPerPixel = 4 * format.bits();
    // Each blended fragment reads and writes its pixel's accumulation value.
    row.bytesPerFrame = double(result.modelFragments) * 2.0 * row.bitsPerPixel / 8.0;
    row.fragmentsBlended = result.modelFragments;
    row.fragmentsKilledEt = result.et.fragmentsKilledEt;
    hw::WorkCounterOptions counting;  // the raster policy's counts, its sort key as the knob says
    counting.sortKeyBits = unit.knobs.sortKeyBits;
    const hw::CostEstimate estimate = hw::estimateCost(
        hw::countWork(list, unit, counting, {result.modelFragments, result.et.fragmentsKilledEt}), hw::defaultCostTable());
    row.modelNs = estimate.timeNs, row.modelPj = estimate.energyPj;
    if (path && !path->empty()) {
      const Popping p = measurePopping(scene, unit, config.kernel, *path, ctx.maxPointSize());
      row.popping = p.mean;
      row.poppingMaxLsb8 = p.maxLsb8;
    }
  }
  row.error = metrics::compareImages(image, reference.rgba);
  return row;
}

void markPareto(std::vector<Row>& rows, Cost cost, Metric metric) {
  auto usable = [&](const Row& r) { return r.cost(cost) > 0.0 && std::isfinite(r.errorIn(metric)); };
  for (Row& r : rows) {
    r.pareto = usable(r);
    for (const Row& o : rows) {
      if (&o == &r || !usable(o) || !r.pareto) continue;
      const bool noWorse = o.cost(cost) <= r.cost(cost) && o.errorIn(metric) <= r.errorIn(metric);
      const bool better = o.cost(cost) < r.cost(cost) || o.errorIn(metric) < r.errorIn(metric);
      if (noWorse && better) r.pareto = false;
    }
  }
}

Choice choose(const std::vector<Row>& rows, Cost cost, Metric metric, double tolerance) {
  // PSNR is stored as -dB: within tolerance means psnr >= tolerance.
  const double bound = metric == Metric::Psnr ? -tolerance : tolerance;
  Choice c;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    if (!(r.cost(cost) > 0.0) || !(r.errorIn(metric) <= bound)) continue;
    if (!c.chosen || r.cost(cost) < rows[*c.chosen].cost(cost)) c.chosen = i;
  }
  if (!c.chosen) return c;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    if (!(r.cost(cost) > 0.0) || !(r.cost(cost) < rows[*c.chosen].cost(cost))) continue;
    if (!c.nextCheaper || r.cost(cost) > rows[*c.nextCheaper].cost(cost)) c.nextCheaper = i;
  }
  return c;
}

void writePlot(const std::string& path, const std::vector<Row>& rows, Cost cost, Metric metric, const std::string& title,
               const std::vector<Axis>& swept) {
  auto label = [&](const Config& c) {
    std::string text;
    for (const Axis& axis : swept) {
      std::string v;
      switch (axis.key) {
        case Key::Aa: v = psplat::toString(c.aa); break;
        case Key::Footprint: v = psplat::toString(c.footprint); break;
        case Key::Kernel: v = psplat::toString(c.kernel); break;
        case Key::Lut: v = "lut " + std::to_string(c.lutEntries); break;
        case Key::ShDegree: v = "sh " + std::to_string(c.shDegree); break;
        case Key::Format: v = psplat::toString(c.format); break;
        case Key::Accum: v = c.accum; break;
        case Key::Stage:
          for (const auto& [name, value] : c.stages)
            if (name == axis.stage) v = name + " " + value;
          break;
      }
      text += (text.empty() ? "" : " ") + v;
    }
    return text;
  };
  std::vector<PlotPoint> points;
  for (const Row& r : rows) {
    PlotPoint p;
    p.x = r.cost(cost);
    p.y = metric == Metric::Psnr ? r.error.psnrDb : r.errorIn(metric);
    p.label = label(r.config);
    p.highlighted = r.pareto;
    p.series = r.hardware ? 1 : 0;
    points.push_back(p);
  }
  PlotSpec spec;
  spec.title = title;
  spec.xLabel = cost == Cost::Time ? "time per frame, ms (prepare + draw; model rows: simulation)"
                : cost == Cost::Bits  ? "bits per pixel (RGBA target or accumulation buffer)"
                : cost == Cost::Model ? "modelled time per frame, ns (work counters x the default cost table)"
                                      : "bytes read and written per frame (accumulation buffer)";
  spec.yLabel = metric == Metric::Rmse     ? "RMSE against the float64 reference"
                : metric == Metric::MaxAbs ? "max abs error against the float64 reference"
                : metric == Metric::Psnr   ? "PSNR, dB (higher is better)"
                                           : "|energy error| (summed alpha)";
  spec.seriesNames[0] = "drawn on the device";
  spec.seriesNames[1] = "through the hardware model";
  writeScatterPlot(path, points, spec);
}

}  // namespace psplat::tradeoff

// psplat tradeoff: the speed/accuracy trade of a scene, measured (docs/tradeoff.md).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "app/cli/engine_flags.h"
#include "app/image_io.h"
#include "app/popping.h"
#include "app/tradeoff.h"
#include "app/viewer/camera_path.h"
#include "model/error.h"

namespace psplat::cli {
namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

void checkOutput(const std::string& path, const char* flag, const char* extension) {
  if (path.empty()) return;
  if (!endsWith(path, extension)) throw UsageError(std::string(flag) + " " + path + ": give it a " + extension + " name");
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty() && !std::filesystem::is_directory(parent, ec))
    throw UsageError(std::string(flag) + " " + path + ": the directory " + parent.string() + " does not exist");
}

std::string seconds(double s) {
  char text[32];
  if (s < 90) std::snprintf(text, sizeof text, "%.0f s", s);
  else std::snprintf(text, sizeof text, "%.1f min", s / 60.0);
  return text;
}

}  // namespace

int runTradeoff(int argc, char** argv) {
  SceneFlags flags;
  TargetFormat format = TargetFormat::Rgba8;
  bool formatGiven = false;
  ContextOptions contextOptions = contextOptionsFromEnvironment();
  std::vector<std::string> sweepItems;
  int frames = 5;
  ref::GroundTruthOptions reference;
  std::string jsonPath, csvPath, plotPath;
  std::optional<double> tolerance;
  tradeoff::Metric metric = tradeoff::Metric::Rmse;
  tradeoff::Cost cost = tradeoff::Cost::Time;
  bool resume = false;
  std::string cameraPath;  // --camera-path: orbit, dolly or FILE.json (app/popping.h)

  Command command("tradeoff",
                  "usage: psplat tradeoff SCENE --sweep KEY=V1,V2,... [KEY=...] [options]",
                  "Renders every combination of the swept choices, times each (median of --frames frames on the\n"
                  "device; rows with accum go through the hardware model), and measures each against the float64\n"
                  "ground truth (docs/reference.md). Prints a markdown table with the Pareto front of cost against\n"
                  "error marked; --csv, --json and --plot write it too. Keys: aa (none, swan, ewa, mip), footprint\n"
                  "(plane, ray, exact), kernel (gaussian, cubic), lut (table entries), format (rgba8, rgba16,\n"
                  "rgba16f, rgba32f) and accum (an accumulation format, e.g. unorm8, unorm12, fp16; not with format).\n"
                  "With accum, the hardware model's stage knobs too: setup_format, subpixel_bits, sort_key_bits,\n"
                  "sort_scope, alpha_eval, and early termination and merging: et_threshold, et_format,\n"
                  "et_granularity, et_latency, merge (values as psplat hw's --setup-format, --et-threshold etc.,\n"
                  "docs/hwmodel.md; merge=none is none).\n"
                  "Keys not swept take the scene's value (or the option's). Name the scene before --sweep.");
  startGroup(command.app(), "Sweep");
  addListOption(command.app(), "--sweep", "KEY=V1,V2", "the choices to sweep, one KEY=LIST per key (required)",
                [&](const std::vector<std::string>& items) {
                  sweepItems.insert(sweepItems.end(), items.begin(), items.end());
                });
  addValueOption(command.app(), "--frames", "N",
                 "timed frames per device row, the median is reported; with --camera-path orbit or dolly also the "
                 "path's frames (default: 5)",
                 [&](const std::string& v) { frames = int(parseInteger(v, "--frames", 1, 1000)); });
  addValueOption(command.app(), "--camera-path", "orbit|dolly|FILE.json",
                 "measure each model row's popping over this camera path: the built-in orbit (0.5 degree a frame) or "
                 "dolly (1% nearer a frame) of --frames frames, or a path file as psplat view --record writes",
                 [&](const std::string& v) { cameraPath = v; });
  addValueOption(command.app(), "--ref-samples", "N",
                 "the ground truth's sub-samples per pixel axis (default: 8; the change from N/2 is reported)",
                 [&](const std::string& v) { reference.samples = int(parseInteger(v, "--ref-samples", 1, 64)); });
  addValueOption(command.app(), "--ref-filter", "box|gaussian", "the ground truth's pixel filter (default: box)",
                 [&](const std::string& v) {
                   if (v == "box") reference.filter = ref::PixelFilter::Box;
                   else if (v == "gaussian") reference.filter = ref::PixelFilter::Gaussian;
                   else throw UsageError("--ref-filter is \"" + v + "\"; it must be box or gaussian");
                 });
  addValueOption(command.app(), "--ref-sigma", "PX", "the Gaussian pixel filter's standard deviation (default: 0.5)",
                 [&](const std::string& v) {
                   reference.gaussianSigmaPx = parseNumber(v, "--ref-sigma");
                   if (!(reference.gaussianSigmaPx > 0.0 && reference.gaussianSigmaPx <= 4.0))
                     throw UsageError("--ref-sigma is " + v + "; it must lie in (0, 4] pixels");
                 });
  addValueOption(command.app(), "--tolerance", "E",
                 "end with the cheapest configuration whose error is within E (psnr: at least E dB)",
                 [&](const std::string& v) { tolerance = parseNumber(v, "--tolerance"); });
  addValueOption(command.app(), "--metric", "rmse|max|psnr|energy", "the error the front and --tolerance use (default: rmse)",
                 [&](const std::string& v) { metric = tradeoff::parseMetric(v, "--metric"); });
  addValueOption(command.app(), "--cost", "time|bits|bytes|model",
                 "the cost the front and --tolerance use: frame time, bits per pixel, the accumulation buffer's "
                 "bytes per frame, or the work counters' modelled time (the last two model rows only) (default: time)",
                 [&](const std::string& v) { cost = tradeoff::parseCost(v, "--cost"); });
  startGroup(command.app(), "Output");
  addValueOption(command.app(), "--json", "FILE.json", "write every row, the device and every option",
                 [&](const std::string& v) { jsonPath = v; });
  addValueOption(command.app(), "--csv", "FILE.csv", "write the table as CSV", [&](const std::string& v) { csvPath = v; });
  addValueOption(command.app(), "--plot", "FILE.png", "plot cost against error with the Pareto front",
                 [&](const std::string& v) { plotPath = v; });
  addSwitch(command.app(), "--resume", "keep the rows --json already holds for this scene and options; render the rest",
            resume);
  startGroup(command.app(), "Scene options (fixed across the sweep)");
  addSceneArgument(command.app(), flags.scene);
  addAAFlag(command.app(), flags.aa, "the scene's");
  addFootprintFlag(command.app(), flags.footprint, "the scene's");
  addKernelFlag(command.app(), flags.kernel, "the scene's");
  addCompositeFlag(command.app(), flags.composite, "the scene's");
  addBackendFlag(command.app(), flags.backend, "the scene's");
  addSizeFlag(command.app(), flags.size, "the scene's");
  addEyeFlag(command.app(), flags.eye);
  addTargetFlag(command.app(), flags.target);
  addFovFlag(command.app(), flags.fov);
  addLutEntriesFlag(command.app(), flags.lutEntries);
  addValueOption(command.app(), "--format", "FORMAT", "the target when format is not swept (default: rgba8)",
                 [&](const std::string& v) {
                   format = parseTargetFormat(v, "--format");
                   formatGiven = true;
                 });
  addDeviceFlag(command.app(), contextOptions);

  std::vector<tradeoff::Axis> axes;
  if (const auto done = command.parse(argc, argv, [&] {
        if (flags.scene.empty()) throw UsageError("no scene given");
        if (sweepItems.empty()) throw UsageError("no --sweep given: name at least one KEY=V1,V2,... such as aa=none,swan");
        try {
          axes = tradeoff::parseSweep(sweepItems);
        } catch (const Error& e) {
          throw UsageError(e.what());
        }
        for (const auto& axis : axes)
          if (axis.key == tradeoff::Key::Accum && formatGiven)
            throw UsageError("--format and --sweep accum=... both choose the target's precision; give one");
        checkOutput(jsonPath, "--json", ".json");
        checkOutput(csvPath, "--csv", ".csv");
        checkOutput(plotPath, "--plot", ".png");
        if (resume && jsonPath.empty()) throw UsageError("--resume reads the rows of --json FILE.json; give --json");
        if (tradeoff::isBuiltinPath(cameraPath) && frames < 2)
          throw UsageError("--camera-path " + cameraPath + " measures popping between frames; give --frames 2 or more");
        if (!cameraPath.empty() && !tradeoff::isBuiltinPath(cameraPath) && !endsWith(cameraPath, ".json"))
          throw UsageError("--camera-path " + cameraPath + ": give orbit, dolly or a camera path FILE.json");
      }))
    return *done;

  try {
    const Scene scene = loadSceneWithFlags(flags);
    tradeoff::Config base;
    base.aa = scene.aa;
    base.footprint = scene.footprint;
    base.kernel = scene.kernel.type;
    base.lutEntries = flags.lutEntries ? flags.lutEntries : 4096;
    base.shDegree = int(scene.maxShDegree);
    base.format = format;
    const std::vector<tradeoff::Config> configs = tradeoff::expand(axes, base);
    tradeoff::checkModelRows(configs, scene.composite);  // before the device starts
    std::vector<Camera> path;
    if (!cameraPath.empty())
      path = tradeoff::isBuiltinPath(cameraPath) ? tradeoff::builtinPath(cameraPath, scene.camera, frames)
                                                 : readCameraPath(cameraPath, scene.camera);
    if (!cameraPath.empty() && path.size() < 2)
      throw Error(cameraPath + ": holds " + std::to_string(path.size()) + " camera; popping needs at least 2");
    const glm::dvec3 eye = scene.camera.eye, target = scene.camera.target;
    nlohmann::json sceneOptions = {{"scene", scene.name},
                                         {"width", scene.image.width},
                                         {"height", scene.image.height},
                                         {"eye", {eye.x, eye.y, eye.z}},
                                         {"target", {target.x, target.y, target.z}},
                                         {"fov_y_deg", scene.camera.fovYDeg},
                                         {"composite", toString(scene.composite)},
                                         {"ref_samples", reference.samples},
                                         {"ref_filter", reference.filter == ref::PixelFilter::Box ? "box" : "gaussian"},
                                         {"ref_sigma_px", reference.gaussianSigmaPx},
                                         {"frames", frames}};
    if (!cameraPath.empty()) sceneOptions["camera_path"] = cameraPath;

    // --resume: the rows a previous run of the same scene and options finished.
    std::map<std::string, tradeoff::Row> finished;
    if (resume && std::filesystem::exists(jsonPath)) {
      std::ifstream in(jsonPath);
      nlohmann::json old;
      try {
        old = nlohmann::json::parse(in);
      } catch (const nlohmann::json::exception&) {
        throw Error(jsonPath + ": is not valid JSON; remove it or run without --resume");
      }
      if (old.value("scene_options", nlohmann::json()) != sceneOptions)
        throw Error(jsonPath + ": holds rows for another scene or other options; remove it or run without --resume");
      for (const auto& j : old.value("rows", nlohmann::json::array())) {
        const tradeoff::Row row = tradeoff::rowFromJson(j);
        finished[row.config.key()] = row;
      }
      std::fprintf(stderr, "psplat tradeoff: resuming: %zu of the rows are in %s\n", finished.size(), jsonPath.c_str());
    }

    auto ctx = Context::create(contextOptions);
    if (scene.backend == Backend::Raster)
      noteWorkarounds(ctx->deviceName(), rasterWorkarounds(ctx->deviceName()));
    // The ground truth of each kernel the sweep uses (the other keys do not change it).
    std::map<KernelType, ref::GroundTruth> truths;
    nlohmann::json referenceJson = nlohmann::json::object();
    for (const auto& c : configs) {
      if (truths.count(c.kernel)) continue;
      Scene s = scene;
      s.kernel.type = c.kernel;
      ref::GroundTruthOptions options = reference;
      const auto start = std::chrono::steady_clock::now();
      options.progress = [&](double done) {
        std::fprintf(stderr, "\rpsplat tradeoff: ground truth (%s kernel, %d x %d sub-samples): %3.0f%%", toString(c.kernel),
                     reference.samples, reference.samples, 100.0 * done);
      };
      truths[c.kernel] = ref::renderGroundTruth(s, options);
      const ref::GroundTruth& g = truths[c.kernel];
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      std::fprintf(stderr, "\n");
      referenceJson[toString(c.kernel)] = {{"ms", ms},
                                           {"rays", g.rays},
                                           {"convergence_max", g.convergenceMax},
                                           {"convergence_rms", g.convergenceRms}};
    }

    auto document = [&](const std::vector<tradeoff::Row>& rows, const nlohmann::json& choice) {
      nlohmann::json j = {{"device", ctx->deviceName()},  {"scene_options", sceneOptions},
                          {"reference", referenceJson},   {"metric", toString(metric)},
                          {"cost", toString(cost)},       {"tolerance", tolerance ? nlohmann::json(*tolerance) : nlohmann::json()},
                          {"rows", nlohmann::json::array()}, {"choice", choice}};
      for (const auto& r : rows) j["rows"].push_back(tradeoff::toJson(r));
      return j;
    };

    std::vector<tradeoff::Row> rows;
    const auto start = std::chrono::steady_clock::now();
    std::size_t measured = 0, toMeasure = 0;
    for (const auto& c : configs) toMeasure += finished.count(c.key()) ? 0 : 1;
    for (std::size_t i = 0; i < configs.size(); ++i) {
      const tradeoff::Config& c = configs[i];
      if (const auto it = finished.find(c.key()); it != finished.end()) {
        rows.push_back(it->second);
        continue;
      }
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const std::string left = measured ? ", about " + seconds(elapsed / measured * (toMeasure - measured)) + " left" : "";
      std::fprintf(stderr, "psplat tradeoff: configuration %zu of %zu: %s%s\n", i + 1, configs.size(), c.key().c_str(),
                   left.c_str());
      rows.push_back(tradeoff::measureRow(*ctx, scene, c, truths.at(c.kernel), frames, &path));
      ++measured;
      if (!jsonPath.empty()) writeTextFile(jsonPath, document(rows, nullptr).dump(2) + "\n");  // so --resume can go on
    }
    if (reportValidation(*ctx, "tradeoff")) return 3;

    tradeoff::markPareto(rows, cost, metric);
    nlohmann::json choice = nullptr;
    std::string verdict;
    if (tolerance) {
      const tradeoff::Choice ch = tradeoff::choose(rows, cost, metric, *tolerance);
      auto describe = [&](const tradeoff::Row& r) {
        char text[256];
        std::snprintf(text, sizeof text, "%s (%s %.4g, %s %.4g)", r.config.key().c_str(), toString(cost), r.cost(cost),
                      toString(metric), metric == tradeoff::Metric::Psnr ? r.error.psnrDb : r.errorIn(metric));
        return std::string(text);
      };
      choice = nlohmann::json::object();
      if (ch.chosen) {
        verdict = "cheapest within " + std::string(toString(metric)) + " " + std::to_string(*tolerance) + ": " +
                  describe(rows[*ch.chosen]) + "\n";
        choice["chosen"] = rows[*ch.chosen].config.key();
      } else {
        verdict = "no configuration is within " + std::string(toString(metric)) + " " + std::to_string(*tolerance) + "\n";
      }
      if (ch.nextCheaper) {
        verdict += "next cheaper, not within it: " + describe(rows[*ch.nextCheaper]) + "\n";
        choice["next_cheaper"] = rows[*ch.nextCheaper].config.key();
      }
    }
    std::printf("device: %s; scene %s, %ux%u, %s; ground truth %dx%d %s sub-samples per pixel", ctx->deviceName().c_str(),
                scene.name.c_str(), scene.image.width, scene.image.height, toString(scene.composite), reference.samples,
                reference.samples, reference.filter == ref::PixelFilter::Box ? "box" : "gaussian");
    for (const auto& [kernel, g] : truths)
      std::printf("; %s: change from N/2 max %.2g rms %.2g", toString(kernel), g.convergenceMax, g.convergenceRms);
    std::printf("\nPareto front (*) of %s against %s\n\n%s", toString(cost), toString(metric),
                tradeoff::markdownTable(rows).c_str());
    if (!verdict.empty()) std::printf("\n%s", verdict.c_str());
    if (!csvPath.empty()) writeTextFile(csvPath, tradeoff::csvTable(rows));
    if (!jsonPath.empty()) writeTextFile(jsonPath, document(rows, choice).dump(2) + "\n");
    if (!plotPath.empty())
      tradeoff::writePlot(plotPath, rows, cost, metric,
                          scene.name + ": " + toString(cost) + " against " + toString(metric) + " (" + ctx->deviceName() + ")", axes);
    return 0;
  } catch (const UsageError& e) {
    return command.usageError(e.what());
  } catch (const Error& e) {
    return command.failed(e);
  }
}

}  // namespace psplat::cli

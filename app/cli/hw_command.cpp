// psplat hw: render a scene through the hardware model of the paper's Section 7 and report how
// far its accumulation buffer lies from the float64 reference; psplat hw advise: how many bits
// that buffer needs. docs/hwmodel.md describes the formats, policies and output.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "app/cli/engine_flags.h"
#include "app/cli/hw_advise_stages.h"
#include "app/cli/hw_stages.h"
#include "app/cli/et_flags.h"
#include "app/cli/hw_counters.h"
#include "app/cli/scene_flags.h"
#include "app/image_io.h"
#include "app/render.h"
#include "core/raster_rules.h"
#include "hwmodel/advisor.h"
#include "hwmodel/compute_model.h"
#include "model/error.h"

namespace psplat::cli {
namespace {

struct HwFlags {
  SceneFlags scene;
  bool advise = false;
  std::string accum, color, tableFormat, attenuationFormat;
  std::optional<hw::Rounding> rounding;
  hw::ArithmeticPolicy policy = hw::ArithmeticPolicy::Exact;
  bool computePolicy = false;  // --policy compute: the compute backend's float32 accumulation
  bool policyGiven = false;
  std::optional<hw::BlendOperator> op;
  std::optional<int> subpixelBits;  // --subpixel-bits; with --compare-gpu the device's
  StageFlags stages;                // the stage knobs, --subpixel-bits among them (hw_stages.h)
  int threads = 0;
  bool compareGpu = false;
  double tolerance = 1.0;
  EtFlags et;  // early termination and merging (app/cli/et_flags.h)
  CounterFlags counters;  // --counters, --tile-heatmap, --trace, --cost-table
  AdviseStagesFlags stagesAdvice;  // advise --stages [--json]
  ContextOptions context = contextOptionsFromEnvironment();
};

// psplat hw and psplat hw advise take the same options. The number formats are read after
// parsing: a bad one is an error in the input (exit code 1), as docs/hwmodel.md says.
void addHwFlags(CLI::App& app, HwFlags& f) {
  startGroup(app, "Hardware model options");
  addValueOption(app, "--accum", "FORMAT",
                 "accumulation buffer format: unormN, fixedI.F, eXmY[-ftz][-sat], fp16, bf16, fp32",
                 [&](const std::string& v) { f.accum = v; });
  addValueOption(app, "--color", "FORMAT", "format of the colour channels (default: the --accum format)",
                 [&](const std::string& v) { f.color = v; });
  addValueOption(app, "--rounding", "MODE",
                 "nearest-even, nearest-away, toward-zero, toward-positive, toward-negative, stochastic[:SEED] "
                 "(default: nearest-even)",
                 [&](const std::string& v) { f.rounding = hw::parseRounding(v, "--rounding"); });
  addValueOption(app, "--policy", "NAME",
                 "blend arithmetic: exact, round-each, lavapipe, or compute (the compute backend: float32 "
                 "accumulation, one rounding to --accum) (default: exact)",
                 [&](const std::string& v) {
                   f.policyGiven = true;
                   f.computePolicy = v == "compute";
                   if (!f.computePolicy) f.policy = hw::parseArithmeticPolicy(v, "--policy");
                 });
  addValueOption(app, "--operator", "NAME",
                 "over-premultiplied, over-straight, under, additive (default: from --composite)",
                 [&](const std::string& v) { f.op = hw::parseBlendOperator(v, "--operator"); });
  addValueOption(app, "--table-format", "FORMAT", "precision of the footprint table entries (default: fp32)",
                 [&](const std::string& v) { f.tableFormat = v; });
  addValueOption(app, "--attenuation-format", "FORMAT", "precision of the (k/d)^2 factor of Eq. 12 (default: fp32)",
                 [&](const std::string& v) { f.attenuationFormat = v; });
  addValueOption(app, "--threads", "N", "worker threads (default: all)",
                 [&](const std::string& v) { f.threads = int(parseInteger(v, "--threads", 1, 256)); });
  addSwitch(app, "--compare-gpu", "also render on the Vulkan device and compare its read-back bit for bit (not advise)",
            f.compareGpu);
  addDeviceFlag(app, f.context, "for --compare-gpu");
  addValueOption(app, "--tolerance", "LSB", "advise: allowed error in steps of an 8-bit output (default: 1)",
                 [&](const std::string& v) {
                   f.tolerance = parseNumber(v, "--tolerance");
                   if (!(f.tolerance > 0.0)) throw UsageError("--tolerance is " + v + "; it must be positive");
                 });
  addEtFlags(app, f.et);
  addCounterFlags(app, f.counters);
  addAdviseStagesFlags(app, f.stagesAdvice);
  addSceneFlags(app, f.scene, {"FILE.exr", "write model minus reference as float RGBA"});
  addStageFlags(app, f.stages);
}

// hw models one backend at a time, and its policy says which: --backend compute is the compute
// policy (given alone it chooses it), --backend raster any other. Refuses the two disagreeing.
void checkBackendFlag(HwFlags& f) {
  if (!f.scene.backend) return;
  const bool compute = *f.scene.backend == Backend::Compute;
  if (compute && f.policyGiven && !f.computePolicy)
    throw UsageError("--backend compute is modelled by --policy compute alone (the compute backend has no blend "
                     "unit); drop --policy " + std::string(toString(f.policy)) + " or give --policy compute");
  if (!compute && f.computePolicy)
    throw UsageError("--policy compute models the compute backend; drop --backend raster, or choose another --policy");
  if (compute) f.computePolicy = true;
}

// Progress on stderr for runs longer than a second: one line, rewritten on a terminal.
class Progress {
 public:
  explicit Progress(std::string label) : label_(std::move(label)), tty_(isatty(2)) {}
  void tiles(std::size_t done, std::size_t total) {
    if (std::chrono::steady_clock::now() - start_ < std::chrono::seconds(1)) return;
    std::fprintf(stderr, tty_ ? "\r%s: %zu/%zu tiles" : "%s: %zu/%zu tiles\n", label_.c_str(), done, total);
    shown_ = true;
  }
  void step(const std::string& what) {
    std::fprintf(stderr, tty_ ? "\r%s: %-40s" : "%s: %s\n", label_.c_str(), what.c_str());
    shown_ = true;
  }
  ~Progress() {
    if (shown_ && tty_) std::fprintf(stderr, "\n");
  }

 private:
  std::string label_;
  bool tty_, shown_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

std::optional<TargetFormat> targetFormatFor(const hw::ChannelFormats& formats) {
  for (const hw::NumberFormat& f : formats)
    if (!(f == formats[0])) return std::nullopt;
  if (formats[0] == hw::unormFormat(8)) return TargetFormat::Rgba8;
  if (formats[0] == hw::unormFormat(16)) return TargetFormat::Rgba16;
  if (formats[0] == hw::binary16Format()) return TargetFormat::Rgba16f;
  if (formats[0] == hw::binary32Format()) return TargetFormat::Rgba32f;
  return std::nullopt;
}

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

int runModel(const HwFlags& f, const Scene& scene, hw::SplatUnitConfig config) {
  const hw::BlendOperator op = f.op.value_or(hw::blendOperatorFor(scene.composite));
  std::optional<TargetFormat> target;
  if (f.compareGpu) {
    target = targetFormatFor(config.formats);
    if (!target)
      throw Error("--compare-gpu needs one format for every channel that a Vulkan target has (unorm8, unorm16, fp16 "
                  "or fp32); the channels here are " + config.formats[0].name() + " and " + config.formats[3].name());
    if (op != hw::blendOperatorFor(scene.composite))
      throw Error(std::string("--compare-gpu: the engine blends ") + toString(hw::blendOperatorFor(scene.composite)) +
                  " for --composite " + toString(scene.composite) + ", not --operator " + toString(op));
  }
  checkEtFlags(f.et, op, f.computePolicy, f.compareGpu);
  // The device decides which splats are too wide for a point sprite and the grid it snaps to.
  std::unique_ptr<Context> ctx;
  RasterLimits device;
  if (target) {
    ctx = Context::create(f.context);
    device = rasterLimits(ctx->deviceName(), ctx->properties().limits.subPixelPrecisionBits, ctx->maxPointSize());
    if (f.subpixelBits && *f.subpixelBits != device.subpixelBits)
      throw Error("--subpixel-bits " + std::to_string(*f.subpixelBits) + " is not device \"" + ctx->deviceName() +
                  "\"'s " + std::to_string(device.subpixelBits) + ", which --compare-gpu models; drop --subpixel-bits");
    config.subpixelBits = device.subpixelBits;
    config.maxPointSize = device.maxPointSize;
  }
  const hw::DrawList list = hw::prepareDrawList(scene, f.scene.showK, config.maxPointSize);
  hw::SimulationResult result;
  hw::ComputeCounters computeCounters;  // what the compute backend counts: early termination's skips
  const auto simulateWith = [&](const hw::SplatUnitConfig& c, hw::ComputeCounters* counters = nullptr) {
    return f.computePolicy ? hw::simulateCompute(list, scene.kernel.type, c.formats[3], c, counters)
                           : hw::simulate(list, scene.kernel.type, op, c);
  };
  {
    Progress progress("psplat hw");
    config.progress = [&](std::size_t done, std::size_t total) { progress.tiles(done, total); };
    if (f.computePolicy) {
      if (!(config.formats[0] == config.formats[3]))
        throw Error("--policy compute writes one format to every channel; --color " + config.formats[0].name() +
                    " differs from --accum " + config.formats[3].name());
      if (f.op && op != hw::blendOperatorFor(scene.composite))
        throw Error(std::string("--policy compute composites as --composite says; drop --operator ") + toString(op));
    }
    result = simulateWith(config, &computeCounters);
  }
  const hw::ErrorMetrics error = hw::measureError(result);
  double nearestVanished = 0.0;
  for (double d : result.vanishedDepthOverK)
    if (nearestVanished == 0.0 || d < nearestVanished) nearestVanished = d;

  nlohmann::json stats = {
      {"scene", scene.name},
      {"width", scene.image.width},
      {"height", scene.image.height},
      {"aa", toString(scene.aa)},
      {"footprint", toString(scene.footprint)},
      {"kernel", toString(scene.kernel.type)},
      {"composite", toString(scene.composite)},
      {"operator", toString(op)},
      {"accum", config.formats[3].name()},
      {"color", config.formats[0].name()},
      {"rounding", hw::toString(config.rounding)},
      {"policy", f.computePolicy ? "compute" : toString(config.policy)},
      {"backend", f.computePolicy ? "compute" : "raster"},  // the backend the policy models
      {"lut_entries", config.lutEntries},
      {"table_format", config.tableFormat.name()},
      {"attenuation_format", config.attenuationFormat.name()},
      {"subpixel_bits", config.subpixelBits},
      {"k", result.k},
      {"splats_input", list.splatsInput},
      {"splats_drawn", result.splatsDrawn},
      {"model_fragments", result.modelFragments},
      {"reference_fragments", result.referenceFragments},
      {"tiles_touched", result.tilesTouched},
      {"tiles_total", result.tilesTotal},
      {"channels_computed", result.channelsComputed},
      {"max_abs_error", error.maxAbsError},
      {"max_error_lsb8", error.maxErrorLsb8()},
      {"rms_error", error.rmsError},
      {"psnr_db", number(error.psnrDb)},
      {"vanished_splats", error.vanishedSplats},
      {"vanished_nearest_depth_over_k", nearestVanished > 0.0 ? nlohmann::json(nearestVanished) : nlohmann::json(nullptr)},
  };
  std::printf("scene            %s (%ux%u, %zu splats drawn, k = %.4g)\n", scene.name.c_str(), scene.image.width,
              scene.image.height, result.splatsDrawn, result.k);
  std::printf("model            accum %s, color %s, %s, policy %s, %s\n", config.formats[3].name().c_str(),
              config.formats[0].name().c_str(), hw::toString(config.rounding).c_str(),
              f.computePolicy ? "compute" : toString(config.policy), toString(op));
  std::printf("max_abs_error    %.6g (%.3g steps of 8 bits)\n", error.maxAbsError, error.maxErrorLsb8());
  std::printf("rms_error        %.6g\n", error.rmsError);
  std::printf("psnr_db          %.2f\n", error.psnrDb);
  std::printf("vanished_splats  %zu", error.vanishedSplats);
  if (nearestVanished > 0.0) std::printf(" (nearest at d/k = %.3g)", nearestVanished);
  std::printf("\n");
  printEt(result, config, f.computePolicy);
  stats.update(etStats(result, config, f.computePolicy));

  if (target) {
    RenderOptions options;
    options.format = *target;
    options.lutEntries = config.lutEntries;
    options.showK = f.scene.showK;
    // The compute policy is the compute backend's arithmetic; the others model the rasterizer's.
    options.backend = f.computePolicy ? Backend::Compute : Backend::Raster;
    const RenderResult gpu = renderScene(*ctx, scene, options);
    noteWorkarounds(gpu.device, gpu.stats.workarounds);
    if (reportValidation(*ctx, "hw")) return 3;
    const hw::TargetComparison cmp =
        hw::compareWithReadback(result, gpu.image.raw, int(bytesPerPixel(*target) / 4), config.formats);
    stats["device"] = gpu.device;
    stats["target_format"] = toString(*target);
    stats["backend"] = toString(*options.backend);
    stats["device_subpixel_bits"] = device.subpixelBits;
    stats["device_max_point_size"] = device.maxPointSize;
    stats["gpu_mismatched_pixels"] = cmp.mismatchedPixels;
    stats["gpu_max_lsb_diff"] = cmp.maxLsbDiff;
    stats["workarounds"] = gpu.stats.workarounds;
    std::printf("device           %s (%s target, %d sub-pixel bits, points up to %g px)\n", gpu.device.c_str(),
                toString(*target), device.subpixelBits, double(device.maxPointSize));
    std::printf("gpu_mismatched_pixels %zu", cmp.mismatchedPixels);
    if (cmp.mismatchedPixels)
      std::printf(" (first at x = %zu, y = %zu)", cmp.firstMismatch % scene.image.width, cmp.firstMismatch / scene.image.width);
    std::printf("\ngpu_max_lsb_diff %llu\n", static_cast<unsigned long long>(cmp.maxLsbDiff));
  }
  if (f.counters.any())
    writeCounterOutputs(f.counters, {&list, scene.kernel.type, &config, &result, f.computePolicy,
                                     // the blend unit's early termination (--et-threshold) counts its own kills
                                     f.computePolicy ? computeCounters.skippedEvaluations : result.et.fragmentsKilledEt,
                                     scene.name, stats["policy"]},
                        stats);
  if (!f.scene.output.empty()) hw::writeErrorExr(f.scene.output, result);
  config.progress = nullptr;
  if (!f.scene.stats.empty()) addStageStats(config, result, simulateWith, stats);
  if (!f.scene.stats.empty()) writeTextFile(f.scene.stats, stats.dump(2) + "\n");
  return 0;
}

int runAdvise(const HwFlags& f, const Scene& scene, const hw::DrawList& list, const hw::SplatUnitConfig& config) {
  const hw::BlendOperator op = f.op.value_or(hw::blendOperatorFor(scene.composite));
  hw::Advice advice;
  {
    Progress progress("psplat hw advise");
    advice = hw::advise(list, scene.kernel.type, op, config, !f.color.empty(), f.tolerance,
                        [&](const hw::NumberFormat& format) { progress.step("trying " + format.name()); });
  }
  std::printf("scene %s, policy %s, %s, tolerance %.3g steps of an 8-bit output\n", scene.name.c_str(),
              toString(config.policy), hw::toString(config.rounding).c_str(), f.tolerance);
  std::printf("%-10s %-14s %5s %14s %12s %9s %9s\n", "family", "format", "bits", "max_error_lsb8", "rms_error", "psnr_db",
              "vanished");
  nlohmann::json rows = nlohmann::json::array();
  for (const hw::AdviceRow& r : advice.rows) {
    std::printf("%-10s %-14s %5d %14.4g %12.4g %9.2f %9zu%s\n", r.family.c_str(), r.format.name().c_str(), r.format.bits(),
                r.error.maxErrorLsb8(), r.error.rmsError, r.error.psnrDb, r.error.vanishedSplats,
                r.withinTolerance ? "  ok" : "");
    rows.push_back({{"family", r.family}, {"format", r.format.name()}, {"bits", r.format.bits()},
                    {"max_abs_error", r.error.maxAbsError}, {"max_error_lsb8", r.error.maxErrorLsb8()},
                    {"rms_error", r.error.rmsError}, {"psnr_db", number(r.error.psnrDb)},
                    {"vanished_splats", r.error.vanishedSplats}, {"within_tolerance", r.withinTolerance}});
  }
  auto required = [](int bits) { return bits ? nlohmann::json(bits) : nlohmann::json(nullptr); };
  std::printf("required_bits    unorm %s, minifloat %s\n",
              advice.requiredUnormBits ? (std::to_string(advice.requiredUnormBits) + " (" + advice.requiredUnorm + ")").c_str() : "none up to 24",
              advice.requiredMinifloatBits ? (std::to_string(advice.requiredMinifloatBits) + " (" + advice.requiredMinifloat + ")").c_str() : "none");
  if (!f.scene.stats.empty()) {
    const nlohmann::json stats = {
        {"scene", scene.name},
        {"policy", toString(config.policy)},
        {"rounding", hw::toString(config.rounding)},
        {"operator", toString(op)},
        {"tolerance_lsb8", f.tolerance},
        {"required_bits", {{"unorm", required(advice.requiredUnormBits)}, {"minifloat", required(advice.requiredMinifloatBits)}}},
        {"required_format", {{"unorm", advice.requiredUnorm}, {"minifloat", advice.requiredMinifloat}}},
        {"rows", rows},
    };
    writeTextFile(f.scene.stats, stats.dump(2) + "\n");
  }
  return 0;
}

}  // namespace

int runHw(int argc, char** argv) {
  HwFlags f;
  if (argc > 1 && std::string(argv[1]) == "advise") {
    f.advise = true;
    --argc, ++argv;  // argv[0] is now "advise", the command's own word
  }
  Command command(f.advise ? "hw advise" : "hw",
                  "usage: psplat hw SCENE --accum FORMAT [options]\n"
                  "       psplat hw advise SCENE [--tolerance LSB] [options]\n"
                  "       psplat hw advise SCENE --stages [--tolerance LSB] [--json] [options]",
                  "Renders SCENE through the hardware model and compares it with the float64 reference;\n"
                  "advise finds the fewest accumulation bits that keep SCENE within --tolerance; with --stages,\n"
                  "the fewest bits at every stage of the pipeline, and the stages SCENE does not need.");
  addHwFlags(command.app(), f);
  if (const auto done = command.parse(argc, argv, [&] {
        if (f.scene.scene.empty()) throw UsageError("no scene given");
        if (!f.advise && f.accum.empty()) throw UsageError("no --accum FORMAT given (e.g. --accum unorm8)");
        if (f.advise && f.compareGpu) throw UsageError("--compare-gpu applies to psplat hw, not to advise");
        if (f.advise && f.counters.any())
          throw UsageError("the work counters (--counters, --tile-heatmap, --trace, --cost-table) apply to psplat hw, "
                           "not to advise");
        if (!f.advise && (f.stagesAdvice.stages || f.stagesAdvice.json))
          throw UsageError(std::string(f.stagesAdvice.stages ? "--stages" : "--json") + " applies to psplat hw advise");
        if (f.stagesAdvice.json && !f.stagesAdvice.stages) throw UsageError("--json prints advise --stages' answer; give --stages");
        if (f.stagesAdvice.stages && (f.stages.given.size() > (f.stages.subpixelGiven() ? 1u : 0u) ||
                                      !f.et.firstEtFlag().empty() || !f.et.merge.empty()))
          throw UsageError("advise --stages searches every stage from its default; drop the stage and early-termination "
                           "options");
        if (f.stagesAdvice.stages && (!f.accum.empty() || !f.color.empty()))
          throw UsageError("advise --stages searches the accumulator itself; drop --accum and --color");
        checkBackendFlag(f);
        if (f.advise && f.policy == hw::ArithmeticPolicy::Lavapipe)
          throw UsageError("--policy lavapipe blends only lavapipe's four formats; advise sweeps formats");
        if (f.advise && f.computePolicy)
          throw UsageError(std::string(f.policyGiven ? "--policy compute" : "--backend compute (--policy compute)") +
                           " rounds only to the compute backend's four formats; advise sweeps formats");
      }))
    return *done;
  try {
    if (!f.scene.output.empty() &&
        (f.scene.output.size() < 5 || f.scene.output.compare(f.scene.output.size() - 4, 4, ".exr") != 0))
      throw Error(f.scene.output + ": the error image is OpenEXR; give it a .exr name");
    checkStatsPath(f.scene.stats);
    checkCounterFiles(f.counters);
    hw::SplatUnitConfig config;
    if (!f.accum.empty()) {
      const hw::NumberFormat accum = hw::parseNumberFormat(f.accum, "--accum");
      config.formats = {accum, accum, accum, accum};
    }
    if (!f.color.empty()) {
      const hw::NumberFormat color = hw::parseNumberFormat(f.color, "--color");
      config.formats[0] = config.formats[1] = config.formats[2] = color;
    }
    if (!f.tableFormat.empty()) config.tableFormat = hw::parseNumberFormat(f.tableFormat, "--table-format");
    if (!f.attenuationFormat.empty())
      config.attenuationFormat = hw::parseNumberFormat(f.attenuationFormat, "--attenuation-format");
    applyEtFlags(f.et, config);
    config.policy = f.policy;
    config.rounding = f.rounding.value_or(hw::Rounding{});
    config.roundingGiven = f.rounding.has_value();
    applyStageFlags(f.stages, config);
    if (f.stages.subpixelGiven()) f.subpixelBits = config.subpixelBits;
    config.subpixelBits = f.subpixelBits.value_or(8);
    checkStageFlags(config, f.compareGpu, f.scene.showK);
    config.threads = f.threads;
    if (f.scene.lutEntries) config.lutEntries = f.scene.lutEntries;
    const Scene scene = loadSceneWithFlags(f.scene);
    // A scene file's "backend": "compute" chooses the compute policy where no --policy does.
    if (scene.backend == Backend::Compute && !f.policyGiven) f.computePolicy = true;
    if (f.advise && f.computePolicy)
      throw Error(scene.name + " asks for the compute backend, which --policy compute models and advise cannot "
                  "sweep; give --backend raster or another --policy");
    if (!f.advise) return runModel(f, scene, config);
    if (f.stagesAdvice.stages)
      return runAdviseStages(scene, hw::prepareDrawList(scene, f.scene.showK, config.maxPointSize),
                             f.op.value_or(hw::blendOperatorFor(scene.composite)), config, f.tolerance,
                             f.stagesAdvice.json, f.scene.stats);
    return runAdvise(f, scene, hw::prepareDrawList(scene, f.scene.showK, config.maxPointSize), config);
  } catch (const Error& e) {
    return command.failed(e);
  }
}

}  // namespace psplat::cli

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/bench.h"
#include "app/cli/commands.h"
#include "app/cli/engine_flags.h"
#include "app/image_io.h"
#include "model/error.h"

namespace psplat::cli {

int runBench(int argc, char** argv) {
  std::vector<double> counts{100000, 400000, 1000000}, diameters{2, 4, 8};
  std::optional<ImageSize> sizeFlag;
  TargetFormat format = TargetFormat::Rgba8;
  std::optional<Composite> compositeFlag;
  std::vector<AAMode> schemes;  // empty: not given (none, or --scene's own)
  std::vector<FootprintMode> mappings;
  std::vector<Backend> backends;  // empty: not given (raster, or --scene's own)
  int tileSize = 0, binWidth = 0;
  std::vector<int> binSizes;  // empty: not given (the device's)
  std::optional<KernelType> kernelFlag;
  int repeat = 5;
  std::string jsonPath, scenePath;
  ContextOptions contextOptions = contextOptionsFromEnvironment();
  Command command("bench", "usage: psplat bench [options]",
                  "Renders N random splats of a given footprint diameter and reports splats/s and fragments/s\n"
                  "(fragments shaded: each point sprite's covered square), next to the device's blended-fill\n"
                  "rate on the same target (full-target triangles, constant colour, the same 'over' blend).\n"
                  "Each frame is prepared (cull, sort, upload) and submitted on its own; the table gives the\n"
                  "median over --repeat frames after one warm-up frame. 'peak MB' is the process's peak resident\n"
                  "memory during the case, its scene included (Linux; n/a elsewhere).");
  CLI::App& app = command.app();
  startGroup(app, "Bench options");
  addValueOption(app, "--splats", "N,N,...", "splat counts (default: 100000,400000,1000000)",
                 [&](const std::string& v) { counts = parseNumberList(v, "--splats", 1, 5e7); });
  addValueOption(app, "--diameters", "D,D,...", "footprint diameters in pixels (default: 2,4,8)",
                 [&](const std::string& v) { diameters = parseNumberList(v, "--diameters", 0.01, 1024); });
  addValueOption(app, "--repeat", "N", "frames timed per case (default: 5)",
                 [&](const std::string& v) { repeat = int(parseInteger(v, "--repeat", 1, 1000)); });
  addValueOption(app, "--json", "FILE", "also write the results as JSON",
                 [&](const std::string& v) { jsonPath = v; });
  addValueOption(app, "--scene", "SCENE",
                 "time this scene (a scene file, data file or built-in) instead of random splats: its image "
                 "size, camera and render options, unless --size, --aa, --footprint, --kernel or --composite "
                 "are given; --splats and --diameters do not apply",
                 [&](const std::string& v) { scenePath = v; });
  startGroup(app, "Scene options");
  addSizeFlag(app, sizeFlag, "512x512");
  addAAFlag(app, schemes, "none");
  addFootprintFlag(app, mappings, "plane");
  addKernelFlag(app, kernelFlag, "gaussian");
  addCompositeFlag(app, compositeFlag, "over; over also sorts, timed separately as prepare");
  addBackendFlag(app, backends, "raster");
  addValueOption(app, "--tile", "N", "compute backend: tile side in pixels (default: 8)",
                 [&](const std::string& v) { tileSize = int(parseInteger(v, "--tile", 1, 32)); });
  addValueOption(app, "--bin-width", "W",
                 "compute backend: bin width in pixels, 8, 4 or 2; its height is the bin's pixels / W (default: "
                 "4 in bins of 8 or 16 pixels, 8 in bins of 32 or 64)",
                 [&](const std::string& v) {
                   binWidth = int(parseInteger(v, "--bin-width", 2, 8));
                   if (binWidth != 2 && binWidth != 4 && binWidth != 8)
                     throw UsageError("--bin-width is " + v + "; it must be 8, 4 or 2");
                 });
  addBinPixelsFlag(app, binSizes);
  bool layers = false;
  addSwitch(app, "--layers",
            "also draw the depth, normal and id layers in every timed frame (both backends; rows 'name +layers')", layers);
  addEngineFlags(app, format, contextOptions);
  if (const auto done = command.parse(argc, argv)) return *done;

  try {
    // --scene: the scene's own size and render options stand where no flag overrides them.
    std::optional<Scene> timedScene;
    if (!scenePath.empty()) {
      SceneFlags flags;
      flags.scene = scenePath;
      flags.size = sizeFlag;
      timedScene = loadSceneWithFlags(flags);
      if (timedScene->splats.empty()) throw Error(scenePath + ": the scene has no splats to time");
      if (schemes.empty()) schemes = {timedScene->aa};
      if (mappings.empty()) mappings = {timedScene->footprint};
      if (!kernelFlag) kernelFlag = timedScene->kernel.type;
      if (!compositeFlag) compositeFlag = timedScene->composite;
      if (backends.empty()) backends = {timedScene->backend};
      sizeFlag = timedScene->image;
      counts = {double(timedScene->splats.size())};
      diameters = {0.0};
    }
    if (schemes.empty()) schemes = {AAMode::None};
    if (mappings.empty()) mappings = {FootprintMode::Plane};
    if (backends.empty()) backends = {Backend::Raster};
    if (binSizes.empty()) binSizes = {0};
    // The cases of one scene side by side: each backend, the compute backend at each bin size.
    std::vector<std::pair<Backend, int>> runs;
    for (Backend backend : backends)
      if (backend == Backend::Raster) runs.push_back({backend, 0});
      else for (int pixels : binSizes) runs.push_back({backend, pixels});
    const ImageSize size = sizeFlag.value_or(ImageSize{512, 512});
    const Composite composite = compositeFlag.value_or(Composite::Over);
    const KernelType kernel = kernelFlag.value_or(KernelType::Gaussian);
    auto sceneFor = [&](double count, double diameter) {
      return timedScene ? *timedScene : makeBenchScene(std::size_t(count), diameter, size, 1);
    };
    auto ctx = Context::create(contextOptions);
    if (std::find(backends.begin(), backends.end(), Backend::Raster) != backends.end())
      noteWorkarounds(ctx->deviceName(), rasterWorkarounds(ctx->deviceName()));
    nlohmann::json results = nlohmann::json::array();
    // An untimed first case: the first renderer of a process runs markedly slower on llvmpipe
    // (measured: 200K splats at 219 ms a frame first, 43 ms for 150K after).
    RenderSettings settings;
    settings.composite = composite;
    settings.kernel = kernel;
    settings.aa = schemes.front();
    settings.footprint = mappings.front();
    settings.tileSize = tileSize;
    settings.binWidth = binWidth;
    settings.layers = layers;
    for (const auto& [backend, pixels] : runs) {  // each case's pipelines compile outside the timing
      settings.backend = backend;
      settings.binPixels = pixels;
      measureSplats(*ctx, sceneFor(counts.front(), diameters.front()), settings, format, 1);
    }
    const FillThroughput fill = measureFill(*ctx, format, {size.width, size.height}, 20 * repeat);
    std::printf("device: %s (subgroup size %u), target %ux%u %s, composite %s, kernel %s, %d timed frames per "
                "case%s%s\n\n",
                ctx->deviceName().c_str(), ctx->subgroupSize(), size.width, size.height, toString(format),
                toString(composite), toString(kernel), repeat, timedScene ? ", scene " : "", timedScene ? timedScene->name.c_str() : "");
    std::printf("| backend | aa | footprint | splats | diameter px | prepare ms | draw ms | Msplats/s | Mfragments/s | of fill rate | peak MB |\n");
    std::printf("|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    const std::size_t cases = schemes.size() * mappings.size() * counts.size() * diameters.size() * runs.size();
    std::size_t done = 0;
    for (AAMode aa : schemes)
      for (FootprintMode mapping : mappings)
        for (double count : counts)
          for (double diameter : diameters) {
            // The backends side by side on the same splats, in one run.
            for (const auto& [backend, pixels] : runs) {
              ++done;
              if (timedScene)
                std::fprintf(stderr, "psplat bench: case %zu of %zu: %s %s %s, %s...\n", done, cases, toString(backend),
                             toString(aa), toString(mapping), timedScene->name.c_str());
              else
                std::fprintf(stderr, "psplat bench: case %zu of %zu: %s %s %s, %.0f splats of %g px...\n", done, cases,
                             toString(backend), toString(aa), toString(mapping), count, diameter);
              settings.aa = aa;
              settings.footprint = mapping;
              settings.backend = backend;
              settings.binPixels = pixels;
              // The case's peak resident memory: the previous case's scene and renderer are gone,
              // and this case's scene is made after the reset, so the peak holds it.
              PeakResidentMemory peak;
              peak.reset();
              SplatThroughput t;
              {
                const Scene scene = sceneFor(count, diameter);
                t = measureSplats(*ctx, scene, settings, format, repeat);
              }
              const std::optional<std::uint64_t> peakBytes = peak.bytes();
              const std::string peakMB = peakBytes ? std::to_string(std::llround(*peakBytes * 1e-6)) : "n/a";
              // The compute backend's row names its bins: "compute 4x2".
              const std::string bins = std::to_string(t.binWidth) + "x" + std::to_string(t.binHeight);
              const std::string name =
                  (backend == Backend::Compute ? "compute " + bins : std::string(toString(backend))) + (layers ? " +layers" : "");
              nlohmann::json row = {{"backend", toString(backend)}, {"aa", toString(aa)}, {"footprint", toString(mapping)},
                                    {"splats", count}, {"prepare_ms", t.prepareMs}, {"draw_ms", t.drawMs},
                                    {"frame_ms", t.frameMs}, {"splats_per_s", t.splatsPerSecond}, {"layers", layers}};
              row["peak_rss_bytes"] = peakBytes ? nlohmann::json(*peakBytes) : nlohmann::json(nullptr);
              if (backend == Backend::Compute) {
                row["prepare_stages_ms"] = {{"order", t.orderMs}, {"setup", t.setupMs}, {"bin", t.binMs}};
                row["bin"] = bins;
                row["list_entries"] = t.listEntries;
                row["pixel_evaluations"] = t.pixelEvaluations;
              }
              if (timedScene) {
                // A scene's footprints have no one diameter: no fragment count.
                std::printf("| %s | %s | %s | %.0f | scene | %.1f | %.1f | %.2f | | | %s |\n", name.c_str(),
                            toString(aa), toString(mapping), count, t.prepareMs, t.drawMs, t.splatsPerSecond * 1e-6,
                            peakMB.c_str());
              } else {
                std::printf("| %s | %s | %s | %.0f | %g | %.1f | %.1f | %.2f | %.1f | %.1f%% | %s |\n", name.c_str(),
                            toString(aa), toString(mapping), count, diameter, t.prepareMs, t.drawMs,
                            t.splatsPerSecond * 1e-6, t.fragmentsPerSecond * 1e-6,
                            100.0 * t.fragmentsPerSecond / fill.fragmentsPerSecond, peakMB.c_str());
                row["diameter_px"] = diameter;
                row["fragments_per_s"] = t.fragmentsPerSecond;
              }
              std::fflush(stdout);
              results.push_back(row);
            }
          }
    std::printf("| raster | | blended fill (baseline) | | full target | | %.2f | | %.1f | 100%% | |\n", fill.drawMs,
                fill.fragmentsPerSecond * 1e-6);
    if (reportValidation(*ctx, "bench")) return 3;
    if (!jsonPath.empty()) {
      nlohmann::json doc = {{"device", ctx->deviceName()}, {"subgroup_size", ctx->subgroupSize()},
                            {"width", size.width}, {"height", size.height},
                            {"format", toString(format)}, {"composite", toString(composite)}, {"kernel", toString(kernel)},
                            {"repeat", repeat},
                            {"fill_fragments_per_s", fill.fragmentsPerSecond}, {"cases", results}};
      if (timedScene) doc["scene"] = timedScene->name;
      writeTextFile(jsonPath, doc.dump(2) + "\n");
    }
    return 0;
  } catch (const Error& e) {
    return command.failed(e);
  }
}

}  // namespace psplat::cli

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/bench.h"
#include "engine/cli/commands.h"
#include "engine/cli/engine_flags.h"
#include "engine/image_io.h"

namespace psplat::cli {

int runBench(int argc, char** argv) {
  std::vector<double> counts{100000, 400000, 1000000}, diameters{2, 4, 8};
  std::optional<ImageSize> sizeFlag;
  TargetFormat format = TargetFormat::Rgba8;
  std::optional<Composite> compositeFlag;
  std::vector<AAMode> schemes{AAMode::None};
  std::vector<FootprintMode> mappings{FootprintMode::Plane};
  std::vector<Backend> backends{Backend::Raster};
  int tileSize = 0;
  std::optional<KernelType> kernelFlag;
  int repeat = 5;
  std::string jsonPath;
  ContextOptions contextOptions = contextOptionsFromEnvironment();
  Command command("bench", "usage: psplat bench [options]",
                  "Renders N random splats of a given footprint diameter and reports splats/s and fragments/s\n"
                  "(fragments shaded: each point sprite's covered square), next to the device's blended-fill\n"
                  "rate on the same target (full-target triangles, constant colour, the same 'over' blend).\n"
                  "Each frame is prepared (cull, sort, upload) and submitted on its own; the table gives the\n"
                  "median over --repeat frames after one warm-up frame.");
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
  startGroup(app, "Scene options");
  addSizeFlag(app, sizeFlag, "512x512");
  addAAFlag(app, schemes, "none");
  addFootprintFlag(app, mappings, "plane");
  addKernelFlag(app, kernelFlag, "gaussian");
  addCompositeFlag(app, compositeFlag, "over; over also sorts, timed separately as prepare");
  addBackendFlag(app, backends, "raster");
  addValueOption(app, "--tile", "N", "compute backend: tile side in pixels (default: 8)",
                 [&](const std::string& v) { tileSize = int(parseInteger(v, "--tile", 1, 32)); });
  addEngineFlags(app, format, contextOptions);
  if (const auto done = command.parse(argc, argv)) return *done;
  const ImageSize size = sizeFlag.value_or(ImageSize{512, 512});
  const Composite composite = compositeFlag.value_or(Composite::Over);
  const KernelType kernel = kernelFlag.value_or(KernelType::Gaussian);

  try {
    auto ctx = Context::create(contextOptions);
    nlohmann::json results = nlohmann::json::array();
    // An untimed first case: the first renderer of a process runs markedly slower on llvmpipe
    // (measured: 200K splats at 219 ms a frame first, 43 ms for 150K after).
    RenderSettings settings;
    settings.composite = composite;
    settings.kernel = kernel;
    settings.aa = schemes.front();
    settings.footprint = mappings.front();
    settings.tileSize = tileSize;
    for (Backend backend : backends) {  // each backend's pipelines compile outside the timing
      settings.backend = backend;
      measureSplats(*ctx, makeBenchScene(std::size_t(counts.front()), diameters.front(), size, 1), settings, format, 1);
    }
    const FillThroughput fill = measureFill(*ctx, format, {size.width, size.height}, 20 * repeat);
    std::printf("device: %s, target %ux%u %s, composite %s, kernel %s, %d timed frames per case\n\n",
                ctx->deviceName().c_str(), size.width, size.height, toString(format), toString(composite),
                toString(kernel), repeat);
    std::printf("| backend | aa | footprint | splats | diameter px | prepare ms | draw ms | Msplats/s | Mfragments/s | of fill rate |\n");
    std::printf("|---|---|---|---:|---:|---:|---:|---:|---:|---:|\n");
    const std::size_t cases = schemes.size() * mappings.size() * counts.size() * diameters.size() * backends.size();
    std::size_t done = 0;
    for (AAMode aa : schemes)
      for (FootprintMode mapping : mappings)
        for (double count : counts)
          for (double diameter : diameters) {
            // The backends side by side on one scene, in one run.
            const Scene scene = makeBenchScene(std::size_t(count), diameter, size, 1);
            for (Backend backend : backends) {
              std::fprintf(stderr, "psplat bench: case %zu of %zu: %s %s %s, %.0f splats of %g px...\n", ++done, cases,
                           toString(backend), toString(aa), toString(mapping), count, diameter);
              settings.aa = aa;
              settings.footprint = mapping;
              settings.backend = backend;
              const SplatThroughput t = measureSplats(*ctx, scene, settings, format, repeat);
              std::printf("| %s | %s | %s | %.0f | %g | %.1f | %.1f | %.2f | %.1f | %.1f%% |\n", toString(backend),
                          toString(aa), toString(mapping), count, diameter, t.prepareMs, t.drawMs,
                          t.splatsPerSecond * 1e-6, t.fragmentsPerSecond * 1e-6,
                          100.0 * t.fragmentsPerSecond / fill.fragmentsPerSecond);
              std::fflush(stdout);
              results.push_back({{"backend", toString(backend)}, {"aa", toString(aa)}, {"footprint", toString(mapping)},
                                 {"splats", count}, {"diameter_px", diameter}, {"prepare_ms", t.prepareMs},
                                 {"draw_ms", t.drawMs}, {"splats_per_s", t.splatsPerSecond},
                                 {"fragments_per_s", t.fragmentsPerSecond}});
            }
          }
    std::printf("| raster | | blended fill (baseline) | | full target | | %.2f | | %.1f | 100%% |\n", fill.drawMs,
                fill.fragmentsPerSecond * 1e-6);
    if (reportValidation(*ctx, "bench")) return 3;
    if (!jsonPath.empty()) {
      nlohmann::json doc = {{"device", ctx->deviceName()}, {"width", size.width}, {"height", size.height},
                            {"format", toString(format)}, {"composite", toString(composite)}, {"kernel", toString(kernel)},
                            {"repeat", repeat},
                            {"fill_fragments_per_s", fill.fragmentsPerSecond}, {"cases", results}};
      writeTextFile(jsonPath, doc.dump(2) + "\n");
    }
    return 0;
  } catch (const Error& e) {
    std::fprintf(stderr, "psplat bench: %s\n", e.what());
    return 1;
  }
}

}  // namespace psplat::cli

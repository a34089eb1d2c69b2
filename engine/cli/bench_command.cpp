#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/bench.h"
#include "engine/cli/commands.h"
#include "engine/cli/engine_flags.h"
#include "engine/image_io.h"

namespace psplat::cli {
namespace {

const char* kBenchHelp =
    "usage: psplat bench [options]\n"
    "\n"
    "Renders N random splats of a given footprint diameter and reports splats/s and fragments/s\n"
    "(fragments shaded: each point sprite's covered square), next to the device's blended-fill\n"
    "rate on the same target (full-target triangles, constant colour, the same 'over' blend).\n"
    "Each frame is prepared (cull, sort, upload) and submitted on its own; the table gives the\n"
    "median over --repeat frames after one warm-up frame.\n"
    "\n"
    "  --splats N,N,...       splat counts (default 100000,400000,1000000)\n"
    "  --diameters D,D,...    footprint diameters in pixels (default 2,4,8)\n"
    "  --size WxH             target size (default 512x512)\n"
    "  --format FORMAT        rgba8|rgba16|rgba16f|rgba32f (default rgba8)\n"
    "  --composite over|xray  blend (default over; over also sorts, timed separately as prepare)\n"
    "  --aa S,S,...           anti-aliasing schemes to time: none, swan, ewa, mip (default none)\n"
    "  --footprint M,M,...    footprint mappings to time: plane, ray, exact (default plane)\n"
    "  --kernel gaussian|cubic  reconstruction kernel (default gaussian)\n"
    "  --repeat N             frames timed per case (default 5)\n"
    "  --device NAME          Vulkan device whose name contains NAME\n"
    "  --json FILE            also write the results as JSON\n"
    "  -h, --help             this text\n";

std::vector<double> parseList(const std::string& text, const std::string& flag, double min, double max) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    const double v = parseNumber(item, flag);
    if (v < min || v > max)
      throw UsageError(flag + " value " + item + " must lie in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
    values.push_back(v);
  }
  if (values.empty()) throw UsageError(flag + " needs at least one value");
  return values;
}

template <class T>
std::vector<T> parseNames(const std::string& text, const std::string& flag, T (*parse)(const std::string&, const std::string&)) {
  std::vector<T> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) values.push_back(parse(item, flag));
  if (values.empty()) throw UsageError(flag + " needs at least one value");
  return values;
}

}  // namespace

int runBench(int argc, char** argv) {
  std::vector<double> counts{100000, 400000, 1000000}, diameters{2, 4, 8};
  ImageSize size{512, 512};
  TargetFormat format = TargetFormat::Rgba8;
  Composite composite = Composite::Over;
  std::vector<AAMode> schemes{AAMode::None};
  std::vector<FootprintMode> mappings{FootprintMode::Plane};
  KernelType kernel = KernelType::Gaussian;
  int repeat = 5;
  std::string jsonPath;
  ContextOptions contextOptions = contextOptionsFromEnvironment();
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string arg = argv[i];
      if (arg == "-h" || arg == "--help") {
        std::fputs(kBenchHelp, stdout);
        return 0;
      }
      if (i + 1 >= argc) throw UsageError(arg.rfind("--", 0) == 0 ? arg + " needs a value" : "unknown argument " + arg);
      const std::string value = argv[++i];
      try {
        if (arg == "--splats") counts = parseList(value, arg, 1, 5e7);
        else if (arg == "--diameters") diameters = parseList(value, arg, 0.01, 1024);
        else if (arg == "--size") size = parseSize(value, arg);
        else if (arg == "--format") format = parseTargetFormat(value, arg);
        else if (arg == "--composite") composite = parseComposite(value, arg);
        else if (arg == "--aa") schemes = parseNames(value, arg, parseAAMode);
        else if (arg == "--footprint") mappings = parseNames(value, arg, parseFootprintMode);
        else if (arg == "--kernel") kernel = parseKernelType(value, arg);
        else if (arg == "--repeat") repeat = int(parseInteger(value, arg, 1, 1000));
        else if (arg == "--device") contextOptions.deviceName = value;
        else if (arg == "--json") jsonPath = value;
        else throw UsageError("unknown option " + arg);
      } catch (const UsageError&) {
        throw;
      } catch (const Error& e) {
        throw UsageError(e.what());
      }
    }
  } catch (const UsageError& e) {
    std::fprintf(stderr, "psplat bench: %s (see psplat bench --help)\n", e.what());
    return 2;
  }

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
    measureSplats(*ctx, makeBenchScene(std::size_t(counts.front()), diameters.front(), size, 1), settings, format, 1);
    const FillThroughput fill = measureFill(*ctx, format, {size.width, size.height}, 20 * repeat);
    std::printf("device: %s, target %ux%u %s, composite %s, kernel %s, %d timed frames per case\n\n",
                ctx->deviceName().c_str(), size.width, size.height, toString(format), toString(composite),
                toString(kernel), repeat);
    std::printf("| aa | footprint | splats | diameter px | prepare ms | draw ms | Msplats/s | Mfragments/s | of fill rate |\n");
    std::printf("|---|---|---:|---:|---:|---:|---:|---:|---:|\n");
    const std::size_t cases = schemes.size() * mappings.size() * counts.size() * diameters.size();
    std::size_t done = 0;
    for (AAMode aa : schemes)
      for (FootprintMode mapping : mappings)
        for (double count : counts)
          for (double diameter : diameters) {
            std::fprintf(stderr, "psplat bench: case %zu of %zu: %s %s, %.0f splats of %g px...\n", ++done, cases,
                         toString(aa), toString(mapping), count, diameter);
            const Scene scene = makeBenchScene(std::size_t(count), diameter, size, 1);
            settings.aa = aa;
            settings.footprint = mapping;
            const SplatThroughput t = measureSplats(*ctx, scene, settings, format, repeat);
            std::printf("| %s | %s | %.0f | %g | %.1f | %.1f | %.2f | %.1f | %.1f%% |\n", toString(aa), toString(mapping),
                        count, diameter, t.prepareMs, t.drawMs, t.splatsPerSecond * 1e-6, t.fragmentsPerSecond * 1e-6,
                        100.0 * t.fragmentsPerSecond / fill.fragmentsPerSecond);
            std::fflush(stdout);
            results.push_back({{"aa", toString(aa)}, {"footprint", toString(mapping)}, {"splats", count},
                               {"diameter_px", diameter}, {"prepare_ms", t.prepareMs}, {"draw_ms", t.drawMs},
                               {"splats_per_s", t.splatsPerSecond}, {"fragments_per_s", t.fragmentsPerSecond}});
          }
    std::printf("| | blended fill (baseline) | | full target | | %.2f | | %.1f | 100%% |\n", fill.drawMs,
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

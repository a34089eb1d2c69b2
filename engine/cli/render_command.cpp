#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "engine/cli/commands.h"
#include "engine/cli/engine_flags.h"
#include "engine/image_io.h"
#include "engine/render.h"

namespace psplat::cli {
namespace {

const char* kRenderUsage =
    "usage: psplat render SCENE [options] -o OUT.png|OUT.exr\n"
    "\n"
    "Renders SCENE with the paper's splat primitive and writes an 8-bit PNG (RGB over black) or a\n"
    "float OpenEXR (linear, premultiplied RGBA). Options override the scene file.\n"
    "\n";

const char* kHelpOption = "  -h, --help             this text\n";

}  // namespace

int runRender(int argc, char** argv) {
  SceneFlags flags;
  TargetFormat format = TargetFormat::Rgba8;
  ContextOptions contextOptions = contextOptionsFromEnvironment();
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string arg = argv[i];
      if (arg == "-h" || arg == "--help") {
        std::printf("%s%s%s%s", kRenderUsage, sceneFlagsHelp(), engineFlagsHelp(), kHelpOption);
        return 0;
      }
      if (parseSceneFlag(argc, argv, i, flags)) continue;
      if (parseEngineFlag(argc, argv, i, format, contextOptions)) continue;
      throw UsageError("unknown option " + arg);
    }
    if (flags.scene.empty()) throw UsageError("no scene given");
    if (flags.output.empty()) throw UsageError("no output file given (-o OUT.png or -o OUT.exr)");
  } catch (const UsageError& e) {
    std::fprintf(stderr, "psplat render: %s (see psplat render --help)\n", e.what());
    return 2;
  }

  try {
    checkImagePath(flags.output);
    if (!flags.stats.empty() &&
        (flags.stats.size() < 5 || flags.stats.compare(flags.stats.size() - 5, 5, ".json") != 0))
      throw Error(flags.stats + ": the stats file is JSON; give it a .json name");
    const Scene scene = loadSceneWithFlags(flags);
    const RenderOptions options = renderOptionsFrom(flags, format);

    auto ctx = Context::create(contextOptions);
    const RenderResult result = renderScene(*ctx, scene, options);
    if (reportValidation(*ctx, "render")) return 3;
    writeImage(flags.output, result.image);
    if (!flags.stats.empty()) {
      nlohmann::json stats = {
          {"scene", scene.name},
          {"device", result.device},
          {"width", scene.image.width},
          {"height", scene.image.height},
          {"splats_input", result.stats.splatsInput},
          {"splats_drawn", result.stats.splatsDrawn},
          {"splats_point_path", result.stats.pointPath},
          {"splats_quad_path", result.stats.quadPath},
          {"k", result.stats.k},
          {"focal_px", result.stats.focalPx},
          {"spacing", scene.spacing},
          {"kernel_radius", scene.kernel.radius},
          {"aa", toString(result.settings.aa)},
          {"footprint", toString(result.settings.footprint)},
          {"kernel", toString(result.settings.kernel)},
          {"composite", toString(result.settings.composite)},
          {"format", toString(options.format)},
          {"lut_entries", result.settings.lutEntries},
          {"render_ms", result.renderMs},
          {"prepare_ms", result.stats.prepareMs},
          {"gpu_ms", result.timings.gpuMs},
          {"readback_ms", result.timings.readbackMs},
      };
      writeTextFile(flags.stats, stats.dump(2) + "\n");
    }
    return 0;
  } catch (const Error& e) {
    std::fprintf(stderr, "psplat render: %s\n", e.what());
    return 1;
  }
}

}  // namespace psplat::cli

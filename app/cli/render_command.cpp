#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "app/cli/engine_flags.h"
#include "app/image_io.h"
#include "app/render.h"
#include "model/error.h"

namespace psplat::cli {

int runRender(int argc, char** argv) {
  SceneFlags flags;
  TargetFormat format = TargetFormat::Rgba8;
  ContextOptions contextOptions = contextOptionsFromEnvironment();
  int binPixels = 0;
  Command command("render", "usage: psplat render SCENE [options] -o OUT.png|OUT.exr",
                  "Renders SCENE with the paper's splat primitive and writes an 8-bit PNG (RGB over black) or a\n"
                  "float OpenEXR (linear, premultiplied RGBA). Options override the scene file.");
  addSceneFlags(command.app(), flags, {"FILE", "image to write, OUT.png or OUT.exr"});
  addEngineFlags(command.app(), format, contextOptions);
  addBinPixelsFlag(command.app(), binPixels);
  if (const auto done = command.parse(argc, argv, [&] {
        if (flags.scene.empty()) throw UsageError("no scene given");
        if (flags.output.empty()) throw UsageError("no output file given (-o OUT.png or -o OUT.exr)");
      }))
    return *done;

  try {
    checkImagePath(flags.output);
    if (!flags.stats.empty() &&
        (flags.stats.size() < 5 || flags.stats.compare(flags.stats.size() - 5, 5, ".json") != 0))
      throw Error(flags.stats + ": the stats file is JSON; give it a .json name");
    const Scene scene = loadSceneWithFlags(flags);
    RenderOptions options = renderOptionsFrom(flags, format);
    options.binPixels = binPixels;

    auto ctx = Context::create(contextOptions);
    const RenderResult result = renderScene(*ctx, scene, options);
    noteWorkarounds(result.device, result.stats.workarounds);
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
          {"backend", toString(result.settings.backend)},
          {"tiles", result.stats.tiles},
          {"tile_entries", result.stats.tileEntries},
          {"pixel_evaluations", result.stats.pixelEvaluations},
          {"skipped_evaluations", result.stats.skippedEvaluations},
          {"format", toString(options.format)},
          {"lut_entries", result.settings.lutEntries},
          {"render_ms", result.renderMs},
          {"prepare_ms", result.stats.prepareMs},
          {"gpu_ms", result.timings.gpuMs},
          {"readback_ms", result.timings.readbackMs},
          {"workarounds", result.stats.workarounds},
      };
      if (result.settings.backend == Backend::Compute)
        stats["bin"] = std::to_string(result.stats.binWidth) + "x" + std::to_string(result.stats.binHeight);
      writeTextFile(flags.stats, stats.dump(2) + "\n");
    }
    return 0;
  } catch (const Error& e) {
    return command.failed(e);
  }
}

}  // namespace psplat::cli

#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "app/cli/engine_flags.h"
#include "app/flythrough.h"
#include "app/image_io.h"
#include "app/viewer/camera_path.h"
#include "model/error.h"

namespace psplat::cli {

int runFlythrough(int argc, char** argv) {
  SceneFlags flags;
  TargetFormat format = TargetFormat::Rgba8;
  FlythroughPath path;
  long column = -1, rowBegin = -1, rowEnd = -1;
  int scale = 5;
  std::string cameraPathFile;
  bool framesGiven = false, stepGiven = false;
  ContextOptions contextOptions = contextOptionsFromEnvironment();
  Command command("flythrough", "usage: psplat flythrough SCENE [options] -o STRIP.png|STRIP.exr",
                  "The paper's Fig. 9 and 11: moves the camera by --step every frame, cuts one pixel column\n"
                  "from each frame and lays the columns side by side (time runs left to right), each pixel\n"
                  "enlarged to a --scale x --scale block. --stats reports temporal_variation, the mean change\n"
                  "of a pixel from one frame to the next: flicker.");
  CLI::App& app = command.app();
  addSceneFlags(app, flags, {"FILE", "strip image to write, STRIP.png or STRIP.exr"});
  addEngineFlags(app, format, contextOptions);
  startGroup(app, "Fly-through options");
  addValueOption(app, "--frames", "N", "frames (default: 60)",
                 [&](const std::string& v) {
                   path.frames = int(parseInteger(v, "--frames", 2, 100000));
                   framesGiven = true;
                 });
  addValueOption(app, "--step", "x,y,z", "camera motion per frame (default: 0,0,0.25)",
                 [&](const std::string& v) {
                   path.step = parseVec3(v, "--step");
                   stepGiven = true;
                 });
  addValueOption(app, "--camera-path", "FILE",
                 "one camera a frame from a camera path file (psplat view --record writes one), instead of --step",
                 [&](const std::string& v) { cameraPathFile = v; });
  addValueOption(app, "--column", "X", "image column to cut (default: the middle)",
                 [&](const std::string& v) { column = parseInteger(v, "--column", 0, 16383); });
  addValueOption(app, "--rows", "A:B", "rows [A, B) of that column (default: 50 rows around the middle)",
                 [&](const std::string& v) {
                   const auto colon = v.find(':');
                   if (colon == std::string::npos) throw UsageError("--rows expects A:B, got \"" + v + "\"");
                   rowBegin = parseInteger(v.substr(0, colon), "--rows", 0, 16384);
                   rowEnd = parseInteger(v.substr(colon + 1), "--rows", 0, 16384);
                 });
  addValueOption(app, "--scale", "N", "enlargement of each pixel (default: 5, as the paper)",
                 [&](const std::string& v) { scale = int(parseInteger(v, "--scale", 1, 64)); });
  if (const auto done = command.parse(argc, argv, [&] {
        if (flags.scene.empty()) throw UsageError("no scene given");
        if (flags.output.empty()) throw UsageError("no output file given (-o STRIP.png)");
        if (!cameraPathFile.empty() && (framesGiven || stepGiven))
          throw UsageError("--camera-path gives every frame's camera; it cannot be given with --frames or --step");
      }))
    return *done;
  try {
    checkImagePath(flags.output);
    const Scene scene = loadSceneWithFlags(flags);
    const RenderOptions options = renderOptionsFrom(flags, format);
    if (!cameraPathFile.empty()) {
      path.cameras = readCameraPath(cameraPathFile, scene.camera);
      path.frames = int(path.cameras.size());
    }
    path.column = column >= 0 ? std::uint32_t(column) : scene.image.width / 2;
    path.rowBegin = rowBegin >= 0 ? std::uint32_t(rowBegin) : scene.image.height / 2 - std::min(25u, scene.image.height / 2);
    path.rowEnd = rowEnd >= 0 ? std::uint32_t(rowEnd) : std::min(scene.image.height, path.rowBegin + 50);
    auto ctx = Context::create(contextOptions);
    if (resolveSettings(scene, options).backend == Backend::Raster)
      noteWorkarounds(ctx->deviceName(), rasterWorkarounds(ctx->deviceName()));
    const FlythroughResult result = renderFlythrough(*ctx, scene, options, path, [&](int f) {
      if ((f + 1) % 10 == 0 || f + 1 == path.frames)
        std::fprintf(stderr, "psplat flythrough: frame %d of %d\n", f + 1, path.frames);
    });
    if (reportValidation(*ctx, "flythrough")) return 3;
    writeImage(flags.output, enlarge(result.strip, scale));
    if (!flags.stats.empty()) {
      const nlohmann::json stats = {{"scene", scene.name}, {"device", result.device}, {"frames", path.frames},
                                    {"column", path.column}, {"row_begin", path.rowBegin}, {"row_end", path.rowEnd},
                                    {"aa", toString(resolveSettings(scene, options).aa)},
                                    {"footprint", toString(resolveSettings(scene, options).footprint)},
                                    {"temporal_variation", result.temporalVariation}};
      writeTextFile(flags.stats, stats.dump(2) + "\n");
    }
    return 0;
  } catch (const Error& e) {
    return command.failed(e);
  }
}

}  // namespace psplat::cli

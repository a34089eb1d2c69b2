#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "engine/cli/commands.h"
#include "engine/cli/engine_flags.h"
#include "engine/flythrough.h"
#include "engine/image_io.h"

namespace psplat::cli {
namespace {

const char* kUsage =
    "usage: psplat flythrough SCENE [options] -o STRIP.png|STRIP.exr\n"
    "\n"
    "The paper's Fig. 9 and 11: moves the camera by --step every frame, cuts one pixel column\n"
    "from each frame and lays the columns side by side (time runs left to right), each pixel\n"
    "enlarged to a --scale x --scale block. --stats reports temporal_variation, the mean change\n"
    "of a pixel from one frame to the next: flicker.\n"
    "\n";

const char* kOptions =
    "  --frames N             frames (default 60)\n"
    "  --step x,y,z           camera motion per frame (default 0,0,0.25)\n"
    "  --column X             image column to cut (default: the middle)\n"
    "  --rows A:B             rows [A, B) of that column (default: 50 rows around the middle)\n"
    "  --scale N              enlargement of each pixel (default 5, as the paper)\n"
    "  -h, --help             this text\n";

}  // namespace

int runFlythrough(int argc, char** argv) {
  SceneFlags flags;
  TargetFormat format = TargetFormat::Rgba8;
  FlythroughPath path;
  long column = -1, rowBegin = -1, rowEnd = -1;
  int scale = 5;
  ContextOptions contextOptions = contextOptionsFromEnvironment();
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string arg = argv[i];
      if (arg == "-h" || arg == "--help") {
        std::printf("%s%s%s%s", kUsage, sceneFlagsHelp(), engineFlagsHelp(), kOptions);
        return 0;
      }
      if (parseSceneFlag(argc, argv, i, flags)) continue;
      if (parseEngineFlag(argc, argv, i, format, contextOptions)) continue;
      if (i + 1 >= argc) throw UsageError("unknown option " + arg);
      const std::string value = argv[++i];
      if (arg == "--frames") path.frames = int(parseInteger(value, arg, 2, 100000));
      else if (arg == "--step") path.step = parseVec3(value, arg);
      else if (arg == "--column") column = parseInteger(value, arg, 0, 16383);
      else if (arg == "--rows") {
        const auto colon = value.find(':');
        if (colon == std::string::npos) throw UsageError("--rows expects A:B, got \"" + value + "\"");
        rowBegin = parseInteger(value.substr(0, colon), arg, 0, 16384);
        rowEnd = parseInteger(value.substr(colon + 1), arg, 0, 16384);
      } else if (arg == "--scale") scale = int(parseInteger(value, arg, 1, 64));
      else throw UsageError("unknown option " + arg);
    }
    if (flags.scene.empty()) throw UsageError("no scene given");
    if (flags.output.empty()) throw UsageError("no output file given (-o STRIP.png)");
  } catch (const UsageError& e) {
    std::fprintf(stderr, "psplat flythrough: %s (see psplat flythrough --help)\n", e.what());
    return 2;
  }
  try {
    checkImagePath(flags.output);
    const Scene scene = loadSceneWithFlags(flags);
    const RenderOptions options = renderOptionsFrom(flags, format);
    path.column = column >= 0 ? std::uint32_t(column) : scene.image.width / 2;
    path.rowBegin = rowBegin >= 0 ? std::uint32_t(rowBegin) : scene.image.height / 2 - std::min(25u, scene.image.height / 2);
    path.rowEnd = rowEnd >= 0 ? std::uint32_t(rowEnd) : std::min(scene.image.height, path.rowBegin + 50);
    auto ctx = Context::create(contextOptions);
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
    std::fprintf(stderr, "psplat flythrough: %s\n", e.what());
    return 1;
  }
}

}  // namespace psplat::cli

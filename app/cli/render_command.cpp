#include <cmath>
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "app/cli/engine_flags.h"
#include "app/frame_sequence.h"
#include "app/image_io.h"
#include "app/render.h"
#include "app/viewer/camera_path.h"
#include "model/error.h"

namespace psplat::cli {

namespace {

// Seconds as "25 s", "4 min 10 s" or "2 h 5 min", for the time left.
std::string duration(double seconds) {
  const long s = std::lround(seconds);
  if (s < 60) return std::to_string(s) + " s";
  if (s < 3600) return std::to_string(s / 60) + " min " + std::to_string(s % 60) + " s";
  return std::to_string(s / 3600) + " h " + std::to_string(s % 3600 / 60) + " min";
}

// psplat render --camera-path: one image per camera, with progress on stderr.
int renderFrames(const SceneFlags& flags, const Scene& scene, const RenderOptions& options, Context& ctx,
                 const std::string& cameraPath, const std::vector<Camera>& cameras, bool resume, LayerSet layers) {
  const SequenceResult result =
      renderSequence(ctx, scene, options, cameras, flags.output, resume, [](const SequenceProgress& p) {
        if (p.skipped)
          std::fprintf(stderr, "psplat render: frame %zu of %zu already written (%s), skipped\n", p.frame + 1,
                       p.frames, p.path.c_str());
        else
          std::fprintf(stderr, "psplat render: frame %zu of %zu written (%s); %.0f ms a frame, about %s left\n",
                       p.frame + 1, p.frames, p.path.c_str(), p.msPerFrame, duration(p.secondsLeft).c_str());
      }, layers);
  if (reportValidation(ctx, "render")) return 3;
  std::printf("psplat render: %zu frames written, %zu already there (%s)\n", result.written, result.skipped,
              flags.output.c_str());
  if (!flags.stats.empty()) {
    const nlohmann::json stats = {{"scene", scene.name},          {"device", result.device},
                                  {"camera_path", cameraPath},    {"pattern", flags.output},
                                  {"frames", cameras.size()},     {"written", result.written},
                                  {"skipped", result.skipped},    {"frame_ms", result.frameMs},
                                  {"width", scene.image.width},   {"height", scene.image.height}};
    writeTextFile(flags.stats, stats.dump(2) + "\n");
  }
  return 0;
}

}  // namespace

int runRender(int argc, char** argv) {
  SceneFlags flags;
  std::string cameraPath;
  bool resume = false;
  TargetFormat format = TargetFormat::Rgba8;
  ContextOptions contextOptions = contextOptionsFromEnvironment();
  int binPixels = 0;
  Command command("render", "usage: psplat render SCENE [options] -o OUT.png|OUT.exr\n"
                  "       psplat render SCENE --camera-path PATH.json [--resume] [options] -o FRAMES/%04d.exr",
                  "Renders SCENE with the paper's splat primitive and writes an 8-bit PNG (RGB over black) or a\n"
                  "float OpenEXR (linear, premultiplied RGBA). Options override the scene file.");
  addSceneFlags(command.app(), flags, {"FILE", "image to write, OUT.png or OUT.exr"});
  addEngineFlags(command.app(), format, contextOptions);
  addBinPixelsFlag(command.app(), binPixels);
  std::string layerList;
  bool layersGiven = false;
  addValueOption(command.app(), "--layers", "LIST",
                 "also write layers into the EXR beside colour: depth (Z), normal (N.X N.Y N.Z), id (id), "
                 "comma-separated (compute backend)",
                 [&](const std::string& v) {
                   layerList = v;
                   layersGiven = true;
                 });
  startGroup(command.app(), "Frame sequences");
  addValueOption(command.app(), "--camera-path", "FILE",
                 "render one image per camera of a camera path (psplat view --record writes one); -o is then a "
                 "pattern with the frame number, frames/%04d.exr",
                 [&](const std::string& v) { cameraPath = v; });
  addSwitch(command.app(), "--resume", "with --camera-path: skip the frames already written", resume);
  bool distributed = false;
  addSwitch(command.app(), "--distributed",
            "refused here: the distributed renderer is the program psplat_mpi (docs/distributed.md)", distributed);
  if (const auto done = command.parse(argc, argv, [&] {
        if (distributed)
          throw UsageError("--distributed renders under MPI, which this psplat does not link: configure with "
                           "-DPSPLAT_MPI=ON (./setup.sh --mpi) and run mpirun -np N build/psplat_mpi render SCENE "
                           "--distributed -o OUT.exr (docs/distributed.md)");
        if (flags.scene.empty()) throw UsageError("no scene given");
        if (flags.output.empty()) throw UsageError("no output file given (-o OUT.png or -o OUT.exr)");
        if (resume && cameraPath.empty()) throw UsageError("--resume continues a sequence; it needs --camera-path");
      }))
    return *done;

  try {
    if (cameraPath.empty()) checkImagePath(flags.output);
    else checkFramePattern(flags.output);
    checkStatsPath(flags.stats);
    LayerSet layers;
    if (layersGiven) layers = parseLayers(layerList, "--layers");
    checkLayersPath(flags.output, layers);
    const Scene scene = loadSceneWithFlags(flags);
    RenderOptions options = renderOptionsFrom(flags, format);
    options.binPixels = binPixels;
    if (!layers.any() && !scene.layers.empty()) layers = parseLayers(scene.layers, scene.name + ": render.layers");
    if (layers.any()) {
      checkLayersPath(flags.output, layers);
      options.layers = true;
    }

    std::vector<Camera> cameras;
    if (!cameraPath.empty()) cameras = readCameraPath(cameraPath, scene.camera);  // before the device starts
    auto ctx = Context::create(contextOptions);
    if (!cameraPath.empty()) return renderFrames(flags, scene, options, *ctx, cameraPath, cameras, resume, layers);
    const RenderResult result = renderScene(*ctx, scene, options);
    noteWorkarounds(result.device, result.stats.workarounds);
    if (reportValidation(*ctx, "render")) return 3;
    writeImage(flags.output, result.image, &result.layers, layers);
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

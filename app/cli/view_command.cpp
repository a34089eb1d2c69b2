#include <cstdio>
#include <filesystem>
#include <string>

#include "app/cli/commands.h"
#include "app/cli/engine_flags.h"
#include "app/image_io.h"
#include "app/viewer/camera_path.h"
#include "app/viewer/view_modes.h"
#include "app/viewer/viewer.h"
#include "app/viewer/window.h"
#include "model/error.h"

namespace psplat::cli {

int runView(int argc, char** argv) {
  SceneFlags flags;
  TargetFormat format = TargetFormat::Rgba8;
  ContextOptions contextOptions = contextOptionsFromEnvironment();
  std::string scriptPath, cameraPathFile, recordPath;
  std::string modeKeyText;
  for (const ModeKey& m : modeKeys()) modeKeyText += std::string(modeKeyText.empty() ? "" : ", ") + m.key + " " + m.mode;
  Command command("view", "usage: psplat view SCENE [options]",
                  "Opens SCENE in a window of its image size and flies through it: every frame is drawn as psplat\n"
                  "render draws it, so the first frame is render's image of the same camera. Options override the\n"
                  "scene file, as render's do. Keys (docs/viewer.md): w a s d q e move, left-drag or tab looks,\n"
                  "the wheel sets the speed; " + modeKeyText + ";\np screenshot, r the scene's camera, escape quit.");
  CLI::App& app = command.app();
  // render's scene options, less -o and --stats: the viewer writes screenshots instead.
  startGroup(app, "Scene options");
  addSceneArgument(app, flags.scene);
  addSceneOverrideFlags(app, flags, "the scene's; the window's size");
  addEngineFlags(app, format, contextOptions);
  startGroup(app, "Viewer options");
  addValueOption(app, "--script", "FILE",
                 "run a scripted input sequence instead of the keyboard and mouse, then quit (docs/viewer.md)",
                 [&](const std::string& v) { scriptPath = v; });
  addValueOption(app, "--camera-path", "FILE", "play a recorded camera path, one camera a frame, then fly on from its end",
                 [&](const std::string& v) { cameraPathFile = v; });
  addValueOption(app, "--record", "FILE", "write every frame's camera to FILE at the end (a camera path)",
                 [&](const std::string& v) { recordPath = v; });
  if (const auto done = command.parse(argc, argv, [&] {
        if (flags.scene.empty()) throw UsageError("no scene given");
      }))
    return *done;

  try {
    // Everything the files can get wrong is found before a window opens.
    const Scene scene = loadSceneWithFlags(flags);
    const RenderOptions renderOptions = renderOptionsFrom(flags, format);
    ViewerOptions options;
    options.scene = scene;
    options.sceneName = flags.scene;
    options.modes.settings = resolveSettings(scene, renderOptions);
    options.modes.format = format;
    options.context = contextOptions;
    if (!cameraPathFile.empty()) options.cameraPath = readCameraPath(cameraPathFile, scene.camera);
    if (!scriptPath.empty()) {
      options.scripted = true;
      options.script = readScript(scriptPath);
      options.scriptOrigin = scriptPath;
      for (const ScriptStep& step : options.script)
        if (step.kind == ScriptStep::Kind::Screenshot) {
          try {
            checkImagePath(step.path);
          } catch (const Error& e) {
            throw Error(scriptPath + " line " + std::to_string(step.line) + ": " + e.what());
          }
        }
    }
    if (!recordPath.empty()) {  // refused before the window opens, leaving nothing behind
      const std::filesystem::path dir = std::filesystem::path(recordPath).parent_path();
      std::error_code ec;
      if (!dir.empty() && !std::filesystem::is_directory(dir, ec))
        throw Error(recordPath + ": cannot be written (its directory " + dir.string() + " does not exist)");
    }

    Viewer viewer(options);
    viewer.run();
    const std::string summary = viewer.summary();
    viewer.close();
    // The viewer switches backends on a key: the raster renderer may have drawn any frame.
    noteWorkarounds(viewer.context().deviceName(), rasterWorkarounds(viewer.context().deviceName()));
    if (reportValidation(viewer.context(), "view")) return 3;
    if (!recordPath.empty()) {
      writeTextFile(recordPath, cameraPathText(viewer.cameras()));
      std::printf("psplat view: wrote the camera path of %zu frames to %s\n", viewer.cameras().size(),
                  recordPath.c_str());
    }
    std::printf("psplat view: %s\n", summary.c_str());
    return 0;
  } catch (const Error& e) {
    return command.failed(e);
  }
}

}  // namespace psplat::cli

// psplat's data loaders for a host: the installed package's optional component `loaders`.
//
//   find_package(psplat 0.2 CONFIG REQUIRED COMPONENTS loaders)
//   target_link_libraries(app PRIVATE psplat::loaders)      // with psplat::engine to draw
//   #include <psplat/loaders.h>
//
// What the psplat program takes as a scene becomes a psplat::Scene: a built-in scene's name
// ("checkerboard"), a JSON scene file (docs/scene-format.md), or a data file one of psplat's
// loaders reads (NRRD, NIfTI, InVesalius, NPZ terrain, PLY and 3DGS, SPZ, .splat, glTF: docs/loaders.md).
// No exceptions: every call returns a Result whose Status carries one sentence naming the file,
// the field and the value (InvalidArgument for bad input, OutOfHostMemory). A loaded scene's
// warnings (Scene::warnings) are sentences for the user about a scene that loaded but may not
// show what they expect.
#pragma once

#include <string>
#include <vector>

#include <psplat/psplat.h>
#include <psplat/scene.h>

namespace psplat::loaders {

// A built-in name, a scene file or a data file, as `psplat render NAME_OR_PATH` takes it. A
// scene without a camera of its own gets one that frames its splats.
Result<Scene> loadScene(const std::string& nameOrPath);

// A scene document held in memory (the contents of a JSON scene file). `origin` names it in
// messages; file names inside it (a "source") are resolved against `baseDir`.
Result<Scene> parseScene(const std::string& json, const std::string& origin, const std::string& baseDir = ".");

// The built-in scenes' names, for a host's menu or help text.
std::vector<std::string> builtInScenes();

}  // namespace psplat::loaders

// Flags shared by every psplat command that takes a scene (render, hw): the scene itself, the
// camera and image overrides, the anti-aliasing, kernel and compositing choices, --show-k,
// --lut-entries, --stats and -o. Each command adds its own flags on top.
#pragma once

#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "scenes/scene.h"

namespace psplat::cli {

// A mistake in the command line itself: printed with a pointer to --help, exit code 2.
class UsageError : public Error {
 public:
  using Error::Error;
};

struct SceneFlags {
  std::string scene;   // file or built-in name (the one positional argument)
  std::string output;  // -o
  std::string stats;   // --stats FILE.json
  std::optional<AAMode> aa;
  std::optional<FootprintMode> footprint;
  std::optional<KernelType> kernel;
  std::optional<Composite> composite;
  std::optional<ImageSize> size;
  std::optional<glm::dvec3> eye, target;
  std::optional<double> fov;
  bool showK = false;
  int lutEntries = 0;  // 0: the default
};

// If argv[i] is one of the shared flags, consume it (and its value, advancing i) and return
// true. A bad value throws UsageError naming the flag and the value.
bool parseSceneFlag(int argc, char** argv, int& i, SceneFlags& flags);

// The help lines for the shared flags, for each command's --help.
const char* sceneFlagsHelp();

// Load flags.scene and apply the overrides; validates the result (throws Error).
Scene loadSceneWithFlags(const SceneFlags& flags);

// Parse "WxH", "x,y,z" and plain numbers for flags; throw UsageError naming `flag`.
ImageSize parseSize(const std::string& text, const std::string& flag);
glm::dvec3 parseVec3(const std::string& text, const std::string& flag);
double parseNumber(const std::string& text, const std::string& flag);
long parseInteger(const std::string& text, const std::string& flag, long min, long max);

}  // namespace psplat::cli

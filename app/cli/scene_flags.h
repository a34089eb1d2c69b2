// The options shared by psplat's commands that describe a scene and how to draw it: the scene
// itself, the camera and image overrides, the anti-aliasing, footprint, kernel and compositing
// choices, --show-k, --lut-entries, --stats and -o. Each is defined once, by the function here
// that adds it to a command's CLI::App; render, flythrough and hw take them all (addSceneFlags),
// bench the few it needs (its --aa and --footprint take comma lists).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "app/cli/command_line.h"
#include <psplat/scene.h>

namespace psplat::cli {

struct SceneFlags {
  std::string scene;   // file or built-in name (the one positional argument)
  std::string output;  // -o
  std::string stats;   // --stats FILE.json
  std::optional<AAMode> aa;
  std::optional<FootprintMode> footprint;
  std::optional<KernelType> kernel;
  std::optional<Composite> composite;
  std::optional<Backend> backend;
  std::optional<ImageSize> size;
  std::optional<glm::dvec3> eye, target;
  std::optional<double> fov;
  std::optional<double> orthoHeight;  // --ortho-height: an orthographic camera of this height
  bool showK = false;
  bool spheres = false;
  int lutEntries = 0;  // 0: the default
  std::optional<std::uint32_t> shDegree;  // --sh-degree
};

// Every shared option, each under the help heading "Scene options". `output` describes -o for
// this command: the value's name in the help ("FILE") and what is written.
struct OutputHelp {
  std::string valueName, description;
};
void addSceneFlags(CLI::App& app, SceneFlags& flags, const OutputHelp& output);
// The options that override the scene file, --aa to --lut-entries (addSceneFlags less the scene,
// -o and --stats: the viewer's). `sizeDefault` ends --size's help.
void addSceneOverrideFlags(CLI::App& app, SceneFlags& flags, const std::string& sizeDefault);

// The options one by one. `defaultText` ends the help's description: "(default: TEXT)".
void addSceneArgument(CLI::App& app, std::string& scene);
void addOutputFlag(CLI::App& app, std::string& output, const OutputHelp& help);
void addStatsFlag(CLI::App& app, std::string& stats);
// Throws Error when --stats names a file that is not .json (before any work is done).
void checkStatsPath(const std::string& stats);
void addAAFlag(CLI::App& app, std::optional<AAMode>& aa, const std::string& defaultText);
void addAAFlag(CLI::App& app, std::vector<AAMode>& list, const std::string& defaultText);  // a comma list
void addFootprintFlag(CLI::App& app, std::optional<FootprintMode>& footprint, const std::string& defaultText);
void addFootprintFlag(CLI::App& app, std::vector<FootprintMode>& list, const std::string& defaultText);
void addKernelFlag(CLI::App& app, std::optional<KernelType>& kernel, const std::string& defaultText);
void addCompositeFlag(CLI::App& app, std::optional<Composite>& composite, const std::string& defaultText);
void addBackendFlag(CLI::App& app, std::optional<Backend>& backend, const std::string& defaultText);
void addBackendFlag(CLI::App& app, std::vector<Backend>& list, const std::string& defaultText);  // a comma list
void addSizeFlag(CLI::App& app, std::optional<ImageSize>& size, const std::string& defaultText);
void addEyeFlag(CLI::App& app, std::optional<glm::dvec3>& eye);
void addTargetFlag(CLI::App& app, std::optional<glm::dvec3>& target);
void addFovFlag(CLI::App& app, std::optional<double>& fov);
void addShowKFlag(CLI::App& app, bool& showK);
void addSpheresFlag(CLI::App& app, bool& spheres);
void addLutEntriesFlag(CLI::App& app, int& lutEntries);

// Load flags.scene and apply the overrides; validates the result (throws Error).
Scene loadSceneWithFlags(const SceneFlags& flags);

// Parse "WxH", "x,y,z", plain numbers and comma lists for options; throw UsageError naming `flag`.
ImageSize parseSize(const std::string& text, const std::string& flag);
glm::dvec3 parseVec3(const std::string& text, const std::string& flag);
double parseNumber(const std::string& text, const std::string& flag);
long parseInteger(const std::string& text, const std::string& flag, long min, long max);
// Split "a,b,c" at commas; none at all ("") is refused.
std::vector<std::string> splitList(const std::string& text, const std::string& flag);
std::vector<double> parseNumberList(const std::string& text, const std::string& flag, double min, double max);

}  // namespace psplat::cli

#include "app/cli/scene_flags.h"
#include "model/scene_checks.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include "model/error.h"
#include "scenes/scene_loader.h"

namespace psplat::cli {

double parseNumber(const std::string& text, const std::string& flag) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    throw UsageError(flag + " expects a finite number, got \"" + text + "\"");
  return v;
}

long parseInteger(const std::string& text, const std::string& flag, long min, long max) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno == ERANGE)
    throw UsageError(flag + " expects a whole number, got \"" + text + "\"");
  if (v < min || v > max)
    throw UsageError(flag + " is " + text + "; it must lie in [" + std::to_string(min) + ", " +
                     std::to_string(max) + "]");
  return v;
}

ImageSize parseSize(const std::string& text, const std::string& flag) {
  const auto x = text.find('x');
  if (x == std::string::npos) throw UsageError(flag + " expects WIDTHxHEIGHT such as 256x256, got \"" + text + "\"");
  const long w = parseInteger(text.substr(0, x), flag + " width", 1, 16384);
  const long h = parseInteger(text.substr(x + 1), flag + " height", 1, 16384);
  return {std::uint32_t(w), std::uint32_t(h)};
}

glm::dvec3 parseVec3(const std::string& text, const std::string& flag) {
  glm::dvec3 v;
  std::size_t start = 0;
  for (int i = 0; i < 3; ++i) {
    const std::size_t comma = text.find(',', start);
    if ((i < 2) != (comma != std::string::npos))
      throw UsageError(flag + " expects three numbers x,y,z, got \"" + text + "\"");
    v[i] = parseNumber(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start), flag);
    start = comma + 1;
  }
  return v;
}

std::vector<double> parseNumberList(const std::string& text, const std::string& flag, double min, double max) {
  std::vector<double> values;
  for (const std::string& item : splitList(text, flag)) {
    const double v = parseNumber(item, flag);
    if (v < min || v > max) {
      char range[64];
      std::snprintf(range, sizeof range, "[%g, %g]", min, max);
      throw UsageError(flag + " value " + item + " must lie in " + range);
    }
    values.push_back(v);
  }
  return values;
}

namespace {

std::string withDefault(const std::string& description, const std::string& defaultText) {
  return defaultText.empty() ? description : description + " (default: " + defaultText + ")";
}

// One choice among names, given once or (for bench) as a comma list of them: one definition of
// the option's name, its words and their meaning serves both forms.
template <class T>
struct Choice {
  const char* flag;
  const char* words;    // "none|swan|ewa|mip"
  const char* meaning;  // what each word means, in the words' order
  T (*parse)(const std::string&, const std::string&);

  void add(CLI::App& app, std::optional<T>& into, const std::string& defaultText) const {
    addValueOption(app, flag, words, withDefault(meaning, defaultText),
                   [this, &into](const std::string& v) { into = parse(v, flag); });
  }
  void add(CLI::App& app, std::vector<T>& into, const std::string& defaultText, const std::string& item) const {
    addValueOption(app, flag, item + "," + item + ",...",
                   withDefault(std::string("a comma list of ") + words + ", each timed: " + meaning, defaultText),
                   [this, &into](const std::string& text) {
                     into.clear();
                     for (const std::string& v : splitList(text, flag)) into.push_back(parse(v, flag));
                   });
  }
};

const Choice<AAMode> kAA{"--aa", "none|swan|ewa|mip",
                         "standard splatting, the paper's anti-aliasing, EWA's or Mip-Splatting's screen filter",
                         parseAAMode};
const Choice<FootprintMode> kFootprint{"--footprint", "plane|ray|exact",
                                       "footprint parallel to the view plane, perpendicular to the centre ray, or "
                                       "each pixel's exact line integral",
                                       parseFootprintMode};
const Choice<KernelType> kKernel{"--kernel", "gaussian|cubic", "reconstruction kernel", parseKernelType};
const Choice<Composite> kComposite{"--composite", "over|under|xray",
                                   "back-to-front 'over', front-to-back 'under' or additive X-ray projection",
                                   parseComposite};
const Choice<Backend> kBackend{"--backend", "raster|compute",
                               "draw with point sprites and quads through the rasterizer, or with compute-shader "
                               "tiles",
                               parseBackend};

}  // namespace

std::vector<std::string> splitList(const std::string& text, const std::string& flag) {
  std::vector<std::string> items;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) items.push_back(item);
  if (items.empty()) throw UsageError(flag + " needs at least one value");
  return items;
}

void addSceneArgument(CLI::App& app, std::string& scene) {
  addPositional(app, "SCENE", "a scene file (.json), a data file, or a built-in name (checkerboard)", scene);
}

void addOutputFlag(CLI::App& app, std::string& output, const OutputHelp& help) {
  addValueOption(app, "-o,--output", help.valueName, help.description, [&output](const std::string& v) { output = v; });
}

void addStatsFlag(CLI::App& app, std::string& stats) {
  addValueOption(app, "--stats", "FILE.json", "write statistics as JSON", [&stats](const std::string& v) { stats = v; });
}

void checkStatsPath(const std::string& stats) {
  if (!stats.empty() && (stats.size() < 5 || stats.compare(stats.size() - 5, 5, ".json") != 0))
    throw Error(stats + ": the stats file is JSON; give it a .json name");
}

void addAAFlag(CLI::App& app, std::optional<AAMode>& aa, const std::string& defaultText) { kAA.add(app, aa, defaultText); }
void addAAFlag(CLI::App& app, std::vector<AAMode>& list, const std::string& defaultText) {
  kAA.add(app, list, defaultText, "S");
}
void addFootprintFlag(CLI::App& app, std::optional<FootprintMode>& footprint, const std::string& defaultText) {
  kFootprint.add(app, footprint, defaultText);
}
void addFootprintFlag(CLI::App& app, std::vector<FootprintMode>& list, const std::string& defaultText) {
  kFootprint.add(app, list, defaultText, "M");
}
void addKernelFlag(CLI::App& app, std::optional<KernelType>& kernel, const std::string& defaultText) {
  kKernel.add(app, kernel, defaultText);
}
void addCompositeFlag(CLI::App& app, std::optional<Composite>& composite, const std::string& defaultText) {
  kComposite.add(app, composite, defaultText);
}

void addBackendFlag(CLI::App& app, std::optional<Backend>& backend, const std::string& defaultText) {
  kBackend.add(app, backend, defaultText);
}
void addBackendFlag(CLI::App& app, std::vector<Backend>& list, const std::string& defaultText) {
  kBackend.add(app, list, defaultText, "B");
}

void addSizeFlag(CLI::App& app, std::optional<ImageSize>& size, const std::string& defaultText) {
  addValueOption(app, "--size", "WxH", withDefault("image size in pixels", defaultText),
                 [&size](const std::string& v) { size = parseSize(v, "--size"); });
}

void addEyeFlag(CLI::App& app, std::optional<glm::dvec3>& eye) {
  addValueOption(app, "--eye", "x,y,z", withDefault("camera position", "the scene's"),
                 [&eye](const std::string& v) { eye = parseVec3(v, "--eye"); });
}

void addTargetFlag(CLI::App& app, std::optional<glm::dvec3>& target) {
  addValueOption(app, "--target", "x,y,z", withDefault("point the camera looks at", "the scene's"),
                 [&target](const std::string& v) { target = parseVec3(v, "--target"); });
}

void addFovFlag(CLI::App& app, std::optional<double>& fov) {
  addValueOption(app, "--fov", "DEG", withDefault("vertical field of view, degrees", "the scene's"),
                 [&fov](const std::string& v) {
                   const double deg = parseNumber(v, "--fov");
                   if (!(deg > 0.0 && deg < 180.0))
                     throw UsageError("--fov is " + v + "; it must lie strictly between 0 and 180 degrees");
                   fov = deg;
                 });
}

void addShowKFlag(CLI::App& app, bool& showK) {
  addSwitch(app, "--show-k", "draw the splats at depth k black, as the paper's line at k", showK);
}

void addSpheresFlag(CLI::App& app, bool& spheres) {
  addSwitch(app, "--spheres",
            "draw ellipsoidal kernels as their bounding spheres (their largest semi-axis), as psplat did before it "
            "had ellipsoids",
            spheres);
}

void addLutEntriesFlag(CLI::App& app, int& lutEntries) {
  addValueOption(app, "--lut-entries", "N", withDefault("entries in the footprint lookup table", "4096"),
                 [&lutEntries](const std::string& v) { lutEntries = int(parseInteger(v, "--lut-entries", 2, 1 << 20)); });
}

void addSceneFlags(CLI::App& app, SceneFlags& f, const OutputHelp& output) {
  startGroup(app, "Scene options");
  addSceneArgument(app, f.scene);
  addOutputFlag(app, f.output, output);
  addSceneOverrideFlags(app, f, "the scene's");
  addStatsFlag(app, f.stats);
}

void addSceneOverrideFlags(CLI::App& app, SceneFlags& f, const std::string& sizeDefault) {
  addAAFlag(app, f.aa, "the scene's, swan");
  addFootprintFlag(app, f.footprint, "the scene's, plane");
  addKernelFlag(app, f.kernel, "the scene's, gaussian");
  addCompositeFlag(app, f.composite, "the scene's, over");
  addBackendFlag(app, f.backend, "the scene's, raster");
  addSizeFlag(app, f.size, sizeDefault);
  addEyeFlag(app, f.eye);
  addTargetFlag(app, f.target);
  addFovFlag(app, f.fov);
  addValueOption(app, "--ortho-height", "H",
                 withDefault("an orthographic camera whose image height covers H world units", "the scene's projection"),
                 [&f](const std::string& v) {
                   const double h = parseNumber(v, "--ortho-height");
                   if (!(h > 0.0) || !std::isfinite(h))
                     throw UsageError("--ortho-height is " + v + "; it must be a positive finite number of world units");
                   f.orthoHeight = h;
                 });
  addShowKFlag(app, f.showK);
  addSpheresFlag(app, f.spheres);
  addLutEntriesFlag(app, f.lutEntries);
  addValueOption(app, "--sh-degree", "N",
                 withDefault("the highest degree of view-dependent colour (spherical harmonics) drawn, 0 to 3",
                             "the scene's, 3"),
                 [&f](const std::string& v) { f.shDegree = std::uint32_t(parseInteger(v, "--sh-degree", 0, 3)); });
}

Scene loadSceneWithFlags(const SceneFlags& f) {
  if (f.scene.empty()) throw UsageError("no scene given: name a scene file or a built-in scene such as checkerboard");
  Scene scene = loadScene(f.scene);
  for (const std::string& w : scene.warnings) std::fprintf(stderr, "psplat: warning: %s\n", w.c_str());
  if (f.aa) scene.aa = *f.aa;
  if (f.footprint) scene.footprint = *f.footprint;
  // Each splat's radius is its shape's largest semi-axis: without the shapes it is that sphere,
  // for every command (render, flythrough, hw and tradeoff alike).
  if (f.spheres) scene.shapes.clear();
  if (f.kernel) scene.kernel.type = *f.kernel;
  if (f.composite) scene.composite = *f.composite;
  if (f.backend) scene.backend = *f.backend;
  if (f.shDegree) scene.maxShDegree = *f.shDegree;
  if (f.size) scene.image = *f.size;
  if (f.eye) scene.camera.eye = *f.eye;
  if (f.target) scene.camera.target = *f.target;
  if (f.fov && f.orthoHeight) throw UsageError("--fov and --ortho-height are both given; a camera has one or the other");
  if (f.orthoHeight) {
    scene.camera.projection = Projection::Orthographic;
    scene.camera.orthoHeight = *f.orthoHeight;
  }
  if (f.fov && scene.camera.projection == Projection::Orthographic)
    throw UsageError("--fov is given but " + f.scene + "'s camera is orthographic, which has no field of view; give "
                     "--ortho-height instead");
  if (f.fov) scene.camera.fovYDeg = *f.fov;
  validateScene(scene, f.scene);
  return scene;
}

}  // namespace psplat::cli

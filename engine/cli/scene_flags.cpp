#include "engine/cli/scene_flags.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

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

bool parseSceneFlag(int argc, char** argv, int& i, SceneFlags& f) {
  const std::string arg = argv[i];
  auto value = [&]() -> std::string {
    if (i + 1 >= argc) throw UsageError(arg + " needs a value");
    return argv[++i];
  };
  try {
    if (arg == "-o" || arg == "--output") f.output = value();
    else if (arg == "--stats") f.stats = value();
    else if (arg == "--aa") f.aa = parseAAMode(value(), "--aa");
    else if (arg == "--footprint") f.footprint = parseFootprintMode(value(), "--footprint");
    else if (arg == "--kernel") f.kernel = parseKernelType(value(), "--kernel");
    else if (arg == "--composite") f.composite = parseComposite(value(), "--composite");
    else if (arg == "--size") f.size = parseSize(value(), "--size");
    else if (arg == "--eye") f.eye = parseVec3(value(), "--eye");
    else if (arg == "--target") f.target = parseVec3(value(), "--target");
    else if (arg == "--fov") {
      const double fov = parseNumber(value(), "--fov");
      if (!(fov > 0.0 && fov < 180.0)) throw UsageError("--fov is " + std::string(argv[i]) + "; it must lie strictly between 0 and 180 degrees");
      f.fov = fov;
    } else if (arg == "--show-k") f.showK = true;
    else if (arg == "--lut-entries") f.lutEntries = int(parseInteger(value(), "--lut-entries", 2, 1 << 20));
    else if (!arg.empty() && arg[0] != '-') {
      if (!f.scene.empty())
        throw UsageError("more than one scene given (\"" + f.scene + "\" and \"" + arg + "\")");
      f.scene = arg;
    } else {
      return false;
    }
  } catch (const UsageError&) {
    throw;
  } catch (const Error& e) {
    throw UsageError(e.what());
  }
  return true;
}

const char* sceneFlagsHelp() {
  return "  SCENE                  a scene file (.json), a data file, or a built-in name (checkerboard)\n"
         "  -o, --output FILE      image to write\n"
         "  --aa none|swan|ewa|mip  standard splatting, the paper's anti-aliasing, EWA's or Mip-Splatting's\n"
         "                         screen filter (default: the scene's, swan)\n"
         "  --footprint plane|ray|exact  footprint parallel to the view plane, perpendicular to the\n"
         "                         centre ray, or each pixel's exact line integral (default: the scene's, plane)\n"
         "  --kernel gaussian|cubic  reconstruction kernel (default: the scene's)\n"
         "  --composite over|xray  back-to-front 'over' or additive X-ray projection (default: the scene's, over)\n"
         "  --size WxH             image size in pixels\n"
         "  --eye x,y,z            camera position\n"
         "  --target x,y,z         point the camera looks at\n"
         "  --fov DEG              vertical field of view, degrees\n"
         "  --show-k               draw the splats at depth k black, as the paper's line at k\n"
         "  --lut-entries N        entries in the footprint lookup table (default 4096)\n"
         "  --stats FILE.json      write statistics as JSON\n";
}

Scene loadSceneWithFlags(const SceneFlags& f) {
  if (f.scene.empty()) throw UsageError("no scene given: name a scene file or a built-in scene such as checkerboard");
  Scene scene = loadScene(f.scene);
  for (const std::string& w : scene.warnings) std::fprintf(stderr, "psplat: warning: %s\n", w.c_str());
  if (f.aa) scene.aa = *f.aa;
  if (f.footprint) scene.footprint = *f.footprint;
  if (f.kernel) scene.kernel.type = *f.kernel;
  if (f.composite) scene.composite = *f.composite;
  if (f.size) scene.image = *f.size;
  if (f.eye) scene.camera.eye = *f.eye;
  if (f.target) scene.camera.target = *f.target;
  if (f.fov) scene.camera.fovYDeg = *f.fov;
  validateScene(scene, f.scene);
  return scene;
}

}  // namespace psplat::cli

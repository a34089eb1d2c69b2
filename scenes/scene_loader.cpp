#include "model/layer_names.h"
#include "scenes/scene_loader.h"

#include "model/view_colour.h"
#include "model/scene_checks.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "model/ellipsoid.h"
#include "scenes/generators.h"
#include "scenes/json_fields.h"
#include "scenes/robust_extent.h"
#include "scenes/sources.h"
#include "model/error.h"

namespace psplat {
namespace fs = std::filesystem;

std::size_t frameSplats(Scene& scene, const FramingView& view) {
  if (scene.splats.empty()) return 0;
  const std::vector<bool> far = farOutFlags(scene, 0, scene.splats.size());
  glm::dvec3 lo(INFINITY), hi(-INFINITY);
  std::size_t farCount = 0;
  for (std::size_t i = 0; i < scene.splats.size(); ++i) {
    if (far[i]) {
      ++farCount;
      continue;
    }
    lo = glm::min(lo, scene.splats[i].position);
    hi = glm::max(hi, scene.splats[i].position);
  }
  const glm::dvec3 centre = 0.5 * (lo + hi);
  const double radius = std::max(0.5 * glm::length(hi - lo), scene.kernel.radius);
  const double halfFov = 0.5 * scene.camera.fovYDeg * M_PI / 180.0;
  const double distance = radius / std::sin(halfFov) * 1.05;
  scene.camera.target = centre;
  scene.camera.eye = centre - view.forward * distance;
  scene.camera.up = view.up;
  scene.camera.nearDepth = std::max(1e-6, 1e-4 * distance);
  return farCount;
}

std::string framingWarning(const Scene& scene, std::size_t count, const std::string& origin) {
  const std::vector<bool> far = farOutFlags(scene, 0, scene.splats.size());
  std::size_t first = 0;
  while (first < far.size() && !far[first]) ++first;
  std::string where = first < far.size() ? "; the first, splat " + std::to_string(first) + ", is at " +
                                               describePosition(scene.splats[first].position)
                                         : "";
  return origin + ": " + std::to_string(count) + " of " + std::to_string(scene.splats.size()) +
         " splats lie far outside the others (more than " + std::to_string(int(kFarOutIqrs)) +
         " inter-quartile ranges beyond the quartiles)" + where + ". They are kept, but the default camera frames the others";
}

namespace {

// A splat's "covariance": [xx, xy, xz, yy, yz, zz] or [[xx, xy, xz], [yx, yy, yz], [zx, zy, zz]].
glm::dmat3 readCovariance(const JsonFields& f) {
  const nlohmann::json& c = f.raw("covariance");
  const char* form = "must be 6 numbers [xx, xy, xz, yy, yz, zz] or a 3 x 3 array of numbers";
  auto number = [&](const nlohmann::json& v) {
    if (!v.is_number()) f.fail("covariance", std::string(form) + ", got " + f.describe(c));
    return v.get<double>();
  };
  glm::dmat3 m(0.0);
  if (c.is_array() && c.size() == 6 && !c[0].is_array()) {
    const int rows[6] = {0, 0, 0, 1, 1, 2}, cols[6] = {0, 1, 2, 1, 2, 2};
    for (int n = 0; n < 6; ++n) m[cols[n]][rows[n]] = m[rows[n]][cols[n]] = number(c[std::size_t(n)]);
  } else if (c.is_array() && c.size() == 3 && c[0].is_array()) {
    for (std::size_t r = 0; r < 3; ++r) {
      if (!c[r].is_array() || c[r].size() != 3) f.fail("covariance", std::string(form) + ", got " + f.describe(c));
      for (std::size_t col = 0; col < 3; ++col) m[int(col)][int(r)] = number(c[r][col]);
    }
  } else {
    f.fail("covariance", std::string(form) + ", got " + f.describe(c));
  }
  return m;
}

void readSplats(const JsonFields& root, Scene& scene) {
  const nlohmann::json& list = root.array("splats");
  bool anyCovariance = false;
  for (const nlohmann::json& entry : list) anyCovariance = anyCovariance || (entry.is_object() && entry.contains("covariance"));
  // Once one splat has an ellipsoid every splat has a shape: the scene's earlier splats and the
  // ones here without a covariance get spheres of their radius (the kernel's where none is given).
  const bool shapes = anyCovariance || !scene.shapes.empty();
  if (shapes) addSphereShapes(scene, scene.splats.size());
  scene.splats.reserve(scene.splats.size() + list.size());
  if (shapes) scene.shapes.reserve(scene.splats.size() + list.size());
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string path = "splats[" + std::to_string(i) + "]";
    JsonFields f(list[i], root.origin(), path);
    f.allowOnly({"position", "color", "alpha", "radius", "covariance"});
    Splat s;
    s.position = f.vec3("position");
    s.color = glm::vec3(f.vec3("color", glm::dvec3(1.0)));
    const double alpha = f.number("alpha", 1.0);
    if (!(alpha >= 0.0 && alpha <= 1.0)) f.fail("alpha", "is " + std::to_string(alpha) + "; it must lie in [0, 1]");
    s.alpha = float(alpha);
    if (f.has("radius") && f.has("covariance"))
      f.fail("covariance", "is given together with radius; a splat's kernel takes one or the other");
    if (f.has("radius")) s.radius = float(f.positive("radius", 1.0));
    if (f.has("covariance")) {
      std::string why;
      const std::optional<SplatShape> shape = shapeFromCovariance(readCovariance(f), &why);
      if (!shape) f.fail("covariance", why);
      s.radius = float(largestRadius(*shape));
      scene.shapes.push_back(*shape);
    } else if (shapes) {
      if (!(s.radius > 0.0f)) s.radius = float(scene.kernel.radius);
      scene.shapes.push_back(sphereShape(s.radius));
    }
    scene.splats.push_back(s);
  }
}

bool endsWithLower(std::string name, const std::string& suffix) {
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return name.size() >= suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// A volume's splats take the scene kernel's size (their ellipsoids are kKernelSpacings of the
// sampling, which the scene kernel's radius stands for).
bool isVolumeSource(const JsonFields& source) {
  if (!source.has("file") || !source.raw("file").is_string()) return false;
  const std::string file = source.raw("file").get<std::string>();
  for (const char* suffix : {".nrrd", ".nhdr", ".nii", ".nii.gz", ".inv3", ".npz"})
    if (endsWithLower(file, suffix)) return true;
  return false;
}

}  // namespace

Scene parseSceneJson(const nlohmann::json& document, const std::string& origin, const std::string& baseDir) {
  JsonFields root(document, origin, "");
  root.allowOnly({"camera", "image", "spacing", "kernel", "render", "splats", "generator", "source"});
  Scene scene;
  scene.name = origin;
  bool haveCamera = false;
  if (root.has("generator")) {
    runGenerator(root.object("generator"), scene);
    scene.name = origin;
    haveCamera = true;
  }
  // Splats whose kernel is the scene kernel's, for a "kernel": {"radius"} below to resize when
  // they have shapes, which carry their size: the generator's (radius 0, the kernel's) and an
  // anisotropic volume's.
  std::vector<bool> followsKernel(scene.splats.size());
  for (std::size_t i = 0; i < scene.splats.size(); ++i) followsKernel[i] = !(scene.splats[i].radius > 0.0f);
  if (root.has("source")) {
    const JsonFields source = root.object("source");
    loadSource(source, scene, baseDir);
    followsKernel.resize(scene.splats.size(), isVolumeSource(source));
  }
  if (root.has("image")) {
    JsonFields f = root.object("image");
    f.allowOnly({"width", "height"});
    scene.image.width = f.count("width", scene.image.width, 1, 16384);
    scene.image.height = f.count("height", scene.image.height, 1, 16384);
  }
  if (root.has("spacing")) scene.spacing = root.positive("spacing", scene.spacing);
  if (root.has("kernel")) {
    JsonFields f = root.object("kernel");
    f.allowOnly({"type", "radius"});
    if (f.has("type")) scene.kernel.type = parseKernelType(f.string("type"), f.where("type"));
    const double before = scene.kernel.radius;
    scene.kernel.radius = f.positive("radius", scene.kernel.radius);
    if (scene.kernel.radius != before && !scene.shapes.empty()) {
      // Shapes were made with the kernel radius `before`; those that stand for the kernel scale.
      const float factor = float(scene.kernel.radius / before);
      for (std::size_t i = 0; i < scene.shapes.size() && i < followsKernel.size(); ++i)
        if (followsKernel[i]) {
          scene.shapes[i].radii *= factor;
          scene.splats[i].radius = float(largestRadius(scene.shapes[i]));
        }
    }
  }
  if (root.has("render")) {
    JsonFields f = root.object("render");
    f.allowOnly({"aa", "composite", "footprint", "backend", "sh_degree", "layers"});
    if (f.has("aa")) scene.aa = parseAAMode(f.string("aa"), f.where("aa"));
    if (f.has("footprint")) scene.footprint = parseFootprintMode(f.string("footprint"), f.where("footprint"));
    if (f.has("composite")) scene.composite = parseComposite(f.string("composite"), f.where("composite"));
    if (f.has("backend")) scene.backend = parseBackend(f.string("backend"), f.where("backend"));
    if (f.has("sh_degree")) scene.maxShDegree = f.count("sh_degree", 3, 0, 3);
    if (f.has("layers")) scene.layers = toString(parseLayers(f.string("layers"), f.where("layers")));
  }
  if (root.has("splats")) readSplats(root, scene);
  if (root.has("camera")) {
    JsonFields f = root.object("camera");
    f.allowOnly({"eye", "target", "up", "fov_y_deg", "near", "projection", "ortho_height"});
    Camera& c = scene.camera;
    c.eye = f.vec3("eye", c.eye);
    c.target = f.vec3("target", c.target);
    c.up = f.vec3("up", c.up);
    if (f.has("projection")) c.projection = parseProjection(f.string("projection"), f.where("projection"));
    if (c.projection == Projection::Orthographic) {
      if (f.has("fov_y_deg"))
        f.fail("fov_y_deg", "is given for an orthographic camera, which has no field of view; give ortho_height");
      if (!f.has("ortho_height") && !(c.orthoHeight > 0.0))
        f.fail("ortho_height", "is missing; an orthographic camera needs the world height its image covers");
      c.orthoHeight = f.number("ortho_height", c.orthoHeight);
      if (!(c.orthoHeight > 0.0) || !std::isfinite(c.orthoHeight))
        f.fail("ortho_height", "is " + std::to_string(c.orthoHeight) + "; it must be a positive finite number of world units");
    } else {
      if (f.has("ortho_height"))
        f.fail("ortho_height", "is given for a perspective camera; set projection to \"orthographic\" or leave it out");
      c.fovYDeg = f.number("fov_y_deg", c.fovYDeg);
      if (!(c.fovYDeg > 0.0 && c.fovYDeg < 180.0))
        f.fail("fov_y_deg", "is " + std::to_string(c.fovYDeg) + "; it must lie strictly between 0 and 180");
    }
    c.nearDepth = f.number("near", c.nearDepth);
    if (c.nearDepth < 0.0) f.fail("near", "is negative; it must be >= 0");
  } else if (!haveCamera && !root.has("source")) {
    if (const std::size_t far = frameSplats(scene)) scene.warnings.push_back(framingWarning(scene, far, origin));
  }
  completeSh(scene);  // splats a generator or the file added after view-dependent colour: none of it
  return scene;
}

Scene loadScene(const std::string& nameOrPath) {
  Scene scene;
  if (isGeneratorName(nameOrPath) && !fs::exists(nameOrPath)) {
    nlohmann::json spec = {{"type", nameOrPath}};
    runGenerator(JsonFields(spec, nameOrPath, "generator"), scene);
  } else if (isDataFile(nameOrPath)) {
    loadDataFile(nameOrPath, scene);
  } else {
    std::error_code ec;
    if (!fs::exists(nameOrPath, ec)) {
      std::string names;
      for (const auto& n : generatorNames()) names += (names.empty() ? "" : ", ") + n;
      throw Error(nameOrPath + ": no such scene file, and not a built-in scene (built-ins: " + names + ")");
    }
    std::ifstream in(nameOrPath, std::ios::binary);
    if (!in) throw Error(nameOrPath + ": cannot be opened for reading");
    std::stringstream text;
    text << in.rdbuf();
    nlohmann::json document;
    try {
      document = nlohmann::json::parse(text.str());
    } catch (const nlohmann::json::parse_error& e) {
      // e.byte is the offset where parsing failed; report it as line and column.
      const std::string s = text.str();
      std::size_t line = 1, column = 1;
      for (std::size_t i = 0; i + 1 < e.byte && i < s.size(); ++i) {
        if (s[i] == '\n') { ++line; column = 1; } else { ++column; }
      }
      const std::size_t at = e.byte > 0 ? e.byte - 1 : 0;
      const bool nonFinite = s.compare(at, 3, "NaN") == 0 || s.compare(at, 3, "nan") == 0 ||
                             s.compare(at, 3, "Inf") == 0 || s.compare(at, 4, "-Inf") == 0 ||
                             s.compare(at, 4, "-NaN") == 0 || s.compare(at, 3, "inf") == 0;
      throw Error(nameOrPath + ": is not valid JSON (line " + std::to_string(line) + ", column " +
                  std::to_string(column) + ")" +
                  (nonFinite ? ": NaN and Infinity are not JSON numbers, and every value must be finite" : ""));
    } catch (const nlohmann::json::out_of_range& e) {
      // Thrown for numbers beyond double's range, such as 1e999.
      const std::string what = e.what();
      const auto quote = what.find('\'');
      const std::string number = quote == std::string::npos ? "" : " " + what.substr(quote);
      throw Error(nameOrPath + ": holds a number too large for a double" + number + "; every value must be finite");
    }
    const std::string baseDir = fs::path(nameOrPath).parent_path().string();
    scene = parseSceneJson(document, nameOrPath, baseDir);
  }
  completeSh(scene);  // a data file's loader may leave splats after its view-dependent colour
  validateScene(scene, scene.name.empty() ? nameOrPath : scene.name);
  return scene;
}

}  // namespace psplat

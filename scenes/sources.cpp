#include "scenes/sources.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "scenes/loaders/classification.h"
#include "scenes/loaders/gltf.h"
#include "scenes/loaders/inv3.h"
#include "scenes/loaders/nifti.h"
#include "scenes/loaders/npz.h"
#include "scenes/loaders/nrrd.h"
#include "scenes/loaders/ply.h"
#include "scenes/loaders/splat_file.h"
#include "scenes/loaders/spz.h"
#include "scenes/loaders/terrain.h"
#include "scenes/scene_loader.h"
#include "model/error.h"

namespace psplat {
namespace fs = std::filesystem;

namespace {

enum class Format { None, Nrrd, Nifti, Inv3, Npz, Ply, Spz, Splat, Gltf };

const char* const kReadable = "(.nrrd, .nhdr, .nii, .nii.gz, .inv3, .npz, .ply, .spz, .splat, .gltf, .glb)";

// The Debian package whose files `path` lies among, for the scenes that read package data: a
// missing file then says what installs it.
const char* debianPackageOf(const std::string& path) {
  if (path.rfind("/usr/share/doc/invesalius-examples/", 0) == 0) return "invesalius-examples";
  if (path.rfind("/usr/share/matplotlib/mpl-data/", 0) == 0) return "python-matplotlib-data";
  return nullptr;
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

Format formatOf(const std::string& path) {
  std::string name = path;
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (endsWith(name, ".nrrd") || endsWith(name, ".nhdr")) return Format::Nrrd;
  if (endsWith(name, ".nii") || endsWith(name, ".nii.gz")) return Format::Nifti;
  if (endsWith(name, ".inv3")) return Format::Inv3;
  if (endsWith(name, ".npz")) return Format::Npz;
  if (endsWith(name, ".ply")) return Format::Ply;
  if (endsWith(name, ".spz")) return Format::Spz;
  if (endsWith(name, ".splat")) return Format::Splat;
  if (endsWith(name, ".gltf") || endsWith(name, ".glb")) return Format::Gltf;
  return Format::None;
}

// `direction`, given in the frame of the default framing view (along +z, +y up), in the frame
// of `view`: the same components along right, up and forward.
glm::dvec3 turnWithView(const glm::dvec3& direction, const FramingView& view) {
  const FramingView standard;
  const glm::dvec3 right0 = glm::cross(standard.forward, standard.up), right = glm::cross(view.forward, view.up);
  return glm::dot(direction, right0) * right + glm::dot(direction, standard.up) * view.up +
         glm::dot(direction, standard.forward) * view.forward;
}

// A volume or height field: a 3D raster is classified, a 2D one becomes terrain.
void loadRaster(Volume raster, const JsonFields* source, const std::string& baseDir, Scene& scene) {
  if (raster.size[2] == 1) {
    if (source && source->has("transfer_function"))
      source->fail("transfer_function", "applies to 3D volumes; " + raster.origin + " is a 2D height field");
    TerrainParams params;
    if (source && source->has("terrain")) params = parseTerrainParams(source->object("terrain"));
    if (params.spacingGiven) {
      raster.spacing.x = params.spacing.x;
      raster.spacing.y = params.spacing.y;
    }
    Volume colors;
    if (!params.colorFile.empty()) {
      fs::path p(params.colorFile);
      if (p.is_relative()) p = fs::path(baseDir) / p;
      colors = loadNrrd(p.string());
    }
    buildTerrain(raster, params.colorFile.empty() ? nullptr : &colors, params, scene);
    flyOverCamera(raster, params, scene);
    return;
  }
  if (raster.components != 1)
    throw Error(raster.origin + ": a volume must hold one value per sample, not " + std::to_string(raster.components));
  if (source && source->has("terrain")) source->fail("terrain", "applies to 2D height fields; " + raster.origin + " is a 3D volume");
  // A patient space is seen as medical viewers show it: from anterior, superior up. Otherwise
  // along +z with +y up.
  FramingView view;
  if (raster.anatomical) {
    view.forward = -raster.anterior;
    view.up = raster.superior;
  }
  TransferFunction tf = defaultTransferFunction(raster);
  Shading shading;
  bool lightGiven = false;
  if (source && source->has("transfer_function")) tf = parseTransferFunction(source->object("transfer_function"), tf);
  if (source && source->has("shading")) {
    const JsonFields fields = source->object("shading");
    shading = parseShading(fields);
    lightGiven = fields.has("light");
  }
  // The default light is set for the default view; it turns with the view, so that a volume
  // seen from anterior is lit as one seen along +z.
  if (!lightGiven) shading.light = turnWithView(shading.light, view);
  classifyVolume(raster, tf, shading, scene);
  if (const std::size_t far = frameSplats(scene, view)) scene.warnings.push_back(framingWarning(scene, far, raster.origin));
}

void load(const std::string& path, Format format, const JsonFields* source, const std::string& baseDir, Scene& scene) {
  scene.name = path;
  auto only = [&](const char* key, const char* kind) {
    if (source && source->has(key)) source->fail(key, std::string("applies to ") + kind + " only");
  };
  if (format != Format::Npz) only("array", ".npz files");
  switch (format) {
    case Format::Nrrd:
      only("samples", "glTF meshes");
      only("seed", "glTF meshes");
      loadRaster(loadNrrd(path), source, baseDir, scene);
      return;
    case Format::Nifti:
    case Format::Inv3:
      only("samples", "glTF meshes");
      only("seed", "glTF meshes");
      only("terrain", "2D height fields (NRRD, .npz)");
      loadRaster(format == Format::Nifti ? loadNifti(path) : loadInv3(path), source, baseDir, scene);
      return;
    case Format::Npz:
      only("samples", "glTF meshes");
      only("seed", "glTF meshes");
      loadRaster(loadNpz(path, source ? source->string("array", "elevation") : "elevation"), source, baseDir, scene);
      return;
    case Format::Ply:
      for (const char* key : {"transfer_function", "terrain", "shading", "samples", "seed"})
        only(key, "volumes, height fields and glTF meshes");
      loadPly(path, scene);
      frameSplats(scene);  // parsePly warns of the splats this leaves out
      return;
    case Format::Spz:
    case Format::Splat:
      for (const char* key : {"transfer_function", "terrain", "shading", "samples", "seed"})
        only(key, "volumes, height fields and glTF meshes");
      if (format == Format::Spz) loadSpz(path, scene);
      else loadSplatFile(path, scene);
      frameSplats(scene);  // the Gaussian sink warns of the splats this leaves out
      return;
    case Format::Gltf: {
      only("transfer_function", "volumes");
      only("terrain", "2D height fields (NRRD, .npz)");
      // glTF's own orientation (the specification's): +y up, the front of an asset facing +z.
      // It is seen from the front, as glTF viewers show it, and lit as the default view is.
      FramingView view;
      view.forward = {0.0, 0.0, -1.0};
      GltfParams params;
      bool lightGiven = false;
      if (source) {
        params.surfaceSamples = source->count("samples", std::uint32_t(params.surfaceSamples), 1, 50000000);
        params.seed = source->count("seed", std::uint32_t(params.seed), 0, 0xffffffffu);
        if (source->has("shading")) {
          const JsonFields fields = source->object("shading");
          params.shading = parseShading(fields);
          lightGiven = fields.has("light");
        }
      }
      if (!lightGiven) params.shading.light = turnWithView(params.shading.light, view);
      loadGltf(path, params, scene);
      frameSplats(scene, view);  // parseGltf warns of the splats this leaves out
      return;
    }
    case Format::None: break;
  }
  throw Error(path + ": is not a data file psplat reads " + kReadable);
}

}  // namespace

bool isDataFile(const std::string& path) { return formatOf(path) != Format::None; }

void loadSource(const JsonFields& source, Scene& scene, const std::string& baseDir) {
  source.allowOnly({"file", "array", "transfer_function", "shading", "terrain", "samples", "seed"});
  fs::path path(source.string("file"));
  if (path.is_relative() && !baseDir.empty()) path = fs::path(baseDir) / path;
  const Format format = formatOf(path.string());
  if (format == Format::None)
    source.fail("file", "is \"" + path.string() + "\", not a data file psplat reads " + kReadable);
  std::error_code ec;
  if (!fs::exists(path, ec)) {
    const char* package = debianPackageOf(path.string());
    source.fail("file", "names \"" + path.string() + "\", which does not exist" +
                            (package ? std::string(" (Debian package ") + package + " holds it; ./setup.sh --data installs it)"
                                     : std::string()));
  }
  const std::string name = scene.name;
  load(path.string(), format, &source, baseDir, scene);
  if (!name.empty()) scene.name = name;
}

void loadDataFile(const std::string& path, Scene& scene) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Error(path + ": no such file");
  load(path, formatOf(path), nullptr, fs::path(path).parent_path().string(), scene);
}

}  // namespace psplat

#include "scenes/sources.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "scenes/loaders/classification.h"
#include "scenes/loaders/gltf.h"
#include "scenes/loaders/nifti.h"
#include "scenes/loaders/nrrd.h"
#include "scenes/loaders/ply.h"
#include "scenes/loaders/terrain.h"
#include "scenes/scene_loader.h"

namespace psplat {
namespace fs = std::filesystem;

namespace {

enum class Format { None, Nrrd, Nifti, Ply, Gltf };

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

Format formatOf(const std::string& path) {
  std::string name = path;
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (endsWith(name, ".nrrd") || endsWith(name, ".nhdr")) return Format::Nrrd;
  if (endsWith(name, ".nii") || endsWith(name, ".nii.gz")) return Format::Nifti;
  if (endsWith(name, ".ply")) return Format::Ply;
  if (endsWith(name, ".gltf") || endsWith(name, ".glb")) return Format::Gltf;
  return Format::None;
}

// A volume or height field: a 3D raster is classified, a 2D one becomes terrain.
void loadRaster(const Volume& raster, const JsonFields* source, const std::string& baseDir, Scene& scene) {
  if (raster.size[2] == 1) {
    if (source && source->has("transfer_function"))
      source->fail("transfer_function", "applies to 3D volumes; " + raster.origin + " is a 2D height field");
    TerrainParams params;
    if (source && source->has("terrain")) params = parseTerrainParams(source->object("terrain"));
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
  TransferFunction tf = defaultTransferFunction(raster);
  Shading shading;
  if (source && source->has("transfer_function")) tf = parseTransferFunction(source->object("transfer_function"), tf);
  if (source && source->has("shading")) shading = parseShading(source->object("shading"));
  classifyVolume(raster, tf, shading, scene);
  if (const std::size_t far = frameSplats(scene)) scene.warnings.push_back(framingWarning(scene, far, raster.origin));
}

void load(const std::string& path, Format format, const JsonFields* source, const std::string& baseDir, Scene& scene) {
  scene.name = path;
  auto only = [&](const char* key, const char* kind) {
    if (source && source->has(key)) source->fail(key, std::string("applies to ") + kind + " only");
  };
  switch (format) {
    case Format::Nrrd:
      only("samples", "glTF meshes");
      only("seed", "glTF meshes");
      loadRaster(loadNrrd(path), source, baseDir, scene);
      return;
    case Format::Nifti:
      only("samples", "glTF meshes");
      only("seed", "glTF meshes");
      only("terrain", "2D NRRD height fields");
      loadRaster(loadNifti(path), source, baseDir, scene);
      return;
    case Format::Ply:
      for (const char* key : {"transfer_function", "terrain", "shading", "samples", "seed"})
        only(key, "volumes, height fields and glTF meshes");
      loadPly(path, scene);
      frameSplats(scene);  // parsePly warns of the splats this leaves out
      return;
    case Format::Gltf: {
      only("transfer_function", "volumes");
      only("terrain", "2D NRRD height fields");
      GltfParams params;
      if (source) {
        params.surfaceSamples = source->count("samples", std::uint32_t(params.surfaceSamples), 1, 50000000);
        params.seed = source->count("seed", std::uint32_t(params.seed), 0, 0xffffffffu);
        if (source->has("shading")) params.shading = parseShading(source->object("shading"));
      }
      loadGltf(path, params, scene);
      frameSplats(scene);  // parseGltf warns of the splats this leaves out
      return;
    }
    case Format::None: break;
  }
  throw Error(path + ": is not a data file psplat reads (.nrrd, .nhdr, .nii, .nii.gz, .ply, .gltf, .glb)");
}

}  // namespace

bool isDataFile(const std::string& path) { return formatOf(path) != Format::None; }

void loadSource(const JsonFields& source, Scene& scene, const std::string& baseDir) {
  source.allowOnly({"file", "transfer_function", "shading", "terrain", "samples", "seed"});
  fs::path path(source.string("file"));
  if (path.is_relative() && !baseDir.empty()) path = fs::path(baseDir) / path;
  const Format format = formatOf(path.string());
  if (format == Format::None)
    source.fail("file", "is \"" + path.string() + "\", not a data file psplat reads (.nrrd, .nhdr, .nii, .nii.gz, .ply, .gltf, .glb)");
  std::error_code ec;
  if (!fs::exists(path, ec)) source.fail("file", "names \"" + path.string() + "\", which does not exist");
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

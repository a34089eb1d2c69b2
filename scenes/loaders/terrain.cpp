#include "scenes/loaders/terrain.h"

#include <algorithm>
#include <cmath>

#include "model/ellipsoid.h"
#include "model/error.h"

namespace psplat {

namespace {

constexpr std::size_t kMaxTerrainSplats = 50'000'000;

Ramp<glm::vec3> elevationColorMap() {
  return {{0.0, 0.3, 0.6, 0.85, 1.0},
          {glm::vec3(0.18f, 0.38f, 0.16f), glm::vec3(0.42f, 0.58f, 0.25f), glm::vec3(0.62f, 0.52f, 0.34f),
           glm::vec3(0.55f, 0.45f, 0.38f), glm::vec3(0.95f, 0.95f, 0.95f)}};
}

}  // namespace

TerrainParams parseTerrainParams(const JsonFields& f) {
  f.allowOnly({"color_file", "spacing", "height_scale", "fill_holes", "color_map", "shading"});
  TerrainParams p;
  p.colorFile = f.string("color_file", "");
  if (f.has("spacing")) {
    const nlohmann::json& s = f.raw("spacing");
    const bool pair = s.is_array() && s.size() == 2 && s[0].is_number() && s[1].is_number();
    const double x = pair ? s[0].get<double>() : 0.0, z = pair ? s[1].get<double>() : 0.0;
    if (!(x > 0.0 && z > 0.0 && std::isfinite(x) && std::isfinite(z)))
      f.fail("spacing", "must be [x, z], two positive numbers (the grid spacing along a row and between rows), got " +
                            f.describe(s));
    p.spacingGiven = true;
    p.spacing = {x, z};
  }
  p.heightScale = f.positive("height_scale", p.heightScale);
  p.fillHoles = f.boolean("fill_holes", p.fillHoles);
  if (f.has("color_map")) {
    const nlohmann::json& list = f.array("color_map");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string where = f.where("color_map") + "[" + std::to_string(i) + "]";
      if (!list[i].is_array() || list[i].size() != 2 || !list[i][0].is_number())
        throw Error(where + " must be [elevation in 0..1, [r, g, b]], got " + f.describe(list[i]));
      const double x = list[i][0].get<double>();
      if (!(x >= 0.0 && x <= 1.0) || (!p.colorMap.x.empty() && !(x > p.colorMap.x.back())))
        throw Error(where + " has elevation " + std::to_string(x) + "; elevations must increase within [0, 1]");
      p.colorMap.x.push_back(x);
      p.colorMap.y.push_back(glm::vec3(glm::clamp(jsonVec3(list[i][1], where + " colour"), 0.0, 1.0)));
    }
    if (p.colorMap.x.empty()) f.fail("color_map", "must list at least one point");
  }
  if (f.has("shading")) p.shading = parseShading(f.object("shading"));
  return p;
}

void buildTerrain(const Volume& hf, const Volume* colors, const TerrainParams& params, Scene& scene) {
  const std::size_t nx = hf.size[0], nz = hf.size[1];
  if (hf.size[2] != 1 || hf.components != 1)
    throw Error(hf.origin + ": a height field must be a 2D raster of one value per sample");
  if (colors && (colors->size[0] != nx || colors->size[1] != nz || colors->size[2] != 1 || colors->components != 3))
    throw Error(colors->origin + ": the terrain colour image must be 3 x " + std::to_string(nx) + " x " +
                std::to_string(nz) + " to match the height field " + hf.origin);
  const double sx = hf.spacing.x, sz = hf.spacing.y;
  const double step = std::min(sx, sz);  // vertical distance between stacked hole-filling splats
  auto height = [&](std::size_t i, std::size_t j) { return double(hf.at(i, j, 0)) * params.heightScale; };
  double lo = INFINITY, hi = -INFINITY;
  for (float h : hf.samples) {
    lo = std::min(lo, double(h) * params.heightScale);
    hi = std::max(hi, double(h) * params.heightScale);
  }
  float colorScale = 1.0f;
  if (colors) {
    const float maxValue = *std::max_element(colors->samples.begin(), colors->samples.end());
    if (maxValue > 1.0f) colorScale = 1.0f / 255.0f;
  }
  const Ramp<glm::vec3> map = params.colorMap.x.empty() ? elevationColorMap() : params.colorMap;
  scene.splats.reserve(scene.splats.size() + nx * nz);
  for (std::size_t j = 0; j < nz; ++j)
    for (std::size_t i = 0; i < nx; ++i) {
      const double h = height(i, j);
      const std::size_t i0 = i > 0 ? i - 1 : i, i1 = i + 1 < nx ? i + 1 : i;
      const std::size_t j0 = j > 0 ? j - 1 : j, j1 = j + 1 < nz ? j + 1 : j;
      const double dhdx = i1 > i0 ? (height(i1, j) - height(i0, j)) / (double(i1 - i0) * sx) : 0.0;
      const double dhdz = j1 > j0 ? (height(i, j1) - height(i, j0)) / (double(j1 - j0) * sz) : 0.0;
      const glm::vec3 normal = glm::vec3(glm::normalize(glm::dvec3(-dhdx, 1.0, -dhdz)));
      glm::vec3 base;
      if (colors) {
        const std::size_t n = hf.index(i, j, 0) * 3;
        base = glm::clamp(glm::vec3(colors->samples[n], colors->samples[n + 1], colors->samples[n + 2]) * colorScale,
                          0.0f, 1.0f);
      } else {
        base = map(hi > lo ? (h - lo) / (hi - lo) : 0.0);
      }
      Splat s;
      s.position = {double(i) * sx, h, double(j) * sz};
      s.color = params.shading.shade(base, normal);
      s.normal = normal;
      scene.splats.push_back(s);
      if (!params.fillHoles) continue;
      const double lowest = std::min({height(i0, j), height(i1, j), height(i, j0), height(i, j1)});
      if ((h - lowest) / step > double(kMaxTerrainSplats - scene.splats.size()))
        throw Error(hf.origin + ": filling the holes needs more than " + std::to_string(kMaxTerrainSplats) +
                    " splats; lower terrain.height_scale or set terrain.fill_holes to false");
      for (double y = h - step; y > lowest; y -= step) {
        s.position.y = y;
        scene.splats.push_back(s);
      }
    }
  scene.spacing = std::max(sx, sz);
  scene.kernel.radius = 2.0 * scene.spacing;
  completeShapes(scene);  // spheres, where the scene already has ellipsoids
}

void flyOverCamera(const Volume& hf, const TerrainParams& params, Scene& scene) {
  const double width = double(hf.size[0] - 1) * hf.spacing.x, depth = double(hf.size[1] - 1) * hf.spacing.y;
  double hi = -INFINITY, sum = 0.0;
  for (float h : hf.samples) {
    hi = std::max(hi, double(h) * params.heightScale);
    sum += double(h) * params.heightScale;
  }
  const double mean = sum / double(hf.samples.size());
  const double extent = std::max(width, depth);
  scene.camera.eye = {0.5 * width, hi + 0.04 * extent, -0.08 * extent};
  scene.camera.target = {0.5 * width, mean, 0.5 * depth};
  scene.camera.up = {0.0, 1.0, 0.0};
  scene.camera.fovYDeg = 60.0;
  scene.camera.nearDepth = 1e-3 * extent;
}

}  // namespace psplat

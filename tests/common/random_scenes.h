// The small scenes the hardware-model tests draw: a small checkerboard (60 x 80 splats of alpha
// 0.7 in 5 x 5 squares, seen at 64 x 48 from low over the near edge, moved as a whole to
// `origin`), and random splat sets, as spheres or ellipsoids.
#pragma once

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include "model/ellipsoid.h"
#include "scenes/generators.h"

namespace psplat::test {

// The data file that scenes/`sceneFile` reads (its source.file, relative to scenes/) when it is
// not there; empty when it is or the scene reads none. Tests of the data scenes skip naming it:
// head_ct.json and terrain.json read Debian packages' files (./setup.sh --data),
// confocal_nuclei.json the shared data beside the repository.
inline std::string missingSceneData(const std::string& sceneFile) {
  const std::filesystem::path scenes = std::filesystem::path(PSPLAT_SOURCE_DIR) / "scenes";
  std::ifstream in(scenes / sceneFile);
  const nlohmann::json document = nlohmann::json::parse(in, nullptr, false);
  if (!document.is_object() || !document.contains("source") || !document["source"].contains("file")) return "";
  std::filesystem::path file = document["source"]["file"].get<std::string>();
  if (file.is_relative()) file = scenes / file;
  return std::filesystem::exists(file) ? "" : file.lexically_normal().string();
}

inline Scene smallCheckerboard(glm::dvec3 origin = glm::dvec3(0.0)) {
  Scene scene;
  CheckerboardParams p;
  p.columns = 60;
  p.rows = 80;
  p.square = 5;
  p.alpha = 0.7f;
  generateCheckerboard(p, scene);
  scene.image = {64, 48};
  scene.camera.eye = origin + glm::dvec3(30.0, 20.0, -15.0);
  scene.camera.target = origin + glm::dvec3(30.0, 0.0, 40.0);
  for (Splat& s : scene.splats) s.position += origin;
  return scene;
}

// `count` random splats in a 64 x 48 view down +z: depths 0.5 to 200, centres up to 1.2 times
// the half-width off axis (some take the quad path), radii 0.05 to 10 and a few to 40 world
// units, random colours, alphas from 1 down to 1e-4; with `ellipsoids`, random rotations and
// semi-axes from 0.01 to 1.5 times the radius.
inline Scene randomSplats(unsigned seed, int count, bool ellipsoids = false) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Scene scene;
  scene.name = "random" + std::to_string(seed);
  scene.image = {64, 48};
  scene.camera.eye = {0, 0, 0};
  scene.camera.target = {0, 0, 1};
  scene.camera.fovYDeg = 70.0;
  scene.camera.nearDepth = 0.3;
  scene.spacing = 0.5;
  for (int i = 0; i < count; ++i) {
    Splat s;
    const double z = 0.5 + 200.0 * unit(random);
    s.position = {(2 * unit(random) - 1) * 1.2 * z, (2 * unit(random) - 1) * 0.85 * z, z};
    s.color = {float(unit(random)), float(unit(random)), float(unit(random))};
    s.alpha = float(std::pow(10.0, -4.0 * unit(random)));
    s.radius = float(unit(random) < 0.97 ? std::pow(10.0, -1.3 + 2.3 * unit(random)) : 5.0 + 35.0 * unit(random));
    if (ellipsoids) {
      const glm::dquat q(unit(random) - 0.5, unit(random) - 0.5, unit(random) - 0.5, unit(random) - 0.5);
      const double r = s.radius / 3.0;
      const glm::dvec3 sigma(r * (unit(random) < 0.2 ? 0.01 : 0.3 + unit(random)), r * (0.3 + unit(random)), r * 1.5);
      const SplatShape shape = *shapeFromScaleRotation(sigma, q, nullptr);
      s.radius = float(largestRadius(shape));
      scene.shapes.push_back(shape);
    }
    scene.splats.push_back(s);
  }
  return scene;
}

// `scene`'s splats as ellipsoids (drawn from their own generator, seeded `seed`): random
// rotations, semi-axes from 0.01 to 1.5 times each splat's radius (some a hundred times thinner
// than they are long), each radius then the ellipsoid's largest.
inline Scene withRandomShapes(Scene scene, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (Splat& s : scene.splats) {
    const glm::dquat q(unit(random) - 0.5, unit(random) - 0.5, unit(random) - 0.5, unit(random) - 0.5);
    const double r = s.radius / 3.0;
    const glm::dvec3 sigma(r * (unit(random) < 0.2 ? 0.01 : 0.3 + unit(random)), r * (0.3 + unit(random)), r * 1.5);
    const SplatShape shape = *shapeFromScaleRotation(sigma, q, nullptr);
    s.radius = float(largestRadius(shape));
    scene.shapes.push_back(shape);
  }
  scene.name += "-ellipsoids";
  return scene;
}

}  // namespace psplat::test

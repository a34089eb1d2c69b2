// The random splat sets the tests draw, from one generator whose ranges each test chooses.
// RandomSplats' defaults are the hardware-model tests' set: `count` splats in a 64 x 48 view
// down +z, depths 0.5 to 200.5, centres up to 1.2 times the half-width off axis (some take the
// quad path), radii 0.05 to 10 and a few 5 to 40 world units, random colours, alphas from 1 down
// to 1e-4; with `ellipsoids`, random rotations and semi-axes from 0.01 to 1.5 times the radius.
//
// Every splat draws, from one std::mt19937 seeded `seed` and in this order: its depth, its two
// offsets, its colour, its alpha, its radius (which range, then the value), then its shape; so a
// set drawn with the same seed and ranges is the same set, bit for bit.
#pragma once

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include <glm/gtc/quaternion.hpp>

#include "model/ellipsoid.h"
#include <psplat/scene.h>

namespace psplat::test {

// A value lo + span * u for u uniform in [0, 1).
struct Spread {
  double lo = 0.0, span = 1.0;
  double at(double u) const { return lo + span * u; }
};

// Ellipsoids' semi-axes, in units of sigma = radius / 3: the first is `thin` for a fraction
// `thinFraction` of the splats and drawn from `axes` otherwise, the second from `axes`, the
// third `longest`; the rotation is a random quaternion.
struct ShapeSpread {
  double thinFraction = 0.2, thin = 0.01;
  Spread axes{0.3, 1.0};
  double longest = 1.5;
};

struct RandomSplats {
  unsigned seed = 1;
  int count = 1500;
  ImageSize image{64, 48};
  double fovYDeg = 70.0;  // the camera sits at the origin looking down +z
  double nearDepth = 0.3;
  double spacing = 0.5;
  Spread depth{0.5, 200.0};
  // > 0: no splat deeper than where its radius covers this many pixels (footprints that point
  // sampling measures well); its depth is drawn from depth.lo up to there.
  double minFootprintPx = 0.0;
  double depthStep = 0.0;         // > 0: depths rounded down to multiples of it
  int tieEvery = 0;               // > 0: every tieEvery-th splat takes its predecessor's depth
  glm::dvec2 offAxis{1.2, 0.85};  // |x| up to offAxis.x * depth, |y| up to offAxis.y * depth
  Spread log10Alpha{0.0, -4.0};
  double smallFraction = 0.97;  // radius 10^log10Radius for these, uniform in largeRadius for the rest
  Spread log10Radius{-1.3, 2.3};
  Spread largeRadius{5.0, 35.0};
  bool ellipsoids = false;
  ShapeSpread shapes;
};

// A uniformly random rotation: a normalised quaternion of four normal deviates.
template <class Engine>
glm::dmat3 randomRotation(Engine& random) {
  std::normal_distribution<double> normal;
  const glm::dquat q = glm::normalize(glm::dquat(normal(random), normal(random), normal(random), normal(random)));
  return glm::mat3_cast(q);
}

// A random ellipsoid for a splat of `radius`, drawn from `random`. Its quaternion's parts are
// uniform in [-0.5, 0.5): not a uniformly random rotation, but the one these sets were drawn with.
inline SplatShape randomShape(std::mt19937& random, double radius, const ShapeSpread& spread = {}) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const glm::dquat q(unit(random) - 0.5, unit(random) - 0.5, unit(random) - 0.5, unit(random) - 0.5);
  const double r = radius / 3.0;
  const glm::dvec3 sigma(r * (unit(random) < spread.thinFraction ? spread.thin : spread.axes.at(unit(random))),
                         r * spread.axes.at(unit(random)), r * spread.longest);
  return *shapeFromScaleRotation(sigma, q, nullptr);
}

inline Scene randomSplats(const RandomSplats& p) {
  std::mt19937 random(p.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Scene scene;
  scene.name = "random" + std::to_string(p.seed);
  scene.image = p.image;
  scene.camera.eye = {0, 0, 0};
  scene.camera.target = {0, 0, 1};
  scene.camera.fovYDeg = p.fovYDeg;
  scene.camera.nearDepth = p.nearDepth;
  scene.spacing = p.spacing;
  const double focalPx = 0.5 * p.image.height / std::tan(0.5 * p.fovYDeg * M_PI / 180.0);
  for (int i = 0; i < p.count; ++i) {
    Splat s;
    const double uz = unit(random), ux = unit(random), uy = unit(random);
    s.color = {float(unit(random)), float(unit(random)), float(unit(random))};
    s.alpha = float(std::pow(10.0, p.log10Alpha.at(unit(random))));
    s.radius = float(unit(random) < p.smallFraction ? std::pow(10.0, p.log10Radius.at(unit(random)))
                                                    : p.largeRadius.at(unit(random)));
    Spread depth = p.depth;
    if (p.minFootprintPx > 0.0) depth.span = std::min(depth.span, s.radius * focalPx / p.minFootprintPx - depth.lo);
    double z = depth.at(uz);
    if (p.depthStep > 0.0) z = std::floor(z / p.depthStep) * p.depthStep;
    if (p.tieEvery > 0 && i % p.tieEvery == p.tieEvery - 1) z = scene.splats.back().position.z;
    s.position = {(2 * ux - 1) * p.offAxis.x * z, (2 * uy - 1) * p.offAxis.y * z, z};
    if (p.ellipsoids) {
      const SplatShape shape = randomShape(random, s.radius, p.shapes);
      s.radius = float(largestRadius(shape));
      scene.shapes.push_back(shape);
    }
    scene.splats.push_back(s);
  }
  return scene;
}

// `scene`'s splats as ellipsoids drawn from their own generator, seeded `seed`, each radius
// then the ellipsoid's largest.
inline Scene withRandomShapes(Scene scene, unsigned seed, const ShapeSpread& spread = {}) {
  std::mt19937 random(seed);
  for (Splat& s : scene.splats) {
    const SplatShape shape = randomShape(random, s.radius, spread);
    s.radius = float(largestRadius(shape));
    scene.shapes.push_back(shape);
  }
  scene.name += "-ellipsoids";
  return scene;
}

// `scene` with view-dependent colour of `degree`: every coefficient uniform in
// [-amplitude, amplitude], seeded `seed` (a 3DGS capture's lie mostly within +-0.5).
inline Scene withRandomSh(Scene scene, std::uint32_t degree, unsigned seed, float amplitude = 0.4f) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> coefficient(-amplitude, amplitude);
  scene.shDegree = degree;
  scene.sh.resize(scene.splats.size() * 3 * ((degree + 1) * (degree + 1) - 1));
  for (float& c : scene.sh) c = coefficient(random);
  scene.name += "-sh" + std::to_string(degree);
  return scene;
}

}  // namespace psplat::test

// Splats on the view axis, for the layer tests' closed forms: the eye at the origin looking down
// +z at 5 x 5 pixels, so that pixel (2, 2)'s centre lies on the axis, and splats placed along it.
#pragma once

#include <utility>
#include <vector>

#include <psplat/scene.h>

namespace psplat::test {

// `splats` seen along the axis with a Gaussian scene kernel of `kernelRadius`.
inline Scene axisScene(std::vector<Splat> splats, double kernelRadius = 1.0) {
  Scene scene;
  scene.camera.eye = {0, 0, 0};
  scene.camera.target = {0, 0, 1};
  scene.camera.up = {0, -1, 0};
  scene.camera.fovYDeg = 90.0;
  scene.image = {5, 5};
  scene.kernel = {KernelType::Gaussian, kernelRadius};
  scene.splats = std::move(splats);
  return scene;
}

// A splat on the axis at depth z.
inline Splat axisSplat(double z, float alpha, glm::vec3 normal = glm::vec3(0.0f)) {
  Splat s;
  s.position = {0, 0, z};
  s.alpha = alpha;
  s.normal = normal;
  return s;
}

}  // namespace psplat::test

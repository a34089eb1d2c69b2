// One splat seen from the origin down +z (y down the image) in a 64 x 64 image, xray, with a
// 90-degree field of view (f = 32 pixels): the reference tests' closed-form scene.
#pragma once

#include <glm/glm.hpp>
#include <psplat/scene.h>

namespace psplat::test {

inline Scene oneSplatScene(KernelType kernel, glm::dvec3 position, double radius) {
  Scene scene;
  scene.camera.eye = {0, 0, 0};
  scene.camera.target = {0, 0, 1};
  scene.camera.up = {0, -1, 0};
  scene.camera.fovYDeg = 90.0;  // f = 32 at 64 rows
  scene.camera.nearDepth = 0.01;
  scene.image = {64, 64};
  scene.kernel = {kernel, radius};
  scene.composite = Composite::Xray;
  Splat s;
  s.position = position;
  s.alpha = 0.6f;
  s.color = {1.0f, 0.5f, 0.25f};
  scene.splats = {s};
  return scene;
}

}  // namespace psplat::test

// The small checkerboard the hardware-model tests draw: 60 x 80 splats of alpha 0.7 in 5 x 5
// squares, seen at 64 x 48 from low over the near edge, moved as a whole to `origin`.
#pragma once

#include "scenes/generators.h"

namespace psplat::test {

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

}  // namespace psplat::test

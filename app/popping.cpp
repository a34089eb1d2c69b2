#include "app/popping.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "hwmodel/draw_list.h"
#include "model/error.h"

namespace psplat::tradeoff {

bool isBuiltinPath(const std::string& name) { return name == "orbit" || name == "dolly"; }

std::vector<Camera> builtinPath(const std::string& name, const Camera& camera, int frames) {
  if (!isBuiltinPath(name))
    throw Error("\"" + name + "\" is not a built-in camera path; they are orbit and dolly (or give a FILE.json)");
  if (frames < 2) throw Error("a camera path for popping needs at least 2 frames; --frames is " + std::to_string(frames));
  std::vector<Camera> path;
  const glm::dvec3 offset = camera.eye - camera.target;
  for (int i = 0; i < frames; ++i) {
    Camera c = camera;
    if (name == "orbit") {
      const glm::dmat4 turn = glm::rotate(glm::dmat4(1.0), glm::radians(0.5 * i), glm::normalize(camera.up));
      c.eye = camera.target + glm::dvec3(turn * glm::dvec4(offset, 0.0));
    } else {
      c.eye = camera.eye - 0.01 * i * offset;
    }
    path.push_back(c);
  }
  return path;
}

Popping measurePopping(const Scene& sceneIn, const hw::SplatUnitConfig& unitIn, KernelType kernel,
                       const std::vector<Camera>& path, double maxPointSize) {
  hw::SplatUnitConfig unit = unitIn;
  unit.model = unit.reference = true;
  Scene scene = sceneIn;
  std::vector<double> previous;  // the error image of the frame before
  double sum = 0.0, largest = 0.0;
  std::size_t count = 0;
  for (std::size_t f = 0; f < path.size(); ++f) {
    scene.camera = path[f];
    const hw::DrawList list = hw::prepareDrawList(scene, false, maxPointSize);
    const hw::SimulationResult r = hw::simulate(list, kernel, hw::blendOperatorFor(scene.composite), unit);
    std::vector<double> error(r.model.size());
    for (std::size_t i = 0; i < error.size(); ++i) error[i] = r.model[i] - r.reference[i];
    if (f > 0)
      for (std::size_t i = 0; i < error.size(); ++i) {
        const double change = std::abs(error[i] - previous[i]);
        sum += change;
        largest = std::max(largest, change);
        ++count;
      }
    previous = std::move(error);
  }
  return {count ? sum / double(count) : 0.0, largest * 255.0};
}

}  // namespace psplat::tradeoff

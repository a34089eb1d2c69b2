#include "app/viewer/camera_path.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "scenes/json_fields.h"
#include "model/error.h"

namespace psplat {

std::vector<Camera> readCameraPath(const std::string& path, const Camera& defaults) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot be opened for reading");
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json document;
  try {
    document = nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::exception& e) {
    throw Error(path + ": is not a valid camera path (not JSON: " + std::string(e.what()) + ")");
  }
  if (!document.is_object()) throw Error(path + ": is not a camera path; it must be a JSON object with \"cameras\"");
  const JsonFields root(document, path, "");
  root.allowOnly({"cameras"});
  const nlohmann::json& list = root.array("cameras");
  if (list.empty()) throw Error(path + ": field cameras is empty; a camera path needs at least one camera");
  std::vector<Camera> cameras;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string field = "cameras[" + std::to_string(i) + "]";
    if (!list[i].is_object()) throw Error(path + ": field " + field + " is not an object with eye and target");
    const JsonFields f(list[i], path, field);
    f.allowOnly({"eye", "target", "up", "fov_y_deg", "ortho_height"});
    Camera c = defaults;  // the scene's projection: a path moves the camera, it does not change its kind
    c.eye = f.vec3("eye");
    c.target = f.vec3("target");
    c.up = f.vec3("up", defaults.up);
    c.fovYDeg = f.number("fov_y_deg", defaults.fovYDeg);
    if (!(c.fovYDeg > 0.0 && c.fovYDeg < 180.0))
      f.fail("fov_y_deg", "is " + std::to_string(c.fovYDeg) + "; it must lie strictly between 0 and 180");
    if (defaults.projection == Projection::Orthographic) {
      c.orthoHeight = f.number("ortho_height", defaults.orthoHeight);
      if (!(c.orthoHeight > 0.0 && std::isfinite(c.orthoHeight)))
        f.fail("ortho_height", "is " + std::to_string(c.orthoHeight) + "; it must be a positive number of world units");
    } else if (list[i].contains("ortho_height")) {
      f.fail("ortho_height", "is given, but the scene's camera is perspective; a camera path keeps the scene's "
                             "projection (set camera.projection to orthographic in the scene)");
    }
    const glm::dvec3 view = c.target - c.eye;
    if (glm::length(view) <= 0.0) f.fail("target", "is the eye point; the view direction is undefined");
    if (glm::length(glm::cross(view, c.up)) <= 1e-12 * glm::length(view) * glm::length(c.up))
      f.fail("up", "is zero or parallel to the view direction");
    cameras.push_back(c);
  }
  return cameras;
}

std::string cameraPathText(const std::vector<Camera>& cameras) {
  // nlohmann prints doubles with the shortest text that reads back exactly.
  nlohmann::json list = nlohmann::json::array();
  const auto vec = [](const glm::dvec3& v) { return nlohmann::json::array({v.x, v.y, v.z}); };
  for (const Camera& c : cameras) {
    nlohmann::json camera = {{"eye", vec(c.eye)}, {"target", vec(c.target)}, {"up", vec(c.up)}, {"fov_y_deg", c.fovYDeg}};
    if (c.projection == Projection::Orthographic) camera["ortho_height"] = c.orthoHeight;
    list.push_back(camera);
  }
  // One camera a line: a path of thousands of frames stays readable and diffable.
  std::string text = "{\"cameras\": [\n";
  for (std::size_t i = 0; i < list.size(); ++i) text += "  " + list[i].dump() + (i + 1 < list.size() ? ",\n" : "\n");
  return text + "]}\n";
}

}  // namespace psplat

#include "model/scene.h"

#include <cmath>
#include <sstream>

namespace psplat {

const char* toString(KernelType t) { return t == KernelType::Gaussian ? "gaussian" : "cubic"; }
const char* toString(AAMode m) {
  switch (m) {
    case AAMode::None: return "none";
    case AAMode::Swan: return "swan";
    case AAMode::Ewa: return "ewa";
    case AAMode::Mip: return "mip";
  }
  return "?";
}
const char* toString(FootprintMode m) {
  switch (m) {
    case FootprintMode::Plane: return "plane";
    case FootprintMode::Ray: return "ray";
    case FootprintMode::Exact: return "exact";
  }
  return "?";
}
const char* toString(Composite c) { return c == Composite::Over ? "over" : c == Composite::Under ? "under" : "xray"; }
const char* toString(Backend b) { return b == Backend::Raster ? "raster" : "compute"; }

KernelType parseKernelType(const std::string& name, const std::string& what) {
  if (name == "gaussian") return KernelType::Gaussian;
  if (name == "cubic") return KernelType::Cubic;
  throw Error(what + " is \"" + name + "\"; it must be gaussian or cubic");
}
AAMode parseAAMode(const std::string& name, const std::string& what) {
  if (name == "none") return AAMode::None;
  if (name == "swan") return AAMode::Swan;
  if (name == "ewa") return AAMode::Ewa;
  if (name == "mip") return AAMode::Mip;
  throw Error(what + " is \"" + name + "\"; it must be none, swan, ewa or mip");
}
FootprintMode parseFootprintMode(const std::string& name, const std::string& what) {
  if (name == "plane") return FootprintMode::Plane;
  if (name == "ray") return FootprintMode::Ray;
  if (name == "exact") return FootprintMode::Exact;
  throw Error(what + " is \"" + name + "\"; it must be plane, ray or exact");
}
Composite parseComposite(const std::string& name, const std::string& what) {
  if (name == "over") return Composite::Over;
  if (name == "xray") return Composite::Xray;
  if (name == "under") return Composite::Under;
  throw Error(what + " is \"" + name + "\"; it must be over, under or xray");
}
Backend parseBackend(const std::string& name, const std::string& what) {
  if (name == "raster") return Backend::Raster;
  if (name == "compute") return Backend::Compute;
  throw Error(what + " is \"" + name + "\"; it must be raster or compute");
}

namespace {
bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
std::string str(const glm::dvec3& v) {
  std::ostringstream s;
  s << "[" << v.x << ", " << v.y << ", " << v.z << "]";
  return s.str();
}
}  // namespace

void validateScene(const Scene& scene, const std::string& origin) {
  const std::string at = origin + ": ";
  if (!finite(scene.camera.eye)) throw Error(at + "camera.eye is " + str(scene.camera.eye) + "; it must be finite");
  if (!finite(scene.camera.target))
    throw Error(at + "camera.target is " + str(scene.camera.target) + "; it must be finite");
  if (!finite(scene.camera.up)) throw Error(at + "camera.up is " + str(scene.camera.up) + "; it must be finite");
  const glm::dvec3 view = scene.camera.target - scene.camera.eye;
  if (glm::length(view) <= 0.0)
    throw Error(at + "camera.eye and camera.target are the same point " + str(scene.camera.eye) +
                "; the view direction is undefined");
  if (glm::length(glm::cross(view, scene.camera.up)) <= 1e-12 * glm::length(view) * glm::length(scene.camera.up))
    throw Error(at + "camera.up " + str(scene.camera.up) + " is zero or parallel to the view direction");
  if (!(scene.camera.fovYDeg > 0.0 && scene.camera.fovYDeg < 180.0))
    throw Error(at + "camera.fov_y_deg is " + std::to_string(scene.camera.fovYDeg) +
                "; it must lie strictly between 0 and 180");
  if (!(scene.camera.nearDepth >= 0.0) || !std::isfinite(scene.camera.nearDepth))
    throw Error(at + "camera.near is " + std::to_string(scene.camera.nearDepth) + "; it must be finite and >= 0");
  if (scene.image.width == 0 || scene.image.height == 0)
    throw Error(at + "image size is " + std::to_string(scene.image.width) + "x" +
                std::to_string(scene.image.height) + "; both sides must be at least 1 pixel");
  if (scene.image.width > 16384 || scene.image.height > 16384)
    throw Error(at + "image size is " + std::to_string(scene.image.width) + "x" +
                std::to_string(scene.image.height) + "; the largest supported side is 16384 pixels");
  if (!(scene.spacing > 0.0) || !std::isfinite(scene.spacing))
    throw Error(at + "spacing is " + std::to_string(scene.spacing) + "; it must be a positive finite number");
  if (!(scene.kernel.radius > 0.0) || !std::isfinite(scene.kernel.radius))
    throw Error(at + "kernel.radius is " + std::to_string(scene.kernel.radius) +
                "; it must be a positive finite number");
  if (!scene.shapes.empty() && scene.shapes.size() != scene.splats.size())
    throw Error(at + "has " + std::to_string(scene.shapes.size()) + " ellipsoid shapes for " +
                std::to_string(scene.splats.size()) + " splats; there must be one per splat or none");
  for (std::size_t i = 0; i < scene.shapes.size(); ++i) {
    const SplatShape& shape = scene.shapes[i];
    for (int a = 0; a < 3; ++a) {
      const float length = glm::length(shape.axes[a]);
      if (!(shape.radii[a] > 0.0f) || !std::isfinite(shape.radii[a]) || !(std::abs(length - 1.0f) < 1e-3f))
        throw Error(at + "splats[" + std::to_string(i) + "] has an ellipsoid whose axis " + std::to_string(a) +
                    " is not a unit vector with a positive finite radius");
    }
  }
  for (std::size_t i = 0; i < scene.splats.size(); ++i) {
    const Splat& s = scene.splats[i];
    const std::string which = at + "splats[" + std::to_string(i) + "].";
    if (!finite(s.position)) throw Error(which + "position is " + str(s.position) + "; it must be finite");
    if (!finite(s.color)) throw Error(which + "color is not finite");
    if (!(s.alpha >= 0.0f && s.alpha <= 1.0f))
      throw Error(which + "alpha is " + std::to_string(s.alpha) + "; it must lie in [0, 1]");
    if (!(s.radius >= 0.0f) || !std::isfinite(s.radius))
      throw Error(which + "radius is " + std::to_string(s.radius) + "; it must be finite and >= 0 (0: the kernel's)");
  }
}

}  // namespace psplat

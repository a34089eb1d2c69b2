#include <psplat/scene.h>
#include "model/scene_checks.h"

#include <cmath>
#include <sstream>

#include "model/names.h"
#include "model/error.h"

namespace psplat {

namespace {
constexpr Named<KernelType> kKernelNames[] = {{KernelType::Gaussian, "gaussian"}, {KernelType::Cubic, "cubic"}};
constexpr Named<AAMode> kAANames[] = {
    {AAMode::None, "none"}, {AAMode::Swan, "swan"}, {AAMode::Ewa, "ewa"}, {AAMode::Mip, "mip"}};
constexpr Named<FootprintMode> kFootprintNames[] = {
    {FootprintMode::Plane, "plane"}, {FootprintMode::Ray, "ray"}, {FootprintMode::Exact, "exact"}};
constexpr Named<Composite> kCompositeNames[] = {
    {Composite::Over, "over"}, {Composite::Under, "under"}, {Composite::Xray, "xray"}};
constexpr Named<Backend> kBackendNames[] = {{Backend::Raster, "raster"}, {Backend::Compute, "compute"}};
constexpr Named<Projection> kProjectionNames[] = {{Projection::Perspective, "perspective"},
                                                  {Projection::Orthographic, "orthographic"}};
}  // namespace

const char* toString(KernelType t) { return nameIn(kKernelNames, t); }
const char* toString(AAMode m) { return nameIn(kAANames, m); }
const char* toString(FootprintMode m) { return nameIn(kFootprintNames, m); }
const char* toString(Composite c) { return nameIn(kCompositeNames, c); }
const char* toString(Backend b) { return nameIn(kBackendNames, b); }
const char* toString(Projection p) { return nameIn(kProjectionNames, p); }

KernelType parseKernelType(const std::string& name, const std::string& what) {
  return parseIn(kKernelNames, name, what);
}
AAMode parseAAMode(const std::string& name, const std::string& what) { return parseIn(kAANames, name, what); }
FootprintMode parseFootprintMode(const std::string& name, const std::string& what) {
  return parseIn(kFootprintNames, name, what);
}
Composite parseComposite(const std::string& name, const std::string& what) {
  return parseIn(kCompositeNames, name, what);
}
Backend parseBackend(const std::string& name, const std::string& what) { return parseIn(kBackendNames, name, what); }
Projection parseProjection(const std::string& name, const std::string& what) {
  // Named in the issue but not drawn yet: refused by name rather than drawn as a pinhole.
  if (name == "fisheye" || name == "equirectangular")
    throw Error(what + " is \"" + name + "\"; psplat does not draw " + name +
                " projections yet, only perspective or orthographic");
  return parseIn(kProjectionNames, name, what);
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
  if (scene.camera.projection == Projection::Orthographic) {
    if (!(scene.camera.orthoHeight > 0.0) || !std::isfinite(scene.camera.orthoHeight))
      throw Error(at + "camera.ortho_height is " + std::to_string(scene.camera.orthoHeight) +
                  "; an orthographic camera needs a positive finite height in world units");
  } else if (scene.camera.projection != Projection::Perspective) {
    throw Error(at + "camera.projection is " + std::to_string(unsigned(scene.camera.projection)) +
                ", which is not a projection psplat knows; it must be perspective or orthographic");
  } else if (!(scene.camera.fovYDeg > 0.0 && scene.camera.fovYDeg < 180.0))
    throw Error(at + "camera.fov_y_deg is " + std::to_string(scene.camera.fovYDeg) +
                "; it must lie strictly between 0 and 180");
  const glm::dvec2 principal = scene.camera.principalOffset;
  if (!std::isfinite(principal.x) || !std::isfinite(principal.y))
    throw Error(at + "camera principal point offset is [" + std::to_string(principal.x) + ", " +
                std::to_string(principal.y) + "] px; it must be finite");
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
  if (scene.shDegree > 3)
    throw Error(at + "the view-dependent colour's degree (shDegree) is " + std::to_string(scene.shDegree) +
                "; psplat draws spherical harmonics of degree 0 to 3");
  const std::size_t perSplat = 3 * ((scene.shDegree + 1) * (scene.shDegree + 1) - 1);
  if (scene.sh.size() != perSplat * scene.splats.size())
    throw Error(at + "it holds " + std::to_string(scene.sh.size()) + " spherical-harmonic coefficients for " +
                std::to_string(scene.splats.size()) + " splats of degree " + std::to_string(scene.shDegree) +
                "; there must be " + std::to_string(perSplat) + " a splat");
  for (std::size_t i = 0; i < scene.sh.size(); ++i)
    if (!std::isfinite(scene.sh[i]))
      throw Error(at + "splats[" + std::to_string(i / perSplat) + "] has a spherical-harmonic coefficient that is "
                  "not finite");
}

}  // namespace psplat

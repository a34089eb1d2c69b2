#include "scenes/loaders/gaussian_records.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "model/ellipsoid.h"
#include "model/error.h"
#include "model/view_colour.h"
#include "scenes/robust_extent.h"

namespace psplat {

GaussianSink::GaussianSink(const std::string& origin, std::string recordName, std::size_t expected,
                           std::uint32_t shDegree)
    : origin_(origin), recordName_(std::move(recordName)), shDegree_(shDegree) {
  splats_.reserve(expected);
  shapes_.reserve(expected);
  recordOf_.reserve(expected);
}

void GaussianSink::add(std::size_t index, const GaussianRecord& r, const float* sh) {
  ++records_;
  const std::string what = recordName_ + " " + std::to_string(index);
  if (!std::isfinite(r.position.x + r.position.y + r.position.z))
    throw Error(origin_ + ": " + what + " has a position that is not finite");
  std::string bad;
  std::string why;
  std::optional<SplatShape> shape = shapeFromScaleRotation(r.sigma, r.rotation, &why);
  if (!shape) bad = why.find("rotation quaternion is zero") != std::string::npos ? "a zero rotation quaternion"
                                                                                  : "scales out of range: " + why;
  else if (!std::isfinite(r.color.x + r.color.y + r.color.z)) bad = "a colour that is not finite";
  else if (!std::isfinite(r.alpha)) bad = "an opacity that is not finite";
  if (!bad.empty()) {
    if (skipped_++ == 0) firstSkipped_ = what + ", has " + bad;
    return;
  }
  Splat s;
  s.position = r.position;
  s.color = shDegree_ > 0 ? glm::vec3(r.color) : glm::vec3(glm::clamp(r.color, 0.0, 1.0));
  if (shDegree_ > 0) sh_.insert(sh_.end(), sh, sh + shFloatsPerSplat(shDegree_));
  s.alpha = float(std::clamp(r.alpha, 0.0, 1.0));
  s.radius = float(largestRadius(*shape));
  splats_.push_back(s);
  shapes_.push_back(*shape);
  recordOf_.push_back(index);
}

void GaussianSink::finish(Scene& scene) {
  if (skipped_ > 0) {
    if (skipped_ == records_)
      throw Error(origin_ + ": none of its " + std::to_string(records_) + " records makes a usable Gaussian; the first, " +
                  firstSkipped_);
    scene.warnings.push_back(origin_ + ": " + std::to_string(skipped_) + " of " + std::to_string(records_) +
                             " records were skipped; the first, " + firstSkipped_);
  }
  const std::size_t first = scene.splats.size();
  addSphereShapes(scene, first);  // splats already in the scene become spheres
  scene.splats.insert(scene.splats.end(), splats_.begin(), splats_.end());
  scene.shapes.insert(scene.shapes.end(), shapes_.begin(), shapes_.end());
  scene.kernel.type = KernelType::Gaussian;
  if (shDegree_ > 0) setSh(scene, first, shDegree_, sh_);
  completeSh(scene);
  if (splats_.empty()) return;
  const std::vector<bool> far = setPointSpacing(scene, first, true);
  std::size_t farCount = 0, firstFar = 0;
  for (std::size_t i = far.size(); i-- > 0;)
    if (far[i]) ++farCount, firstFar = i;
  if (farCount > 0)
    scene.warnings.push_back(origin_ + ": " + std::to_string(farCount) + " of " + std::to_string(far.size()) + " " +
                             recordName_ + "s lie far outside the others (more than " +
                             std::to_string(int(kFarOutIqrs)) +
                             " inter-quartile ranges beyond the quartiles); the first, " + recordName_ + " " +
                             std::to_string(recordOf_[firstFar]) + ", is at " +
                             describePosition(scene.splats[first + firstFar].position) +
                             ". They are kept, but the spacing and the default camera come from the others");
}

}  // namespace psplat

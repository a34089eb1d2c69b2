#include "scenes/robust_extent.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace psplat {

std::vector<bool> farOutFlags(const std::vector<glm::dvec3>& points) {
  const std::size_t n = points.size();
  std::vector<bool> far(n, false);
  if (n < kFarOutMinPoints) return far;
  glm::dvec3 q1(0.0), q3(0.0);
  std::vector<double> axis(n);
  for (int a = 0; a < 3; ++a) {
    for (std::size_t i = 0; i < n; ++i) axis[i] = points[i][a];
    // The order statistics at n/4 and 3n/4: exact enough for a fence ten ranges wide.
    const auto lower = axis.begin() + std::ptrdiff_t(n / 4), upper = axis.begin() + std::ptrdiff_t((3 * n) / 4);
    std::nth_element(axis.begin(), lower, axis.end());
    q1[a] = *lower;
    std::nth_element(axis.begin(), upper, axis.end());
    q3[a] = *upper;
  }
  const glm::dvec3 ranges = q3 - q1;
  const double s = std::max({ranges.x, ranges.y, ranges.z});
  if (!(s > 0.0)) return far;
  const glm::dvec3 lo = q1 - kFarOutIqrs * s, hi = q3 + kFarOutIqrs * s;
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec3& p = points[i];
    far[i] = p.x < lo.x || p.y < lo.y || p.z < lo.z || p.x > hi.x || p.y > hi.y || p.z > hi.z;
  }
  return far;
}

std::vector<bool> farOutFlags(const Scene& scene, std::size_t first, std::size_t end) {
  end = std::min(end, scene.splats.size());
  std::vector<glm::dvec3> points;
  if (first < end) points.reserve(end - first);
  for (std::size_t i = first; i < end; ++i) points.push_back(scene.splats[i].position);
  return farOutFlags(points);
}

std::string describePosition(const glm::dvec3& p) {
  char text[96];
  std::snprintf(text, sizeof(text), "(%.4g, %.4g, %.4g)", p.x, p.y, p.z);
  return text;
}

std::string shortNumber(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.4g", v);
  return text;
}

std::vector<bool> setPointSpacing(Scene& scene, std::size_t first, bool perSplatRadii) {
  const std::vector<bool> far = farOutFlags(scene, first, scene.splats.size());
  std::vector<float> radii;
  if (perSplatRadii)
    for (std::size_t i = first; i < scene.splats.size(); ++i)
      if (!far[i - first] && scene.splats[i].radius > 0.0f) radii.push_back(scene.splats[i].radius);
  if (!radii.empty()) {
    const std::size_t n = radii.size();
    std::nth_element(radii.begin(), radii.begin() + std::ptrdiff_t(n / 2), radii.end());
    scene.spacing = 0.5 * radii[n / 2];
  } else {
    glm::dvec3 lo(INFINITY), hi(-INFINITY);
    std::size_t n = 0;
    for (std::size_t i = first; i < scene.splats.size(); ++i) {
      if (far[i - first]) continue;
      lo = glm::min(lo, scene.splats[i].position);
      hi = glm::max(hi, scene.splats[i].position);
      ++n;
    }
    const double diagonal = glm::length(hi - lo);
    if (n > 0 && diagonal > 0.0 && std::isfinite(diagonal)) scene.spacing = diagonal / std::sqrt(double(n));
  }
  scene.kernel.radius = 2.0 * scene.spacing;
  return far;
}

}  // namespace psplat

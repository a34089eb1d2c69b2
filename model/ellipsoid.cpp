#include "model/ellipsoid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace psplat {
namespace {

bool finite(const glm::dmat3& m) {
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}

std::string number(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

// A float, or infinity beyond float's range (a plain conversion of such a double is undefined).
float toFloat(double v) {
  return v <= double(std::numeric_limits<float>::max()) ? float(v) : std::numeric_limits<float>::infinity();
}

// Shape from a symmetric positive definite "support" matrix Q = M M^T (support x^T Q^-1 x < 1).
std::optional<SplatShape> shapeFromSupport(const glm::dmat3& q, std::string* why) {
  if (!finite(q)) {  // finite entries whose products (M M^T, or 9 S) overflow
    if (why) *why = "is too large: its support overflows double precision";
    return std::nullopt;
  }
  glm::dmat3 vectors;
  glm::dvec3 values;
  symmetricEigen(q, vectors, values);
  if (!(values[0] > 1e-12 * values[2]) || !(values[2] > 0.0) || !std::isfinite(values[2])) {
    if (why)
      *why = "is not positive definite (eigenvalues " + number(values[0]) + ", " + number(values[1]) + ", " +
             number(values[2]) + ")";
    return std::nullopt;
  }
  SplatShape shape;
  for (int i = 0; i < 3; ++i) {
    shape.axes[i] = glm::vec3(glm::normalize(vectors[i]));
    shape.radii[i] = toFloat(std::sqrt(values[i]));
  }
  if (!(shape.radii[0] > 0.0f) || !std::isfinite(shape.radii[2])) {
    if (why) *why = "gives semi-axes outside float range";
    return std::nullopt;
  }
  return shape;
}

}  // namespace

void symmetricEigen(const glm::dmat3& m, glm::dmat3& vectors, glm::dvec3& values) {
  // Scaled by its largest entry, so that the squares below neither overflow nor underflow.
  double scale = 0.0;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) scale = std::max(scale, std::abs(m[c][r]));
  if (!(scale > 0.0) || !std::isfinite(scale)) scale = 1.0;
  double a[3][3];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) a[r][c] = 0.5 * (m[c][r] / scale + m[r][c] / scale);
  double v[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int sweep = 0; sweep < 50; ++sweep) {
    const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
    const double diag = a[0][0] * a[0][0] + a[1][1] * a[1][1] + a[2][2] * a[2][2];
    if (!(off > 1e-30 * diag)) break;
    for (int p = 0; p < 2; ++p)
      for (int q = p + 1; q < 3; ++q) {
        if (a[p][q] == 0.0) continue;
        const double theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
        const double t = (theta >= 0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
        for (int k = 0; k < 3; ++k) {  // a = J^T a J
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < 3; ++k) {
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
        for (int k = 0; k < 3; ++k) {
          const double vkp = v[k][p], vkq = v[k][q];
          v[k][p] = c * vkp - s * vkq;
          v[k][q] = s * vkp + c * vkq;
        }
      }
  }
  int order[3] = {0, 1, 2};
  std::sort(order, order + 3, [&](int i, int j) { return a[i][i] < a[j][j]; });
  for (int i = 0; i < 3; ++i) {
    values[i] = a[order[i]][order[i]] * scale;
    vectors[i] = glm::dvec3(v[0][order[i]], v[1][order[i]], v[2][order[i]]);
  }
}

std::optional<SplatShape> shapeFromCovariance(const glm::dmat3& covariance, std::string* why) {
  if (!finite(covariance)) {
    if (why) *why = "is not finite";
    return std::nullopt;
  }
  double scale = 0.0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) scale = std::max(scale, std::abs(covariance[c][r]));
  for (int c = 0; c < 3; ++c)
    for (int r = c + 1; r < 3; ++r)
      if (std::abs(covariance[c][r] - covariance[r][c]) > 1e-6 * scale) {
        if (why) *why = "is not symmetric";
        return std::nullopt;
      }
  const double k2 = kGaussianSupportSigmas * kGaussianSupportSigmas;
  return shapeFromSupport(covariance * k2, why);
}

std::optional<SplatShape> shapeFromScaleRotation(const glm::dvec3& sigma, const glm::dquat& rotation, std::string* why) {
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(sigma[i]) || !(sigma[i] > 0.0)) {
      if (why) *why = "scale " + std::to_string(i) + " is " + number(sigma[i]) + "; it must be finite and positive";
      return std::nullopt;
    }
  const bool finiteRotation = std::isfinite(rotation.w) && std::isfinite(rotation.x) && std::isfinite(rotation.y) &&
                              std::isfinite(rotation.z);
  // Scaled by its largest component first, so that a finite quaternion of huge or tiny
  // components neither overflows nor underflows on the way to its norm.
  const double largest = std::max({std::abs(rotation.w), std::abs(rotation.x), std::abs(rotation.y), std::abs(rotation.z)});
  const glm::dquat scaled = finiteRotation && largest > 0.0 ? rotation / largest : rotation;
  const double norm = std::sqrt(scaled.w * scaled.w + scaled.x * scaled.x + scaled.y * scaled.y + scaled.z * scaled.z);
  if (!finiteRotation || !(largest > 1e-12)) {
    if (why) *why = "rotation quaternion is " + std::string(finiteRotation ? "zero" : "not finite") +
                    "; it must be a finite, non-zero quaternion";
    return std::nullopt;
  }
  const glm::dmat3 r = glm::mat3_cast(scaled / norm);
  SplatShape shape;
  for (int i = 0; i < 3; ++i) {
    shape.axes[i] = glm::vec3(glm::normalize(r[i]));
    shape.radii[i] = toFloat(kGaussianSupportSigmas * sigma[i]);
    if (!(shape.radii[i] > 0.0f) || !std::isfinite(shape.radii[i])) {
      if (why) *why = "scale " + std::to_string(i) + " is " + number(sigma[i]) + ", outside float range";
      return std::nullopt;
    }
  }
  return shape;
}

std::optional<SplatShape> shapeFromLinearMap(const glm::dmat3& map, std::string* why) {
  if (!finite(map)) {
    if (why) *why = "is not finite";
    return std::nullopt;
  }
  const double det = glm::determinant(map);
  if (!(std::abs(det) > 0.0)) {
    if (why) *why = "is singular";
    return std::nullopt;
  }
  return shapeFromSupport(map * glm::transpose(map), why);
}

SplatShape sphereShape(double radius) {
  SplatShape shape;
  shape.radii = glm::vec3(float(radius));
  return shape;
}

glm::dmat3 gaussianCovariance(const SplatShape& shape) {
  glm::dmat3 s(0.0);
  for (int i = 0; i < 3; ++i) {
    const glm::dvec3 a(shape.axes[i]);
    const double sigma = double(shape.radii[i]) / kGaussianSupportSigmas;
    s += sigma * sigma * glm::outerProduct(a, a);
  }
  return s;
}

double largestRadius(const SplatShape& shape) { return std::max({shape.radii.x, shape.radii.y, shape.radii.z}); }
double smallestRadius(const SplatShape& shape) { return std::min({shape.radii.x, shape.radii.y, shape.radii.z}); }

void addSphereShapes(Scene& scene, std::size_t count) {
  count = std::min(count, scene.splats.size());
  if (scene.shapes.size() >= count) return;
  scene.shapes.reserve(scene.splats.size());
  for (std::size_t i = scene.shapes.size(); i < count; ++i) {
    Splat& s = scene.splats[i];
    if (!(s.radius > 0.0f)) s.radius = float(scene.kernel.radius);
    scene.shapes.push_back(sphereShape(s.radius));
  }
}

void completeShapes(Scene& scene) {
  if (!scene.shapes.empty()) addSphereShapes(scene, scene.splats.size());
}

}  // namespace psplat

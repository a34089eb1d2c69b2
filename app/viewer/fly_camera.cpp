#include "app/viewer/fly_camera.h"

#include <algorithm>
#include <cmath>

namespace psplat {
namespace {

// Rodrigues' rotation of v about the unit axis by `radians`.
glm::dvec3 rotate(const glm::dvec3& v, const glm::dvec3& axis, double radians) {
  const double c = std::cos(radians), s = std::sin(radians);
  return v * c + glm::cross(axis, v) * s + axis * glm::dot(axis, v) * (1.0 - c);
}

}  // namespace

FlyCamera::FlyCamera(const Camera& camera) : camera_(camera) {}

void FlyCamera::move(double right, double up, double forward) {
  const glm::dvec3 f = glm::normalize(camera_.target - camera_.eye);
  // The screen's right is forward x up (core/primitive.cpp: right, down, forward).
  const glm::dvec3 r = glm::normalize(glm::cross(f, camera_.up));
  const glm::dvec3 u = glm::cross(r, f);
  const glm::dvec3 delta = right * r + up * u + forward * f;
  camera_.eye += delta;
  camera_.target += delta;
}

void FlyCamera::turn(double yawDeg, double pitchDeg) {
  const glm::dvec3 view = camera_.target - camera_.eye;
  const double distance = glm::length(view);
  const glm::dvec3 up = glm::normalize(camera_.up);
  glm::dvec3 f = view / distance;
  f = rotate(f, up, -yawDeg * M_PI / 180.0);  // about up, counter-clockwise seen from above turns left
  const double angleFromUp = std::acos(std::clamp(glm::dot(f, up), -1.0, 1.0)) * 180.0 / M_PI;
  const double pitch = std::clamp(pitchDeg, angleFromUp - 179.0, angleFromUp - 1.0);
  const glm::dvec3 r = glm::normalize(glm::cross(f, up));
  f = rotate(f, r, pitch * M_PI / 180.0);
  camera_.target = camera_.eye + f * distance;
}

}  // namespace psplat

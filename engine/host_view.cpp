#include "engine/host_view.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "model/error.h"

namespace psplat {
namespace {

std::string number(double v) {
  std::ostringstream out;
  out.precision(9);
  out << v;
  return out.str();
}

bool nearlyZero(double v, double scale) { return std::abs(v) <= 1e-9 * scale; }

// An orthographic projection, last row 0 0 0 w: clip x = p00 x_e + p30 (and y alike) over w, so
// m = (W/2) |p00 / w| pixels a world unit; p30 / w and p31 / w (an off-centre volume, a jitter
// translated after projecting) move the principal point; z = (p22 z_e + p32) / w is affine in the
// depth. The view direction is the image's: framebuffer right x down.
HostCamera orthographicCamera(const HostView& host, const glm::dvec3 axis[3], const glm::dvec3& eye, double scale) {
  const VkExtent2D extent = host.extent;
  const glm::dmat4& p = host.projection;
  const double w = p[3][3];
  if (!nearlyZero(p[1][0], scale) || !nearlyZero(p[0][1], scale) || !nearlyZero(p[0][2], scale) ||
      !nearlyZero(p[1][2], scale) || !nearlyZero(p[2][0], scale) || !nearlyZero(p[2][1], scale))
    throw Error("the host's orthographic projection is skewed, oblique or mixes x and y into z (an off-diagonal "
                "element of its first three columns is not zero); psplat needs an unskewed parallel projection "
                "along the view axis");
  if (p[0][0] == 0.0 || p[1][1] == 0.0 || p[2][2] == 0.0)
    throw Error("the host's orthographic projection has a zero scale ([0][0], [1][1] or [2][2] is zero)");
  const double mx = 0.5 * extent.width * std::abs(p[0][0] / w), my = 0.5 * extent.height * std::abs(p[1][1] / w);
  if (std::abs(mx - my) > 1e-6 * my)
    throw Error("the host's orthographic projection has non-square pixels on a " + std::to_string(extent.width) +
                "x" + std::to_string(extent.height) + " target (" + number(mx) + " and " + number(my) +
                " px a world unit); its width / height must be the extent's");
  const glm::dvec3 right = (p[0][0] / w > 0 ? 1.0 : -1.0) * axis[0];
  const glm::dvec3 down = (p[1][1] / w > 0 ? 1.0 : -1.0) * axis[1];
  const glm::dvec3 forward = glm::cross(right, down);  // the right-handed eye space's view direction
  HostCamera out;
  out.focalPx = my;
  out.camera.projection = Projection::Orthographic;
  out.camera.orthoHeight = extent.height / my;
  out.camera.principalOffset = {0.5 * extent.width * p[3][0] / w, 0.5 * extent.height * p[3][1] / w};
  // A point at depth d along `forward` has z_e = (forward . axis[2]) d: z = depthScale + depthOffset d.
  const double along = glm::dot(forward, axis[2]) > 0.0 ? 1.0 : -1.0;
  out.depthScale = p[3][2] / w;
  out.depthOffset = along * p[2][2] / w;
  // The depths where z crosses 0 and 1: the visible slab. psplat draws what lies in front of the eye.
  const double d0 = -out.depthScale / out.depthOffset, d1 = (1.0 - out.depthScale) / out.depthOffset;
  if (!(std::max(d0, d1) > 0.0))
    throw Error("the host's orthographic projection puts its whole depth range 0..1 behind the eye along the "
                "image's view direction (depths " + number(std::min(d0, d1)) + " to " + number(std::max(d0, d1)) +
                "); a mirrored view, or near and far on the wrong side");
  out.camera.eye = eye;
  out.camera.target = eye + forward;
  out.camera.up = -down;
  out.camera.nearDepth = std::max(0.0, std::min(d0, d1));
  out.image = {extent.width, extent.height};
  return out;
}

}  // namespace

HostCamera hostCamera(const HostView& host) {
  const VkExtent2D extent = host.extent;
  if (extent.width == 0 || extent.height == 0)
    throw Error("the host's target extent is " + std::to_string(extent.width) + "x" + std::to_string(extent.height) +
                "; both sides must be at least one pixel");
  // glm is column-major: m[column][row].
  const glm::dmat4& v = host.view;
  const glm::dmat4& p = host.projection;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(v[c][r]) || !std::isfinite(p[c][r]))
        throw Error("the host's view or projection matrix has a non-finite element (column " + std::to_string(c) +
                    ", row " + std::to_string(r) + ")");

  // The view: rows of its rotation are the eye axes in world coordinates.
  glm::dvec3 axis[3];
  for (int r = 0; r < 3; ++r) axis[r] = {v[0][r], v[1][r], v[2][r]};
  bool rigid = v[0][3] == 0.0 && v[1][3] == 0.0 && v[2][3] == 0.0 && v[3][3] == 1.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) rigid = rigid && std::abs(glm::dot(axis[i], axis[j]) - (i == j ? 1.0 : 0.0)) <= 1e-6;
  if (!rigid)
    throw Error("the host's view matrix is not a rotation and a translation (its upper 3x3 is not orthonormal or "
                "its last row is not 0 0 0 1); psplat needs a rigid world-to-eye transform");
  const glm::dvec3 translation{v[3][0], v[3][1], v[3][2]};
  const glm::dvec3 eye = -(axis[0] * translation.x + axis[1] * translation.y + axis[2] * translation.z);

  // The projection: clip w = p32 z_e (p[2][3]) with nothing else in the last row.
  const double p00 = p[0][0], p11 = p[1][1], p22 = p[2][2], p23 = p[3][2], p32 = p[2][3];
  const double scale = std::max({std::abs(p00), std::abs(p11), std::abs(p32), std::abs(p[3][3])});
  if (p32 == 0.0 && p[3][3] != 0.0 && nearlyZero(p[0][3], scale) && nearlyZero(p[1][3], scale))
    return orthographicCamera(host, axis, eye, scale);
  if (p32 == 0.0 || !nearlyZero(p[0][3], scale) || !nearlyZero(p[1][3], scale) || !nearlyZero(p[3][3], scale))
    throw Error("the host's projection is not a perspective (its last row must be 0 0 c 0 with c != 0); psplat "
                "draws only perspective views");
  if (!nearlyZero(p[1][0], scale) || !nearlyZero(p[0][1], scale) || !nearlyZero(p[0][2], scale) ||
      !nearlyZero(p[1][2], scale))
    throw Error("the host's projection is skewed or mixes depth into z (an off-diagonal element of its first two "
                "columns is not zero); psplat needs an unskewed perspective");
  // An off-centre frustum or a jitter puts p[2][0] z_e and p[2][1] z_e into clip x and y: an
  // offset in proportion to w, a principal point off the centre. A constant p[3][0], p[3][1]
  // shifts a point by p[3][0] / w, more the nearer it is: no camera has that image.
  if (!nearlyZero(p[3][0], scale) || !nearlyZero(p[3][1], scale))
    throw Error("the host's projection adds a constant to clip x or y (elements [3][0], [3][1] are " + number(p[3][0]) +
                ", " + number(p[3][1]) + "), which in a perspective shifts each point by an amount that depends on "
                "its depth; an off-centre frustum or a jitter belongs in [2][0] and [2][1] (translate after "
                "projecting, P' = T * P)");
  if (p00 == 0.0 || p11 == 0.0)
    throw Error("the host's projection has a zero focal length ([0][0] or [1][1] is zero)");
  const double fx = 0.5 * extent.width * std::abs(p00) / std::abs(p32);
  const double fy = 0.5 * extent.height * std::abs(p11) / std::abs(p32);
  if (std::abs(fx - fy) > 1e-6 * fy)
    throw Error("the host's projection has non-square pixels on a " + std::to_string(extent.width) + "x" +
                std::to_string(extent.height) + " target (focal lengths " + number(fx) + " and " + number(fy) +
                " px); its aspect ratio must be the extent's width / height");

  // Framebuffer x grows with clip x, framebuffer y with clip y (Vulkan), and w > 0 in front.
  const glm::dvec3 right = (p00 > 0 ? 1.0 : -1.0) * axis[0];
  const glm::dvec3 down = (p11 > 0 ? 1.0 : -1.0) * axis[1];
  const glm::dvec3 forward = (p32 > 0 ? 1.0 : -1.0) * axis[2];
  if (glm::dot(glm::cross(right, down), forward) < 0.0)
    throw Error("the host's view and projection mirror the image against psplat's right-handed eye space "
                "(framebuffer right x down points away from the view direction, as with a left-handed look-at and a "
                "y-flipped projection, or an OpenGL projection whose y is not flipped for Vulkan); psplat cannot draw "
                "a mirrored view");

  HostCamera out;
  out.focalPx = fy;
  // ndc x = p00 x_e / (p32 z_e) + p20 / p32: the view axis meets the image p20 / p32 of the
  // half-width right of the centre (and p21 / p32 of the half-height down).
  out.camera.principalOffset = {0.5 * extent.width * p[2][0] / p32, 0.5 * extent.height * p[2][1] / p32};
  // A point at eye depth d (along `forward`) has z_e = sign(p32) d and clip w = |p32| d.
  out.depthScale = p22 / p32;
  out.depthOffset = p23 / std::abs(p32);
  // Near depth: the nearest depth whose z lies in [0, 1] (where z = 0 or z = 1 is crossed).
  double nearDepth = 0.0;
  for (double z : {0.0, 1.0}) {
    const double denominator = z - out.depthScale;
    if (denominator == 0.0) continue;
    const double d = out.depthOffset / denominator;
    if (d > 0.0 && (nearDepth == 0.0 || d < nearDepth)) nearDepth = d;
  }
  if (!(nearDepth > 0.0))
    throw Error("the host's projection puts no depth in front of the eye inside the depth range 0..1 ([2][2] = " +
                number(p22) + ", [3][2] = " + number(p23) + ")");
  out.camera.eye = eye;
  out.camera.target = eye + forward;
  out.camera.up = -down;  // makeView: right = forward x up, down = forward x right
  out.camera.fovYDeg = 2.0 * std::atan(0.5 * extent.height / fy) * 180.0 / M_PI;
  out.camera.nearDepth = nearDepth;
  out.image = {extent.width, extent.height};
  return out;
}

}  // namespace psplat

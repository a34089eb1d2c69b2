#include "core/primitive.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/footprint.h"
#include "model/error.h"
#include "model/view_colour.h"

namespace psplat {

View makeView(const Camera& camera, const ImageSize& image) {
  View view;
  const glm::dvec3 toTarget = camera.target - camera.eye;
  if (glm::length(toTarget) <= 0.0)
    throw Error("camera.eye and camera.target are the same point; the view direction is undefined");
  view.forward = glm::normalize(toTarget);
  glm::dvec3 right = glm::cross(view.forward, camera.up);
  if (glm::length(right) <= 1e-12 * glm::length(camera.up) || glm::length(camera.up) <= 0.0)
    throw Error("camera.up is zero or parallel to the view direction; choose an up vector across it");
  view.right = glm::normalize(right);
  view.down = glm::cross(view.forward, view.right);  // right-handed (right, down, forward)
  if (camera.projection == Projection::Orthographic) {
    if (!(camera.orthoHeight > 0.0) || !std::isfinite(camera.orthoHeight))
      throw Error("camera.ortho_height is " + std::to_string(camera.orthoHeight) +
                  "; an orthographic camera needs a positive finite height in world units");
  } else if (camera.projection != Projection::Perspective) {
    throw Error("camera.projection is " + std::to_string(unsigned(camera.projection)) +
                ", which psplat does not draw; it must be perspective or orthographic");
  } else if (!(camera.fovYDeg > 0.0 && camera.fovYDeg < 180.0)) {
    throw Error("camera.fov_y_deg is " + std::to_string(camera.fovYDeg) +
                "; it must lie strictly between 0 and 180 degrees");
  }
  if (!std::isfinite(camera.principalOffset.x) || !std::isfinite(camera.principalOffset.y))
    throw Error("the camera's principal point offset is not finite; it must be a finite number of pixels");
  view.principalOffset = camera.principalOffset;
  view.eye = camera.eye;
  view.width = image.width;
  view.height = image.height;
  view.projection = camera.projection;
  // Orthographic: m = height / orthoHeight pixels a world unit, the role the focal length's f / d
  // plays in a perspective at every depth (docs/antialiasing.md).
  view.focalPx = camera.projection == Projection::Orthographic
                     ? image.height / camera.orthoHeight
                     : 0.5 * image.height / std::tan(0.5 * camera.fovYDeg * M_PI / 180.0);
  view.nearDepth = camera.nearDepth;
  return view;
}

double kDistance(double focalPx, double spacing) { return focalPx * spacing; }

double filterVariance(AAMode aa) {
  switch (aa) {
    case AAMode::Ewa: return 1.0;
    case AAMode::Mip: return 0.1;
    default: return 0.0;
  }
}

PrimitiveFrame makePrimitiveFrame(const Scene& scene, const PrimitiveSettings& settings, const FrameCamera* camera) {
  PrimitiveFrame frame;
  frame.view = camera ? makeView(camera->camera, camera->image) : makeView(scene.camera, scene.image);
  frame.settings = settings;
  frame.spacing = scene.spacing;
  frame.k = kDistance(frame.view.focalPx, scene.spacing);
  frame.kernelRadius = scene.kernel.radius;
  frame.ellipsoids = !scene.shapes.empty() && !settings.spheres;
  frame.viewColour = scene.shDegree > 0;
  frame.shDegree = drawnShDegree(scene, settings);
  frame.shFloatsPerSplat = std::uint32_t(shFloatsPerSplat(scene.shDegree));
  frame.math = splatFrame64(frame);
  return frame;
}

gpu::FrameParams frameParams(const PrimitiveFrame& frame, int lutEntries) {
  const View& view = frame.view;
  gpu::FrameParams p{};
  p.right = glm::vec4(glm::vec3(view.right), 0.0f);
  p.down = glm::vec4(glm::vec3(view.down), 0.0f);
  p.forward = glm::vec4(glm::vec3(view.forward), float(view.nearDepth));
  p.viewport = glm::vec4(float(view.width), float(view.height), float(view.focalPx), float(frame.k));
  p.lut = glm::vec4(float(lutEntries), float(frame.kernelRadius), float(kernelAxisVariance(frame.settings.kernel)),
                    float(frame.shFloatsPerSplat));
  p.filterParams = glm::vec4(float(frame.math.filterVariance), 0.0f, 0.0f, 0.0f);
  p.principal = glm::vec4(float(view.principalOffset.x), float(view.principalOffset.y), float(view.projection), 0.0f);
  return p;
}

f32::SplatFrame splatFrame32(const gpu::FrameParams& p) { return f32::splatFrameFrom(p); }

f64::SplatFrame splatFrame64(const PrimitiveFrame& frame) {
  f64::SplatFrame f;
  f.right = frame.view.right;
  f.down = frame.view.down;
  f.forward = frame.view.forward;
  f.width = frame.view.width;
  f.height = frame.view.height;
  f.principal = frame.view.principalPoint();
  f.projection = std::uint32_t(frame.view.projection);
  f.focal = frame.view.focalPx;
  f.k = frame.k;
  f.kernelRadius = frame.kernelRadius;
  f.unitVariance = kernelAxisVariance(frame.settings.kernel);
  f.filterVariance = filterVariance(frame.settings.aa) * frame.settings.filterScale * frame.settings.filterScale;
  return f;
}

glm::dvec3 sceneOrigin(const Scene& scene) { return scene.splats.empty() ? glm::dvec3(0.0) : scene.splats[0].position; }

gpu::GpuSplat storedSplat(const Scene& scene, std::size_t index, const glm::dvec3& origin) {
  const Splat& s = scene.splats[index];
  return {glm::vec4(glm::vec3(s.position - origin), s.radius > 0.0f ? s.radius : 0.0f), glm::vec4(s.color, s.alpha)};
}

glm::vec3 eyeOffset(const View& view, const glm::dvec3& origin) { return glm::vec3(view.eye - origin); }

gpu::GpuSplat gpuSplat(const Scene& scene, std::size_t index, const View& view) {
  const glm::dvec3 origin = sceneOrigin(scene);
  gpu::GpuSplat g = storedSplat(scene, index, origin);
  const glm::vec3 rel = glm::vec3(g.relPosition) - eyeOffset(view, origin);  // float32, as splat.vert
  // Radius 0: the scene kernel's, which the vertex stage reads from FrameParams::lut.y.
  g.relPosition = glm::vec4(rel, g.relPosition.w > 0.0f ? g.relPosition.w : float(scene.kernel.radius));
  return g;
}

std::uint32_t drawnShDegree(const Scene& scene, const PrimitiveSettings& settings) {
  return std::min(scene.shDegree, settings.shDegree);
}

namespace {
template <class Real, class Vec3>
Vec3 viewColour(const Scene& scene, std::size_t index, const Vec3& rel, std::uint32_t degree, const Vec3& base) {
  if (scene.shDegree == 0) return base;
  Real basis[15];
  Vec3 d;
  if constexpr (sizeof(Real) == 4) {
    d = f32::shDirection(rel);
    f32::shBasis(d, basis);
  } else {
    d = f64::shDirection(rel);
    f64::shBasis(d, basis);
  }
  const std::size_t stride = shFloatsPerSplat(scene.shDegree);
  const float* c = scene.sh.data() + index * stride;
  Vec3 colour = base;
  const std::uint32_t n = (degree + 1) * (degree + 1) - 1;
  for (std::uint32_t i = 0; i < n; ++i) {
    const Vec3 coefficient(Real(c[3 * i]), Real(c[3 * i + 1]), Real(c[3 * i + 2]));
    if constexpr (sizeof(Real) == 4) colour = f32::shAdd(colour, coefficient, basis[i]);
    else colour = f64::shAdd(colour, coefficient, basis[i]);
  }
  if constexpr (sizeof(Real) == 4) return f32::shClamp(colour);
  else return f64::shClamp(colour);
}
}  // namespace

glm::vec3 viewColour32(const Scene& scene, std::size_t index, const glm::vec3& relPosition, std::uint32_t degree) {
  return viewColour<float>(scene, index, relPosition, degree, scene.splats[index].color);
}

glm::dvec3 viewColour64(const Scene& scene, std::size_t index, const glm::dvec3& eye, std::uint32_t degree) {
  return viewColour<double>(scene, index, scene.splats[index].position - eye, degree,
                            glm::dvec3(scene.splats[index].color));
}

gpu::GpuShape gpuShape(const Scene& scene, std::size_t index) {
  const SplatShape& shape = scene.shapes[index];
  gpu::GpuShape g;
  for (int i = 0; i < 3; ++i) g.axis[i] = glm::vec4(shape.axes[i], shape.radii[i]);
  return g;
}

namespace {
f64::SplatFrame onAxisFrame(double focalPx, double k, AAMode aa) {
  f64::SplatFrame f;
  f.right = {1, 0, 0};
  f.down = {0, 1, 0};
  f.forward = {0, 0, 1};
  f.width = f.height = 2.0;
  f.principal = {1.0, 1.0};
  f.projection = PSPLAT_PROJECTION_PERSPECTIVE;
  f.focal = focalPx;
  f.k = k;
  f.kernelRadius = 1.0;
  f.unitVariance = 1.0;
  f.filterVariance = filterVariance(aa);
  return f;
}
}  // namespace

double screenRadius(double radiusWorld, double depth, double focalPx, double k, AAMode aa) {
  // k belongs to the scene's kernel radius; this splat has that radius.
  f64::SplatFrame f = onAxisFrame(focalPx, k, aa);
  f.kernelRadius = radiusWorld;
  return f64::setupSphere({0.0, 0.0, depth}, radiusWorld, f, std::uint32_t(aa), PSPLAT_FOOTPRINT_PLANE).radius;
}

double attenuation(double depth, double k, AAMode aa) {
  const f64::SplatFrame f = onAxisFrame(1.0, k, aa);
  return f64::setupSphere({0.0, 0.0, depth}, 1.0, f, std::uint32_t(aa), PSPLAT_FOOTPRINT_PLANE).alphaScale;
}

ProjectedSplat projectSplat(const PrimitiveFrame& frame, const Scene& scene, std::size_t index) {
  ProjectedSplat out;
  const View& view = frame.view;
  const Splat& splat = scene.splats[index];
  const glm::dvec3 rel = splat.position - view.eye;
  out.depth = glm::dot(rel, view.forward);
  if (!(out.depth > view.nearDepth)) return out;  // behind the eye or at the near plane
  const f64::SplatFrame& f = frame.math;
  const std::uint32_t aa = std::uint32_t(frame.settings.aa), mapping = std::uint32_t(frame.settings.footprint);
  if (frame.ellipsoids) {
    const SplatShape& shape = scene.shapes[index];
    out.setup = f64::setupEllipsoid(rel, glm::dvec3(shape.axes[0]), glm::dvec3(shape.axes[1]), glm::dvec3(shape.axes[2]),
                                    glm::dvec3(shape.radii), f, aa, mapping);
  } else {
    const double r = splat.radius > 0.0f ? double(splat.radius) : scene.kernel.radius;
    out.setup = f64::setupSphere(rel, r, f, aa, mapping);
  }
  out.depth = out.setup.depth;
  out.centerPx = out.setup.center;
  out.radiusPx = out.setup.radius;
  out.coverPx = out.setup.cover;
  out.alphaScale = out.setup.alphaScale;
  out.k = out.setup.k;
  // A footprint reaches pixel centres within coverPx of its centre; keep one pixel of margin
  // so that float32 differences on the GPU never lose a splat the CPU dropped.
  const double reach = out.coverPx + 1.0;
  out.visible = out.centerPx.x + reach > 0.0 && out.centerPx.x - reach < view.width &&
                out.centerPx.y + reach > 0.0 && out.centerPx.y - reach < view.height;
  return out;
}

glm::dvec2 footprintCoordinate64(const PrimitiveFrame& frame, const f64::SplatSetup& setup, glm::dvec2 pixel) {
  const std::uint32_t mapping = std::uint32_t(frame.settings.footprint);
  if (frame.ellipsoids) return f64::ellipsoidCoordinate(setup, pixel, frame.math, mapping);
  return {f64::sphereCoordinate(setup, pixel, frame.math, mapping), 1.0};
}

glm::vec2 footprintCoordinate32(const f32::SplatFrame& frame, bool ellipsoids, FootprintMode mapping,
                                const f32::SplatSetup& setup, glm::vec2 pixel) {
  if (ellipsoids) return f32::ellipsoidCoordinate(setup, pixel, frame, std::uint32_t(mapping));
  return {f32::sphereCoordinate(setup, pixel, frame, std::uint32_t(mapping)), 1.0f};
}

bool atKDistance(double depth, double k, double spacing) { return std::abs(depth - k) < 0.5 * spacing; }

bool atKDistance(const PrimitiveFrame& frame, double depth, double k, double spacing) {
  // Orthographic: a spacing covers the same pixels at every depth; no depth is k.
  return frame.view.projection == Projection::Perspective && atKDistance(depth, k, spacing);
}

}  // namespace psplat

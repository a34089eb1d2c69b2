// The splat primitive of the paper's Section 7 in float64, for the CPU: the view, the depth k
// where one sample spacing projects onto one pixel (Eq. 3), and each splat's projection (Eq. 4,
// Eq. 12, the EWA and Mip filters, the footprint mapping's covering sprite) through the double
// instantiation of core/splat_math.glsl, the one definition the GPU's shaders and the hardware
// model's float32 stages share. The engine uses it to cull, sort and choose a draw path; the
// hardware model's reference draws with it.
#pragma once

#include <glm/glm.hpp>

#include "core/splat_math.h"
#include "core/splat_shared.h"
#include <psplat/scene.h>

namespace psplat {

// Eye space looks down +z (the paper's convention); +x is image right, +y image down, so
// pixel coordinates are x = cx + f*x/z, y = cy + f*y/z about the principal point
// (cx, cy) = (width/2, height/2) + principalOffset, with the origin at the image's upper-left
// corner and pixel centres at half-integers.
struct View {
  glm::dvec3 eye{0.0};
  glm::dvec3 right{1, 0, 0};
  glm::dvec3 down{0, 1, 0};
  glm::dvec3 forward{0, 0, 1};
  double focalPx = 1.0;  // D/p: distance to the view plane in pixel units
  double width = 1.0;    // image size in pixels
  double height = 1.0;
  double nearDepth = 0.0;
  glm::dvec2 principalOffset{0.0};  // Camera::principalOffset, px
  // Orthographic: pixel coordinates are x = cx + m x, y = cy + m y with m = focalPx, pixels a
  // world unit at every depth (height / Camera::orthoHeight), the rays parallel to forward.
  Projection projection = Projection::Perspective;
  // The principal point (cx, cy), pixels from the upper-left corner.
  glm::dvec2 principalPoint() const { return glm::dvec2(0.5 * width, 0.5 * height) + principalOffset; }
};

// Build the view of a camera for an image; throws Error for a degenerate camera (eye at the
// target, up parallel to the view direction, field of view outside (0, 180) degrees or an
// orthographic height that is not positive, a non-finite principal offset).
View makeView(const Camera& camera, const ImageSize& image);

// Eq. 3: k = D*s/p, with D/p the focal length in pixels. Orthographic (focalPx = m): m s, the
// pixels one spacing covers at every depth, which takes k's place (docs/antialiasing.md).
double kDistance(double focalPx, double spacing);

// The choices that make a splat primitive: anti-aliasing scheme, footprint mapping, kernel.
struct PrimitiveSettings {
  AAMode aa = AAMode::Swan;
  FootprintMode footprint = FootprintMode::Plane;
  KernelType kernel = KernelType::Gaussian;
  // The EWA and Mip filters' width in target pixels: 1 normally. A measurement that renders at
  // N times the resolution to see the reconstructed image (docs/antialiasing.md) uses N, so that
  // the filter keeps its width in the pixels it is designed for.
  double filterScale = 1.0;
  // Draw every ellipsoidal kernel as its bounding sphere (its largest semi-axis), which is what
  // psplat drew before it had ellipsoids: cheaper, and the comparison docs/kernels.md shows.
  bool spheres = false;
  // The highest degree of view-dependent colour drawn (Scene::sh): 0 draws every splat's base
  // colour; the scene's own degree where it is lower.
  std::uint32_t shDegree = 3;
};

// The screen filter's variance, px^2: EWA's unit-variance low-pass (Zwicker et al. 2001) and
// Mip-Splatting's 2D filter, which approximates a one-pixel box (Yu et al. 2024); 0 otherwise.
double filterVariance(AAMode aa);

// Everything every splat of one frame shares.
struct PrimitiveFrame {
  View view;
  PrimitiveSettings settings;
  double k = 0.0;             // Eq. 3 for the scene's spacing
  double spacing = 1.0;       // the scene's s
  double kernelRadius = 1.0;  // the scene kernel's radius r: a splat of radius r_i has k_i = k r_i / r
  bool ellipsoids = false;    // the scene's kernels carry shapes (Scene::shapes)
  bool viewColour = false;     // the scene has view-dependent colour (Scene::shDegree > 0)
  std::uint32_t shDegree = 0;  // the degree of it drawn (drawnShDegree)
  std::uint32_t shFloatsPerSplat = 0;  // the scene's coefficients a splat (its own degree's)
  f64::SplatFrame math;       // the same in the shared mathematics' terms (splatFrame64)
};

// A camera and image size to draw a scene's splats with instead of the scene's own (a host's
// camera, engine/host_view.h), so that the scene itself stays untouched.
struct FrameCamera {
  Camera camera;
  ImageSize image;
};

PrimitiveFrame makePrimitiveFrame(const Scene& scene, const PrimitiveSettings& settings,
                                  const FrameCamera* camera = nullptr);

// The push constants the GPU's stages read, and the float32 frame they build from them (the
// hardware model builds its frame the same way, so both start from the same floats).
gpu::FrameParams frameParams(const PrimitiveFrame& frame, int lutEntries);
f32::SplatFrame splatFrame32(const gpu::FrameParams& params);
f64::SplatFrame splatFrame64(const PrimitiveFrame& frame);

// Where the device keeps a scene's positions relative to: its first splat's position (float64;
// zero for an empty scene). The engine uploads each splat once as storedSplat(), in float32
// relative to this origin, and the vertex stage subtracts the eye's float32 offset from the same
// origin (eyeOffset): positions keep float32's precision relative to the scene's extent, where a
// scene lies far from the world origin too.
glm::dvec3 sceneOrigin(const Scene& scene);
// storedSplat's radius is the splat's own, or 0 for the scene kernel's (read per frame, so an
// edit of Scene::kernel needs no upload).
gpu::GpuSplat storedSplat(const Scene& scene, std::size_t index, const glm::dvec3& origin);
glm::vec3 eyeOffset(const View& view, const glm::dvec3& origin);
// The float32 values the GPU's vertex stage works with for one splat: storedSplat's position
// minus eyeOffset, one float32 subtraction per axis as the vertex stage makes it (GpuSplat's
// relPosition, relative to the eye), and its GpuShape.
gpu::GpuSplat gpuSplat(const Scene& scene, std::size_t index, const View& view);
gpu::GpuShape gpuShape(const Scene& scene, std::size_t index);

// The degree of view-dependent colour a frame draws: the scene's, capped by settings.shDegree.
std::uint32_t drawnShDegree(const Scene& scene, const PrimitiveSettings& settings);
// A splat's colour seen from the eye (core/spherical_harmonics.glsl), up to `degree` (at most
// the scene's; 0 keeps the base colour, clamped at 0): in float32 from gpuSplat's eye-relative
// position, operation for operation as the vertex stage computes it; and in double from the
// eye's world position, for the reference. A scene without view-dependent colour
// (Scene::shDegree 0): Splat::color, unclamped, whatever `degree`.
glm::vec3 viewColour32(const Scene& scene, std::size_t index, const glm::vec3& relPosition, std::uint32_t degree);
glm::dvec3 viewColour64(const Scene& scene, std::size_t index, const glm::dvec3& eye, std::uint32_t degree);

// Eq. 4 in screen space for a splat on the view axis: a kernel of world radius r at depth d
// covers r*f/d pixels; with --aa swan, beyond k it covers r*f/k pixels whatever its depth.
double screenRadius(double radiusWorld, double depth, double focalPx, double k, AAMode aa);

// Eq. 12: the factor (k/d)^2 applied to the alpha of splats beyond k (1 before k, and always
// 1 with --aa none).
double attenuation(double depth, double k, AAMode aa);

struct ProjectedSplat {
  double depth = 0.0;           // eye-space z of the centre
  glm::dvec2 centerPx{0.0};     // sub-pixel centre, pixel units, origin upper left
  double radiusPx = 0.0;        // sphere: footprint radius R in the plane mapping
  double coverPx = 0.0;         // half the side of the sprite that covers the footprint
  double alphaScale = 1.0;      // Eq. 12, or the EWA / Mip compensation
  double k = 0.0;               // this splat's k
  bool visible = false;         // in front of the near plane and overlapping the image
  f64::SplatSetup setup;        // everything the per-pixel evaluation needs, in double
};

// Project splat `index` of `scene` in double.
ProjectedSplat projectSplat(const PrimitiveFrame& frame, const Scene& scene, std::size_t index);

// Footprint coordinate u and the factor on the table's value, in double, at a pixel centre.
glm::dvec2 footprintCoordinate64(const PrimitiveFrame& frame, const f64::SplatSetup& setup, glm::dvec2 pixel);
// The same in float32, from the frame the GPU reads: what the fragment stage computes.
glm::vec2 footprintCoordinate32(const f32::SplatFrame& frame, bool ellipsoids, FootprintMode mapping,
                                const f32::SplatSetup& setup, glm::vec2 pixel);

// --show-k: the paper draws a black line at depth k. The splats whose depth lies within half a
// sample spacing of their k are drawn black (white in X-ray mode) and opaque, after all others.
bool atKDistance(double depth, double k, double spacing);
// The same for a frame: never under an orthographic projection, where no depth is k.
bool atKDistance(const PrimitiveFrame& frame, double depth, double k, double spacing);

}  // namespace psplat

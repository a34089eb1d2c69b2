// The paper's Section 5 classification: per voxel a transfer function t = F(gradient, density);
// voxels whose t exceeds a threshold become splats carrying their position, a colour shaded
// (diffuse only, so that classification and shading stay linear) before reconstruction, an
// opacity and the normal from the gradient.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "scenes/json_fields.h"
#include "scenes/loaders/volume.h"
#include <psplat/scene.h>

namespace psplat {

// A piecewise-linear function through (x, y) control points with increasing x, clamped to its
// end values outside them.
template <typename T>
struct Ramp {
  std::vector<double> x;
  std::vector<T> y;
  T operator()(double at) const;
};

struct TransferFunction {
  Ramp<glm::vec3> color;           // colour over density
  Ramp<float> opacity;             // opacity over density
  Ramp<float> gradientOpacity;     // factor over gradient magnitude (density per world unit)
  double threshold = 0.1;          // a voxel becomes a splat when t = opacity * factor > threshold
  std::size_t maxSplats = 300000;  // beyond this, only the voxels with the largest t are kept
};

// Diffuse shading applied to every splat colour: colour * (ambient + diffuse * |n . light|).
// Two-sided, because a gradient's sign depends on which side is denser.
struct Shading {
  glm::dvec3 light{-0.3, 0.5, -0.8};  // direction toward the light (normalised when used)
  double ambient = 0.35;
  double diffuse = 0.65;
  glm::vec3 shade(const glm::vec3& color, const glm::vec3& normal) const;
};

// Defaults from the data's histogram: Otsu's threshold T separates background from structure;
// opacity rises from 0 at T to 0.8 a quarter of the way to the 99th percentile P; colour runs
// warm to white over [T, P]; the gradient factor reaches 1 at (P - T) / (4 * largest spacing).
TransferFunction defaultTransferFunction(const Volume& volume);

// A scene file's "transfer_function" object; absent fields keep `defaults`.
TransferFunction parseTransferFunction(const JsonFields& fields, TransferFunction defaults);
Shading parseShading(const JsonFields& fields);

// The kernel's support radius in sample spacings.
constexpr double kKernelSpacings = 2.0;

// Append the classified voxels of `volume` to scene.splats. Isotropic volumes (equal spacings,
// orthonormal axes): spherical kernels, scene.spacing the sample spacing and the kernel radius
// kKernelSpacings of them. Anisotropic ones (spacings that differ by more than 1e-6 relative, or
// axes that are not orthonormal): every splat gets the ellipsoid [axes[0] s0, axes[1] s1,
// axes[2] s2] * kKernelSpacings of the unit ball in scene.shapes (splats already in the scene
// become spheres), its radius that ellipsoid's largest semi-axis, and scene.spacing is the
// SMALLEST spacing, so that k = D s / p follows the finest sampling; the kernel radius is
// kKernelSpacings of it. Adds a warning when nothing or not everything above the threshold was kept.
void classifyVolume(const Volume& volume, const TransferFunction& tf, const Shading& shading, Scene& scene);

}  // namespace psplat

// Building ellipsoidal kernel shapes (SplatShape) from what files carry: a Gaussian's 3x3
// covariance, per-axis scales with a rotation quaternion (3D Gaussian splatting), or a linear map
// of the unit ball (a volume's axes times its per-axis kernel radii). Every builder refuses what
// is not an ellipsoid (a covariance that is not positive definite, a scale that is not finite, a
// zero quaternion) by returning nullopt and a reason, so a loader can name file, record and field.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <psplat/scene.h>

namespace psplat {

// The Gaussian's support in standard deviations (Mahalanobis distance): sigma = radius / 3.
constexpr double kGaussianSupportSigmas = 3.0;

// Eigen-decomposition of a symmetric 3x3 matrix by Jacobi rotations: columns of `vectors` are
// orthonormal eigenvectors, `values` the eigenvalues (ascending).
void symmetricEigen(const glm::dmat3& m, glm::dmat3& vectors, glm::dvec3& values);

// A Gaussian of covariance `covariance` (world units squared), truncated at Mahalanobis 3.
// nullopt, with `why` set, unless the matrix is finite, symmetric (to 1e-6 relative) and
// positive definite (smallest eigenvalue above 1e-12 of the largest).
std::optional<SplatShape> shapeFromCovariance(const glm::dmat3& covariance, std::string* why);

// A Gaussian with standard deviations `sigma` along the axes of the rotation `rotation`
// (3D Gaussian splatting: sigma = exp(scale_i), rotation = normalised (rot_0..rot_3) as w, x, y, z).
// nullopt unless every sigma is finite and positive and the quaternion finite and non-zero.
std::optional<SplatShape> shapeFromScaleRotation(const glm::dvec3& sigma, const glm::dquat& rotation, std::string* why);

// The support M * (unit ball) for a linear map M (columns: the support's conjugate semi-axes).
// nullopt unless M is finite and non-singular.
std::optional<SplatShape> shapeFromLinearMap(const glm::dmat3& map, std::string* why);

// A sphere of radius r.
SplatShape sphereShape(double radius);

// The shape's covariance as a Gaussian (radii / 3 as standard deviations): for tests and docs.
glm::dmat3 gaussianCovariance(const SplatShape& shape);

// Largest and smallest semi-axis.
double largestRadius(const SplatShape& shape);
double smallestRadius(const SplatShape& shape);

// Keep Scene::shapes one per splat when shapes and spheres meet in one scene. Gives each splat
// from scene.shapes.size() up to (not including) `count` a sphere of its own radius, or the scene
// kernel's where that is 0, and stores that radius in the splat. Needs
// scene.shapes.size() <= count <= scene.splats.size().
void addSphereShapes(Scene& scene, std::size_t count);

// When scene.shapes is not empty, addSphereShapes for every splat (for a loader that appended
// spherical splats to a scene that has shapes); else nothing.
void completeShapes(Scene& scene);

}  // namespace psplat

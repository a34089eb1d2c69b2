// View-dependent colour carried through a rotation: a splat's spherical-harmonic coefficients
// given in a local frame (a glTF node's), re-expressed so that the colour seen in a world
// direction d is the local colour seen in R^T d. For each degree l the harmonics of a rotated
// direction are a (2l + 1)-square matrix M of the harmonics of the direction, Y_l(R^T d) =
// M Y_l(d); M is found by least squares over 6 (2l + 1) fixed directions (exact up to rounding,
// since the relation is linear and exact), and the coefficients become c' = M^T c per channel.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace psplat {

// `rotation` orthogonal (a reflection too); `coefficients` Scene::sh's layout for `degree`.
void rotateSh(std::vector<float>& coefficients, std::uint32_t degree, const glm::dmat3& rotation);

// The orthogonal factor of `linear`'s polar decomposition (linear = R S, S symmetric positive
// definite): its rotation part, exactly `linear` / scale for a uniformly scaled rotation.
glm::dmat3 rotationPart(const glm::dmat3& linear);

}  // namespace psplat

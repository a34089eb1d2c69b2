// The kernels' line integrals in closed form, for the reference renderer: written apart from
// core/footprint.cpp (which integrates the cubic numerically and feeds the engine's tables),
// so that the two routes check each other (tests/reference/).
#pragma once

#include <psplat/scene.h>

namespace psplat::ref {

// The line integral of the unit-support kernel along a line at distance u from its centre
// (u in support radii), divided by the integral through the centre: 1 at u = 0, 0 for u >= 1.
// Gaussian (sigma = 1/3, truncated at 1): exp(-u^2 / 2 sigma^2) erf(sqrt(1 - u^2) / (sigma sqrt 2)) /
// erf(1 / (sigma sqrt 2)). Cubic (the radial uniform cubic B-spline B3(2 rho)): its polynomial
// pieces integrated along the chord with the antiderivatives of (b^2 + t^2)^(k/2).
double normalisedLineIntegral(KernelType kernel, double u);

}  // namespace psplat::ref

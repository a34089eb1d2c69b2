// Reconstruction kernels and their footprints, in float64.
//
// A kernel is a spherically symmetric 3D function h(rho) with support radius r. Distances here
// are in units of r (u = rho / r), so one set of functions serves every kernel radius.
// The footprint is the line integral of h along the viewing ray, f(u) = integral h(sqrt(u^2+t^2)) dt,
// normalised so that f(0) = 1: a splat's alpha is then the opacity at its centre.
// With that normalisation the footprint's integral over the plane equals the kernel's
// integral over space (Fubini): footprintEnergy(). A splat of alpha a drawn with screen radius
// R pixels therefore deposits a * footprintEnergy() * R^2 into an additive image.
// docs/kernels.md derives each function.
#pragma once

#include <psplat/settings.h>

#include <vector>

#include <psplat/scene.h>

namespace psplat {

// The Gaussian's standard deviation in units of its support radius: truncated at 3 sigma.
constexpr double kGaussianSigma = 1.0 / 3.0;

// 3D kernel value h(u) for 0 <= u, scaled so that footprintValue(type, 0) == 1; zero for u >= 1.
double kernelValue(KernelType type, double u);

// Footprint f(u), the line integral of kernelValue; f(0) == 1, zero for u >= 1. The Gaussian's
// is closed form; the cubic's is integrated by Gauss-Legendre quadrature.
double footprintValue(KernelType type, double u);

// Exact integral of the footprint over the plane, in units of r^2 (closed form).
double footprintEnergy(KernelType type);

// Integral of kernelValue over 3D space, in units of r^3, by radial quadrature: an independent
// route to footprintEnergy(), which tests compare.
double kernelVolumeIntegral(KernelType type);

// The kernel's variance along one axis, in units of its radius squared: 3D, (1/3) of the mean
// squared distance; the same for its footprint along one screen axis. The EWA and Mip filters
// add their screen variance to it. Gaussian (sigma = 1/3, truncated at 1): 0.1020 (untruncated 1/9); cubic: 0.0750.
double kernelAxisVariance(KernelType type);

// The lookup table the fragment stage samples: `entries` values of f at u_i = i/(entries-1),
// read with linear interpolation between neighbours; the last entry is f(1) = 0.
std::vector<double> footprintTable(KernelType type, int entries);

// Exact integral over the plane of the table's piecewise-linear interpolant (units of r^2):
// the energy the renderer actually deposits, up to pixel sampling.
double tableEnergy(const std::vector<double>& table);

// Linear interpolation in the table as the fragment stage does it, in float64.
double sampleTable(const std::vector<double>& table, double u);

// kDefaultLutEntries (4096) is psplat/psplat.h's: the public RenderSettings' default.

}  // namespace psplat

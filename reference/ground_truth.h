// The yardstick for every error psplat reports: the continuous image the splats define,
// integrated over each pixel, in float64 on the CPU (docs/reference.md).
//
// A splat's colour is the one seen from the eye (its view-dependent colour, Scene::sh, every
// degree the scene holds, in double). Each splat's kernel contributes, along a ray, its exact line integral normalised by the
// integral along the ray through its centre, times its opacity: for a sphere of radius r,
// alpha f(b / r) with b the distance from the centre to the ray and f the kernel's exact
// footprint (normalisedLineIntegral, reference/line_integral.h: closed form for both kernels; no
// table);
// for an ellipsoid, alpha (lambda_c / lambda) f(m) in its whitened frame. No anti-aliasing
// widening, no float32. Along each ray the contributions are composited in the order of their
// closest approach to the eye along that ray (`over`), or summed (`xray`). Splats whose centre
// is not beyond the camera's near depth are left out, as the renderers leave them out.
//
// The pixel filter: a box over N x N stratified sub-samples (the centres of an N x N grid of
// cells), or a Gaussian of standard deviation `gaussianSigmaPx` pixels truncated at 3 sigma,
// evaluated on the same sub-sample grid. Only the sub-samples a splat can reach are visited
// (tiles, threads).
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include <psplat/scene.h>

namespace psplat::ref {

enum class PixelFilter : std::uint32_t { Box = 0, Gaussian = 1 };

struct GroundTruthOptions {
  int samples = 8;                // N: sub-samples per pixel per axis
  PixelFilter filter = PixelFilter::Box;
  double gaussianSigmaPx = 0.5;   // the Gaussian filter's standard deviation, pixels
  bool convergence = true;        // also render with N/2 and report the change
  int threads = 0;                // 0: one per hardware thread
  std::function<void(double)> progress;  // fraction done, now and then, from a worker thread
  // Also the layers of core/layers.h (depth, normal, id), filtered as colour is: Z is the
  // filtered sum of depth a T over the filtered alpha, N the filtered sum of normal a T, id the
  // splat whose filtered a T is largest (equal ones: the nearer).
  bool layers = false;
};

struct GroundTruth {
  std::uint32_t width = 0, height = 0;
  std::vector<double> rgba;  // premultiplied linear RGBA, 4 per pixel, row 0 at the top
  // With GroundTruthOptions::layers: Z (1 a pixel), N (3, premultiplied), id (kNoSplat: none).
  std::vector<double> depth, normal;
  std::vector<std::uint32_t> id;
  int samples = 0;
  // The change from N/2 to N sub-samples per axis (when convergence was asked for and N >= 2):
  // the largest and the root-mean-square change of any channel.
  double convergenceMax = 0.0, convergenceRms = 0.0;
  std::size_t rays = 0;          // sub-sample rays traced (both passes)
  std::size_t evaluations = 0;   // kernel evaluations (both passes)
};

// Throws Error for options out of range (samples < 1 or > 64, sigma <= 0).
GroundTruth renderGroundTruth(const Scene& scene, const GroundTruthOptions& options);

}  // namespace psplat::ref

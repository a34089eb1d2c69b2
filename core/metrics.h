// The measures psplat reports, each defined once (docs/reference.md): the tests, psplat
// tradeoff, psplat flythrough and the docs all call these. Images are premultiplied linear RGBA,
// four values per pixel, row 0 at the top.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace psplat::metrics {

struct ImageErrors {
  double rmse = 0.0;         // root mean square over every channel of every pixel
  double maxAbs = 0.0;       // largest absolute difference of any channel
  double psnrDb = 0.0;       // 20 log10(1 / rmse): peak 1; +inf when the images agree
  double energyError = 0.0;  // (summed alpha - the reference's) / the reference's; 0 when both are 0
};

// `image` against `reference`, of the same size.
ImageErrors compareImages(std::span<const double> image, std::span<const double> reference);

struct Rect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // half-open, pixels
};

// The fraction of a region's AC power (one channel, mean removed, Hann window) above `cutoff`
// cycles per pixel on either axis, by a 2D DFT: what sampling at 1/(2 cutoff) pixels folds back
// as aliasing.
double powerAbove(std::span<const double> rgba, std::uint32_t width, Rect region, int channel, double cutoff);

// Temporal flicker of a fly-through strip (one column per frame: `frames` columns, `rows` rows,
// RGBA): the mean absolute change of a pixel's RGB (0 to 1) from one frame to the next.
double temporalVariation(std::span<const double> strip, std::uint32_t frames, std::uint32_t rows);

// Floats to doubles, for images read back from a device.
std::vector<double> toDoubles(std::span<const float> values);

}  // namespace psplat::metrics

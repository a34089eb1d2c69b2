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

// One channel's differences (psplat compare): over every pixel of that channel.
struct ChannelErrors {
  double rmse = 0.0;     // root mean square difference
  double maxAbs = 0.0;   // largest absolute difference (+inf where either value is NaN)
  double meanAbs = 0.0;  // mean absolute difference
  double psnrDb = 0.0;   // 20 log10(1 / rmse): peak 1; +inf when the channel agrees
};

struct ImageDifference {
  std::vector<ChannelErrors> channels;  // one per channel, in the images' order
  ImageErrors all;                      // over every channel of every pixel, as compareImages
  std::size_t pixelsBeyond = 0;         // pixels where some channel differs by more than the tolerance
  Rect beyondBox;                       // the smallest rectangle holding them (empty when none)
  std::vector<double> pixelMaxAbs;      // each pixel's largest channel difference, row 0 the top
};

// `image` against `reference`: `width` x `height` pixels of `channels` interleaved values each,
// row 0 the top. A pixel is beyond `tolerance` when any of its channels differs by more than it
// (a NaN on either side always is). `all.energyError` is taken from the fourth channel when
// there are four, else it is 0.
ImageDifference compareChannels(std::span<const double> image, std::span<const double> reference,
                                std::uint32_t width, std::uint32_t height, int channels, double tolerance);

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

#include "core/metrics.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

namespace psplat::metrics {

ImageErrors compareImages(std::span<const double> image, std::span<const double> reference) {
  ImageErrors e;
  const std::size_t n = std::min(image.size(), reference.size());
  double sum2 = 0.0, alpha = 0.0, referenceAlpha = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = image[i] - reference[i];
    sum2 += d * d;
    e.maxAbs = std::max(e.maxAbs, std::isnan(d) ? INFINITY : std::abs(d));  // a NaN is the largest error
    if (i % 4 == 3) alpha += image[i], referenceAlpha += reference[i];
  }
  e.rmse = n ? std::sqrt(sum2 / double(n)) : 0.0;
  e.psnrDb = e.rmse > 0.0 ? -20.0 * std::log10(e.rmse) : std::numeric_limits<double>::infinity();
  e.energyError = referenceAlpha != 0.0 ? (alpha - referenceAlpha) / referenceAlpha : (alpha != 0.0 ? INFINITY : 0.0);
  return e;
}

double powerAbove(std::span<const double> rgba, std::uint32_t width, Rect r, int channel, double cutoff) {
  const int w = r.x1 - r.x0, h = r.y1 - r.y0;
  if (w <= 0 || h <= 0) return 0.0;
  std::vector<double> v(std::size_t(w) * h);
  double mean = 0.0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) mean += v[y * w + x] = rgba[(std::size_t(r.y0 + y) * width + r.x0 + x) * 4 + channel];
  mean /= double(v.size());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double hann = (0.5 - 0.5 * std::cos(2 * M_PI * (x + 0.5) / w)) * (0.5 - 0.5 * std::cos(2 * M_PI * (y + 0.5) / h));
      v[y * w + x] = (v[y * w + x] - mean) * hann;
    }
  std::vector<std::complex<double>> rows(v.size());
  for (int y = 0; y < h; ++y)  // DFT along rows, then columns
    for (int fx = 0; fx < w; ++fx) {
      std::complex<double> sum = 0.0;
      for (int x = 0; x < w; ++x) sum += v[y * w + x] * std::polar(1.0, -2 * M_PI * fx * x / w);
      rows[y * w + fx] = sum;
    }
  double total = 0.0, high = 0.0;
  for (int fx = 0; fx < w; ++fx)
    for (int fy = 0; fy < h; ++fy) {
      std::complex<double> sum = 0.0;
      for (int y = 0; y < h; ++y) sum += rows[y * w + fx] * std::polar(1.0, -2 * M_PI * fy * y / h);
      const double power = std::norm(sum);
      const double cx = std::min(fx, w - fx) / double(w), cy = std::min(fy, h - fy) / double(h);
      total += power;
      if (cx > cutoff || cy > cutoff) high += power;
    }
  return total > 0.0 ? high / total : 0.0;
}

double temporalVariation(std::span<const double> strip, std::uint32_t frames, std::uint32_t rows) {
  if (frames < 2 || rows == 0) return 0.0;
  double change = 0.0;
  for (std::uint32_t r = 0; r < rows; ++r)
    for (std::uint32_t f = 1; f < frames; ++f)
      for (int c = 0; c < 3; ++c)
        change += std::abs(strip[(std::size_t(r) * frames + f) * 4 + c] - strip[(std::size_t(r) * frames + f - 1) * 4 + c]);
  return change / (double(rows) * (frames - 1) * 3);
}

std::vector<double> toDoubles(std::span<const float> values) { return {values.begin(), values.end()}; }

}  // namespace psplat::metrics

#include "core/metrics.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

namespace psplat::metrics {

namespace {

double psnrOf(double rmse) { return rmse > 0.0 ? -20.0 * std::log10(rmse) : std::numeric_limits<double>::infinity(); }
double absDifference(double d) { return std::isnan(d) ? INFINITY : std::abs(d); }  // a NaN is the largest error

}  // namespace

ImageErrors compareImages(std::span<const double> image, std::span<const double> reference) {
  const std::size_t n = std::min(image.size(), reference.size());
  return compareChannels(image.first(n), reference.first(n), std::uint32_t(n / 4), 1, 4, INFINITY).all;
}

ImageDifference compareChannels(std::span<const double> image, std::span<const double> reference,
                                std::uint32_t width, std::uint32_t height, int channels, double tolerance) {
  ImageDifference r;
  const std::size_t pixels = std::size_t(width) * height, c = std::size_t(std::max(channels, 1));
  const std::size_t n = std::min({image.size(), reference.size(), pixels * c});
  r.channels.assign(c, {});
  r.pixelMaxAbs.assign(pixels, 0.0);
  std::vector<double> sum2(c, 0.0), sumAbs(c, 0.0);
  double all2 = 0.0, alpha = 0.0, referenceAlpha = 0.0;
  r.beyondBox = {int(width), int(height), 0, 0};
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t ch = i % c, p = i / c;
    const double d = image[i] - reference[i], a = absDifference(d);
    all2 += d * d;
    r.all.maxAbs = std::max(r.all.maxAbs, a);
    sum2[ch] += d * d;
    sumAbs[ch] += a;
    r.channels[ch].maxAbs = std::max(r.channels[ch].maxAbs, a);
    if (c == 4 && ch == 3) alpha += image[i], referenceAlpha += reference[i];
    r.pixelMaxAbs[p] = std::max(r.pixelMaxAbs[p], a);
  }
  for (std::size_t p = 0; p < pixels; ++p)
    if (r.pixelMaxAbs[p] > tolerance) {
      const int x = int(p % width), y = int(p / width);
      ++r.pixelsBeyond;
      r.beyondBox = {std::min(r.beyondBox.x0, x), std::min(r.beyondBox.y0, y), std::max(r.beyondBox.x1, x + 1),
                     std::max(r.beyondBox.y1, y + 1)};
    }
  if (r.pixelsBeyond == 0) r.beyondBox = {};
  const double perChannel = double(n / c);
  for (std::size_t ch = 0; ch < c; ++ch) {
    ChannelErrors& e = r.channels[ch];
    e.rmse = perChannel > 0 ? std::sqrt(sum2[ch] / perChannel) : 0.0;
    e.meanAbs = perChannel > 0 ? sumAbs[ch] / perChannel : 0.0;
    e.psnrDb = psnrOf(e.rmse);
  }
  r.all.rmse = n ? std::sqrt(all2 / double(n)) : 0.0;
  r.all.psnrDb = psnrOf(r.all.rmse);
  r.all.energyError =
      referenceAlpha != 0.0 ? (alpha - referenceAlpha) / referenceAlpha : (alpha != 0.0 ? INFINITY : 0.0);
  return r;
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

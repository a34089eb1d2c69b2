#include "app/compare.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "model/error.h"

namespace psplat {
namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : " ") + n;
  return s.empty() ? "none" : s;
}

std::string sizeOf(const ImageFile& f) { return std::to_string(f.width) + "x" + std::to_string(f.height); }

// The scale's stops: black, purple, red, orange, yellow, at 0, 1/4, 1/2, 3/4, 1.
std::array<float, 3> colourAt(double t) {
  static constexpr float stops[5][3] = {{0, 0, 0}, {0.35f, 0.05f, 0.55f}, {0.85f, 0.15f, 0.25f}, {1.0f, 0.55f, 0.0f}, {1, 1, 0.2f}};
  t = std::clamp(std::isnan(t) ? 1.0 : t, 0.0, 1.0) * 4.0;
  const int i = std::min(int(t), 3);
  const float f = float(t - i);
  return {stops[i][0] + (stops[i + 1][0] - stops[i][0]) * f, stops[i][1] + (stops[i + 1][1] - stops[i][1]) * f,
          stops[i][2] + (stops[i + 1][2] - stops[i][2]) * f};
}

}  // namespace

ImageComparison compareImageFiles(const std::string& image, const std::string& reference, const CompareOptions& options) {
  ImageFile a = readImageFile(image), b = readImageFile(reference);
  if (a.width != b.width || a.height != b.height)
    throw Error(image + " is " + sizeOf(a) + " but " + reference + " is " + sizeOf(b) +
                "; only images of the same size can be compared");
  if (a.channels != b.channels)
    throw Error(image + " has the channels " + joined(a.channels) + " but " + reference + " has " + joined(b.channels) +
                "; compare images with the same channels (both .png or both .exr, as psplat writes them)");
  ImageComparison c;
  c.width = a.width;
  c.height = a.height;
  c.channels = a.channels;
  if (options.unpremultiply) {
    const bool divided = unpremultiply(a);
    unpremultiply(b);
    c.unpremultiplied = divided;
  }
  c.difference = metrics::compareChannels(a.values, b.values, a.width, a.height, int(a.channels.size()), options.tolerance);
  return c;
}

ImageData differencePicture(const ImageComparison& comparison, double scale) {
  const std::vector<double>& d = comparison.difference.pixelMaxAbs;
  if (!(scale > 0.0)) {
    scale = 0.0;
    for (const double v : d)
      if (std::isfinite(v)) scale = std::max(scale, v);
  }
  ImageData out;
  out.width = comparison.width;
  out.height = comparison.height;
  out.format = TargetFormat::Rgba8;
  out.rgba.assign(d.size() * 4, 1.0f);
  for (std::size_t p = 0; p < d.size(); ++p) {
    const auto rgb = colourAt(scale > 0.0 ? d[p] / scale : (d[p] > 0.0 ? 1.0 : 0.0));
    std::copy(rgb.begin(), rgb.end(), out.rgba.begin() + std::ptrdiff_t(p * 4));
  }
  return out;
}

}  // namespace psplat

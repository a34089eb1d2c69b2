// psplat compare: two image files, channel by channel, with the measures of core/metrics (the
// ones psplat tradeoff reports), the pixels beyond a tolerance, and a difference picture.
#pragma once

#include <string>
#include <vector>

#include "app/headless.h"
#include "app/image_read.h"
#include "core/metrics.h"

namespace psplat {

struct CompareOptions {
  double tolerance = 0.0;      // a pixel is beyond it when some channel differs by more
  bool unpremultiply = false;  // compare straight colour (colour / alpha) instead of the stored values
};

struct ImageComparison {
  std::uint32_t width = 0, height = 0;
  std::vector<std::string> channels;
  bool unpremultiplied = false;  // whether colour was divided by alpha before comparing
  metrics::ImageDifference difference;
  bool withinTolerance() const { return difference.pixelsBeyond == 0; }
};

// Reads both files and compares `image` against `reference`. Throws Error with one sentence
// when either cannot be read, or when their sizes or channel sets differ.
ImageComparison compareImageFiles(const std::string& image, const std::string& reference, const CompareOptions& options);

// Each pixel's largest channel difference on a colour scale from black (0) through purple, red
// and orange to yellow (`scale` and above), as an 8-bit image to write with writePng. A scale
// of 0 or less takes the largest difference (a picture of identical images is black).
ImageData differencePicture(const ImageComparison& comparison, double scale);

}  // namespace psplat

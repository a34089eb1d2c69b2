// A PNG read back as 8 bits a channel, row 0 at the top: what the
// tests of psplat's images (and the host example's frame check) compare. A file that cannot be
// read is a test failure naming it, and an empty image.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "app/image_read.h"
#include "model/error.h"

namespace psplat::test {

struct PngImage {
  int width = 0, height = 0;
  int channels = 3;                  // 3: RGB, 4: RGBA, as asked of readPng
  bool fileHasAlpha = false;         // whether the file itself holds an alpha channel
  std::vector<std::uint8_t> pixels;  // `channels` bytes a pixel, rows tightly packed
  const std::uint8_t* row(int y) const { return pixels.data() + std::size_t(y) * width * channels; }
  const std::uint8_t* at(int x, int y) const { return row(y) + std::size_t(x) * channels; }
};

// `path` as RGB (channels 3) or RGBA (4), whatever the file holds, read by psplat's own reader
// (app/image_read.h, the one psplat compare uses): grey is spread to RGB, a missing alpha is
// opaque, and an alpha dropped for RGB composites the colour over black.
inline PngImage readPng(const std::string& path, int channels = 3) {
  PngImage image;
  image.channels = channels;
  ImageFile file;
  try {
    file = psplat::readPng(path);
  } catch (const Error& e) {
    ADD_FAILURE() << e.what();
    return image;
  }
  const std::size_t c = file.channels.size();
  image.fileHasAlpha = c == 2 || c == 4;
  image.width = int(file.width);
  image.height = int(file.height);
  image.pixels.resize(std::size_t(image.width) * image.height * channels);
  auto byte = [](double v) { return std::uint8_t(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); };
  for (std::size_t p = 0; p < std::size_t(image.width) * image.height; ++p) {
    const double* v = file.values.data() + p * c;
    const double alpha = image.fileHasAlpha ? v[c - 1] : 1.0;
    for (int k = 0; k < 3; ++k) {
      const double colour = c <= 2 ? v[0] : v[k];
      image.pixels[p * channels + k] = byte(channels == 4 ? colour : colour * alpha);
    }
    if (channels == 4) image.pixels[p * channels + 3] = byte(alpha);
  }
  return image;
}

// The largest difference of one channel, in 8-bit steps; 256 when the sizes differ.
inline int largestDifference(const PngImage& a, const PngImage& b) {
  if (a.width != b.width || a.height != b.height || a.pixels.size() != b.pixels.size()) return 256;
  int worst = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i)
    worst = std::max(worst, std::abs(int(a.pixels[i]) - int(b.pixels[i])));
  return worst;
}

}  // namespace psplat::test

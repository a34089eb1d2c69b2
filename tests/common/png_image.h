// A PNG read back with libpng's simplified API, 8 bits a channel, row 0 at the top: what the
// tests of psplat's images (and the host example's frame check) compare. A file that cannot be
// read is a test failure naming it, and an empty image.
#pragma once

#include <png.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace psplat::test {

struct PngImage {
  int width = 0, height = 0;
  int channels = 3;                  // 3: RGB, 4: RGBA, as asked of readPng
  bool fileHasAlpha = false;         // whether the file itself holds an alpha channel
  std::vector<std::uint8_t> pixels;  // `channels` bytes a pixel, rows tightly packed
  const std::uint8_t* row(int y) const { return pixels.data() + std::size_t(y) * width * channels; }
  const std::uint8_t* at(int x, int y) const { return row(y) + std::size_t(x) * channels; }
};

// `path` as RGB (channels 3) or RGBA (4), whatever the file holds.
inline PngImage readPng(const std::string& path, int channels = 3) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  PngImage image;
  image.channels = channels;
  if (!png_image_begin_read_from_file(&png, path.c_str())) {
    ADD_FAILURE() << path << " cannot be read as a PNG: " << png.message;
    return image;
  }
  image.fileHasAlpha = (png.format & PNG_FORMAT_FLAG_ALPHA) != 0;
  png.format = channels == 4 ? PNG_FORMAT_RGBA : PNG_FORMAT_RGB;
  image.width = int(png.width);
  image.height = int(png.height);
  image.pixels.resize(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, image.pixels.data(), 0, nullptr)) {
    ADD_FAILURE() << path << " cannot be decoded: " << png.message;
    image.pixels.clear();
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

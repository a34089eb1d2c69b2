// Reading images back (psplat compare, and the tests): PNG (8 or 16 bits, grey, grey+alpha, RGB,
// RGBA, palettes expanded) and OpenEXR (every channel, as float). Values are the stored numbers,
// PNG scaled to [0, 1], with no transfer curve undone: psplat writes linear values into PNG as
// they are (app/image_io.h). Every failure is an Error naming the file.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace psplat {

struct ImageFile {
  std::uint32_t width = 0, height = 0;
  std::vector<std::string> channels;  // PNG: Y, Y A, R G B or R G B A; EXR: R G B A first, then the rest by name
  std::vector<double> values;         // channels.size() values per pixel, interleaved, row 0 the top
  bool premultiplied = false;         // EXR's convention (colour times alpha); PNG stores straight colour
};

// By the extension (.png or .exr).
ImageFile readImageFile(const std::string& path);
ImageFile readPng(const std::string& path);
ImageFile readExr(const std::string& path);

// Colour divided by alpha where alpha > 0 (0 where it is 0), for an image with an A channel
// stored premultiplied; otherwise unchanged. Returns whether anything was divided.
bool unpremultiply(ImageFile& image);

}  // namespace psplat

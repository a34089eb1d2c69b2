// Writing images: 8-bit PNG (RGB, composited over black, values clamped to [0, 1], no
// transfer curve: the numbers are the linear values times 255) and OpenEXR (float RGBA,
// linear, premultiplied). A file is written to a temporary name beside it and renamed into
// place, so a failure never leaves a partial file.
#pragma once

#include <string>

#include "app/headless.h"

namespace psplat {

// Pick the format from the extension (.png or .exr); throws Error for others or on failure.
void writeImage(const std::string& path, const ImageData& image);
void writePng(const std::string& path, const ImageData& image);
void writeExr(const std::string& path, const ImageData& image);

// Throws Error unless `path` has a supported image extension and its directory exists.
void checkImagePath(const std::string& path);

// Write `text` to `path` atomically (temporary file and rename); throws Error on failure.
void writeTextFile(const std::string& path, const std::string& text);

}  // namespace psplat

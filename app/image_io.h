// Writing images: 8-bit PNG (RGB, composited over black, values clamped to [0, 1], no
// transfer curve: the numbers are the linear values times 255) and OpenEXR (float RGBA,
// linear, premultiplied). A file is written to a temporary name beside it and renamed into
// place, so a failure never leaves a partial file.
#pragma once

#include <string>

#include "app/headless.h"
#include "model/layer_names.h"
#include <psplat/settings.h>

namespace psplat {

// Pick the format from the extension (.png or .exr); throws Error for others or on failure.
// With `which` any, the layers go into the EXR beside colour: Z (float, the expected depth),
// N.X N.Y N.Z (float, premultiplied) and id (uint, 4294967295 where nothing is drawn); a PNG
// is refused with a sentence (checkLayersPath).
void writeImage(const std::string& path, const ImageData& image, const PixelLayers* layers = nullptr,
                LayerSet which = {});
void writePng(const std::string& path, const ImageData& image);
void writeExr(const std::string& path, const ImageData& image, const PixelLayers* layers = nullptr,
              LayerSet which = {});
// Throws Error unless `path` can hold `which` layers (an .exr), naming the file.
void checkLayersPath(const std::string& path, LayerSet which);

// Throws Error unless `path` has a supported image extension and its directory exists.
void checkImagePath(const std::string& path);

// Write `text` to `path` atomically (temporary file and rename); throws Error on failure.
void writeTextFile(const std::string& path, const std::string& text);

}  // namespace psplat

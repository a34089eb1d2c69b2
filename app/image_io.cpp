#include "app/image_io.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfOutputFile.h>
#include <png.h>

#include "core/atomic_file.h"
#include "model/error.h"

namespace psplat {
namespace fs = std::filesystem;
namespace {

std::string extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

}  // namespace

void checkImagePath(const std::string& path) {
  const std::string ext = extension(path);
  if (ext != ".png" && ext != ".exr")
    throw Error(path + ": unsupported image type \"" + ext + "\"; use .png (8-bit) or .exr (float)");
  const fs::path dir = fs::path(path).parent_path();
  std::error_code ec;
  if (!dir.empty() && !fs::is_directory(dir, ec))
    throw Error(path + ": cannot be written, the directory " + dir.string() + " does not exist");
}

void checkLayersPath(const std::string& path, LayerSet which) {
  if (which.any() && extension(path) != ".exr")
    throw Error(path + ": the " + toString(which) + " layers go into an OpenEXR file beside colour, and a PNG holds "
                "colour only; write -o OUT.exr");
}

void writeImage(const std::string& path, const ImageData& image, const PixelLayers* layers, LayerSet which) {
  checkImagePath(path);
  checkLayersPath(path, which);
  if (extension(path) == ".png")
    writePng(path, image);
  else
    writeExr(path, image, layers, which);
}

void writePng(const std::string& path, const ImageData& image) {
  // The 8-bit RGB rows first, then libpng's simplified API, which catches its own longjmp
  // inside libpng: no setjmp here, so no C++ object can be jumped over.
  std::vector<png_byte> rgb(std::size_t(image.width) * image.height * 3);
  for (std::size_t p = 0; p < std::size_t(image.width) * image.height; ++p)
    for (int c = 0; c < 3; ++c) {
      const float v = image.rgba[p * 4 + c];
      rgb[p * 3 + c] = png_byte(std::lround(std::clamp(std::isfinite(v) ? v : 0.0f, 0.0f, 1.0f) * 255.0f));
    }
  writeFileAtomically(path, [&](const std::string& tmp) {
    FILE* file = std::fopen(tmp.c_str(), "wb");
    if (!file) throw Error(path + ": cannot be written (" + std::strerror(errno) + ")");
    png_image png{};
    png.version = PNG_IMAGE_VERSION;
    png.width = image.width;
    png.height = image.height;
    png.format = PNG_FORMAT_RGB;
    const bool encoded = png_image_write_to_stdio(&png, file, 0, rgb.data(), 0, nullptr);
    const std::string message = png.message;
    png_image_free(&png);
    const bool flushed = std::fflush(file) == 0 && !std::ferror(file);
    const int flushError = errno;
    const bool closed = std::fclose(file) == 0;
    if (!encoded) throw Error(path + ": PNG encoding failed (" + message + ")");
    if (!flushed || !closed) throw Error(path + ": cannot be written (" + std::strerror(flushed ? errno : flushError) + ")");
  });
}

void writeExr(const std::string& path, const ImageData& image, const PixelLayers* layers, LayerSet which) {
  if (which.any() && (!layers || layers->width != image.width || layers->height != image.height))
    throw Error(path + ": the " + toString(which) + " layers were asked for, but the frame drew none");
  writeFileAtomically(path, [&](const std::string& tmp) {
    try {
      Imf::Header header(int(image.width), int(image.height));
      const char* names[4] = {"R", "G", "B", "A"};
      for (const char* n : names) header.channels().insert(n, Imf::Channel(Imf::FLOAT));
      const char* normalNames[3] = {"N.X", "N.Y", "N.Z"};
      if (which.depth) header.channels().insert("Z", Imf::Channel(Imf::FLOAT));
      if (which.normal)
        for (const char* n : normalNames) header.channels().insert(n, Imf::Channel(Imf::FLOAT));
      if (which.id) header.channels().insert("id", Imf::Channel(Imf::UINT));
      Imf::OutputFile file(tmp.c_str(), header);
      Imf::FrameBuffer fb;
      const std::size_t xStride = 4 * sizeof(float), yStride = xStride * image.width;
      for (int c = 0; c < 4; ++c)
        fb.insert(names[c], Imf::Slice(Imf::FLOAT, (char*)(image.rgba.data() + c), xStride, yStride));
      if (which.depth)
        fb.insert("Z", Imf::Slice(Imf::FLOAT, (char*)layers->depth.data(), sizeof(float), sizeof(float) * image.width));
      if (which.normal)
        for (int c = 0; c < 3; ++c)
          fb.insert(normalNames[c], Imf::Slice(Imf::FLOAT, (char*)(layers->normal.data() + c), 3 * sizeof(float),
                                               3 * sizeof(float) * image.width));
      if (which.id)
        fb.insert("id", Imf::Slice(Imf::UINT, (char*)layers->id.data(), sizeof(std::uint32_t),
                                   sizeof(std::uint32_t) * image.width));
      file.setFrameBuffer(fb);
      file.writePixels(int(image.height));
    } catch (const std::exception& e) {
      throw Error(path + ": cannot be written (" + e.what() + ")");
    }
  });
}

void writeTextFile(const std::string& path, const std::string& text) {
  const fs::path dir = fs::path(path).parent_path();
  std::error_code ec;
  if (!dir.empty() && !fs::is_directory(dir, ec))
    throw Error(path + ": cannot be written, the directory " + dir.string() + " does not exist");
  writeFileAtomically(path, [&](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    out.close();
    if (!out) throw Error(path + ": cannot be written (" + std::strerror(errno) + ")");
  });
}

}  // namespace psplat

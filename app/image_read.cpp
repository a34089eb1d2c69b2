#include "app/image_read.h"

#include <algorithm>
#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <png.h>

#include "model/error.h"

namespace psplat {
namespace {

// libpng reports errors by longjmp: the decoding below keeps no C++ object alive across the
// setjmp, and hands its rows back in a malloc'd buffer.
struct PngDecode {
  char message[256] = "";
  png_uint_32 width = 0, height = 0;
  int channels = 0, bitDepth = 0;
  unsigned char* pixels = nullptr;  // rows tightly packed, big-endian 16-bit samples
};

void pngError(png_structp png, png_const_charp message) {
  auto* state = static_cast<PngDecode*>(png_get_error_ptr(png));
  std::snprintf(state->message, sizeof state->message, "%s", message);
  png_longjmp(png, 1);
}
void pngWarning(png_structp, png_const_charp) {}

bool decodePng(std::FILE* file, PngDecode* state) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, state, pngError, pngWarning);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    std::free(state->pixels);
    state->pixels = nullptr;
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_init_io(png, file);
  png_read_info(png, info);
  png_set_palette_to_rgb(png);
  png_set_expand_gray_1_2_4_to_8(png);
  png_set_tRNS_to_alpha(png);
  png_read_update_info(png, info);
  state->width = png_get_image_width(png, info);
  state->height = png_get_image_height(png, info);
  state->channels = png_get_channels(png, info);
  state->bitDepth = png_get_bit_depth(png, info);
  const std::size_t rowBytes = png_get_rowbytes(png, info);
  state->pixels = static_cast<unsigned char*>(std::malloc(rowBytes * state->height + 1));
  if (!state->pixels) png_error(png, "out of memory");
  for (png_uint_32 y = 0; y < state->height; ++y) png_read_row(png, state->pixels + rowBytes * y, nullptr);
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

std::string extensionOf(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

}  // namespace

ImageFile readPng(const std::string& path) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) throw Error(path + ": cannot be read (" + std::strerror(errno) + ")");
  PngDecode state;
  const bool ok = decodePng(file, &state);
  std::fclose(file);
  if (!ok) throw Error(path + ": not a readable PNG (" + (state.message[0] ? state.message : "libpng failed") + ")");
  ImageFile image;
  image.width = state.width;
  image.height = state.height;
  static const std::vector<std::string> names[5] = {{}, {"Y"}, {"Y", "A"}, {"R", "G", "B"}, {"R", "G", "B", "A"}};
  image.channels = names[std::clamp(state.channels, 0, 4)];
  const std::size_t n = std::size_t(state.width) * state.height * std::size_t(state.channels);
  image.values.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    image.values[i] = state.bitDepth == 16 ? ((state.pixels[2 * i] << 8) | state.pixels[2 * i + 1]) / 65535.0
                                           : state.pixels[i] / 255.0;
  std::free(state.pixels);
  return image;
}

ImageFile readExr(const std::string& path) {
  try {
    Imf::InputFile file(path.c_str());
    const Imath::Box2i window = file.header().dataWindow();
    ImageFile image;
    image.width = std::uint32_t(window.max.x - window.min.x + 1);
    image.height = std::uint32_t(window.max.y - window.min.y + 1);
    image.premultiplied = true;
    std::vector<std::string> rest;
    for (auto c = file.header().channels().begin(); c != file.header().channels().end(); ++c) rest.push_back(c.name());
    for (const char* name : {"R", "G", "B", "A"})
      if (const auto it = std::find(rest.begin(), rest.end(), name); it != rest.end()) {
        image.channels.push_back(name);
        rest.erase(it);
      }
    image.channels.insert(image.channels.end(), rest.begin(), rest.end());
    const std::size_t c = image.channels.size(), pixels = std::size_t(image.width) * image.height;
    std::vector<float> values(pixels * c);
    Imf::FrameBuffer fb;
    const std::size_t xStride = c * sizeof(float), yStride = xStride * image.width;
    char* origin = reinterpret_cast<char*>(values.data()) - window.min.x * xStride - window.min.y * yStride;
    for (std::size_t i = 0; i < c; ++i)
      fb.insert(image.channels[i], Imf::Slice(Imf::FLOAT, origin + i * sizeof(float), xStride, yStride));
    file.setFrameBuffer(fb);
    file.readPixels(window.min.y, window.max.y);
    image.values.assign(values.begin(), values.end());
    return image;
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error(path + ": not a readable OpenEXR file (" + e.what() + ")");
  }
}

ImageFile readImageFile(const std::string& path) {
  const std::string ext = extensionOf(path);
  if (ext == ".png") return readPng(path);
  if (ext == ".exr") return readExr(path);
  throw Error(path + ": unsupported image type \"" + ext + "\"; psplat reads .png and .exr");
}

bool unpremultiply(ImageFile& image) {
  const auto alpha = std::find(image.channels.begin(), image.channels.end(), "A");
  if (!image.premultiplied || alpha == image.channels.end()) return false;
  const std::size_t c = image.channels.size(), a = std::size_t(alpha - image.channels.begin());
  for (std::size_t p = 0; p + c <= image.values.size(); p += c) {
    const double w = image.values[p + a];
    for (std::size_t i = 0; i < c; ++i)
      if (i != a && (image.channels[i] == "R" || image.channels[i] == "G" || image.channels[i] == "B" || image.channels[i] == "Y"))
        image.values[p + i] = w > 0.0 ? image.values[p + i] / w : 0.0;
  }
  image.premultiplied = false;
  return true;
}

}  // namespace psplat

// A region of a PNG enlarged by pixel replication, for figures that must show what a small
// image hides (docs/make_figures.sh):  psplat_png_crop IN.png X Y W H ZOOM OUT.png
#include <png.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "model/error.h"

int main(int argc, char** argv) {
  if (argc != 8) {
    std::fprintf(stderr, "usage: psplat_png_crop IN.png X Y W H ZOOM OUT.png\n");
    return 2;
  }
  png_image in{};
  in.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&in, argv[1])) {
    std::fprintf(stderr, "psplat_png_crop: %s: %s\n", argv[1], in.message);
    return 1;
  }
  in.format = PNG_FORMAT_RGB;
  std::vector<png_byte> pixels(PNG_IMAGE_SIZE(in));
  if (!png_image_finish_read(&in, nullptr, pixels.data(), 0, nullptr)) {
    std::fprintf(stderr, "psplat_png_crop: %s: %s\n", argv[1], in.message);
    return 1;
  }
  const long x0 = std::atol(argv[2]), y0 = std::atol(argv[3]), w = std::atol(argv[4]), h = std::atol(argv[5]);
  const long zoom = std::atol(argv[6]);
  if (x0 < 0 || y0 < 0 || w < 1 || h < 1 || zoom < 1 || zoom > 64 || x0 + w > long(in.width) || y0 + h > long(in.height)) {
    std::fprintf(stderr, "psplat_png_crop: the region %ldx%ld at %ld,%ld (zoom %ld) does not fit %s (%ux%u)\n", w, h, x0,
                 y0, zoom, argv[1], in.width, in.height);
    return 2;
  }
  png_image out{};
  out.version = PNG_IMAGE_VERSION;
  out.width = png_uint_32(w * zoom);
  out.height = png_uint_32(h * zoom);
  out.format = PNG_FORMAT_RGB;
  std::vector<png_byte> crop(std::size_t(out.width) * out.height * 3);
  for (long y = 0; y < long(out.height); ++y)
    for (long x = 0; x < long(out.width); ++x)
      for (int c = 0; c < 3; ++c)
        crop[(std::size_t(y) * out.width + x) * 3 + c] = pixels[(std::size_t(y0 + y / zoom) * in.width + x0 + x / zoom) * 3 + c];
  try {
    psplat::writeFileAtomically(argv[7], [&](const std::string& temporary) {
      if (!png_image_write_to_file(&out, temporary.c_str(), 0, crop.data(), 0, nullptr))
        throw psplat::Error(std::string(argv[7]) + ": cannot be written (" + out.message + ")");
    });
  } catch (const psplat::Error& e) {
    std::fprintf(stderr, "psplat_png_crop: %s\n", e.what());
    return 1;
  }
  return 0;
}

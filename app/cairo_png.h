// A cairo surface written as a PNG file atomically (a temporary name beside it, renamed into
// place; core/atomic_file.h), and destroyed whether or not the write succeeds: the one ending of
// every picture psplat draws with cairo (the trade-off plots, the tile heat map).
#pragma once

#include <string>

#include <cairo.h>

#include "core/atomic_file.h"
#include "model/error.h"

namespace psplat {

// Takes ownership of `surface`. Throws Error naming `path` when cairo cannot write it.
inline void writeSurfacePng(cairo_surface_t* surface, const std::string& path) {
  try {
    writeFileAtomically(path, [&](const std::string& temporary) {
      const cairo_status_t status = cairo_surface_write_to_png(surface, temporary.c_str());
      if (status != CAIRO_STATUS_SUCCESS) throw Error(path + ": cannot be written (" + cairo_status_to_string(status) + ")");
    });
  } catch (...) {
    cairo_surface_destroy(surface);
    throw;
  }
  cairo_surface_destroy(surface);
}

}  // namespace psplat

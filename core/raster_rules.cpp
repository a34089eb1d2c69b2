#include "core/raster_rules.h"

#include <algorithm>
#include <cmath>

#include "model/error.h"

namespace psplat {
namespace {

// The vertex stage's clip x or y (position / size * 2 - 1) and the rasterizer's viewport
// transform back to window coordinates (ndc * size/2 + size/2), then snapped to the grid.
std::int64_t snappedWindowCoordinate(float position, float size, int subpixelBits) {
  const float scaled = position / size;
  const float ndc = scaled * 2.0f - 1.0f;
  const float half = size * 0.5f;
  const float product = ndc * half;
  const float window = product + half;
  return snapToSubpixel(window, subpixelBits);
}

std::int64_t ceilDiv(std::int64_t a, std::int64_t b) { return a >= 0 ? (a + b - 1) / b : -((-a) / b); }

}  // namespace

RasterLimits rasterLimits(const std::string& deviceName, std::uint32_t subpixelBits, float maxPointSize) {
  if (subpixelBits > std::uint32_t(kMaxSubpixelBits))
    throw Error("device \"" + deviceName + "\" snaps to 2^-" + std::to_string(subpixelBits) +
                " pixel (VkPhysicalDeviceLimits::subPixelPrecisionBits " + std::to_string(subpixelBits) +
                "); psplat's rasterizer rules reproduce 0 to " + std::to_string(kMaxSubpixelBits) + " sub-pixel bits");
  if (!(maxPointSize >= 1.0f) || !std::isfinite(maxPointSize))
    throw Error("device \"" + deviceName + "\" draws points up to " + std::to_string(maxPointSize) +
                " pixels (VkPhysicalDeviceLimits::pointSizeRange[1]); psplat's rasterizer rules need at least 1");
  return {int(subpixelBits), maxPointSize};
}

std::int64_t snapToSubpixel(float x, int subpixelBits) {
  // x is a float, so x 2^bits is exact in double and so is its fraction: no call to round().
  double v = double(x) * double(std::int64_t(1) << subpixelBits);
  v = std::clamp(v, -4.0e18, 4.0e18);
  const std::int64_t t = std::int64_t(v);  // toward zero
  const double fraction = v - double(t);
  return fraction >= 0.5 ? t + 1 : fraction <= -0.5 ? t - 1 : t;
}

SpriteCoverage spriteCoverage(const f32::SplatSetup& setup, bool quad, float width, float height, int bits,
                              float maxPointSize) {
  const float cx = setup.center.x, cy = setup.center.y, cover = setup.cover;
  SpriteCoverage c;
  if (!quad) {
    const float size = 2.0f * cover;
    const std::int64_t s = snapToSubpixel(std::clamp(size, 1.0f, maxPointSize), bits);
    const std::int64_t sx = snappedWindowCoordinate(cx, width, bits), sy = snappedWindowCoordinate(cy, height, bits);
    c.loX = 2 * sx - s, c.hiX = 2 * sx + s, c.loY = 2 * sy - s, c.hiY = 2 * sy + s;
  } else {
    const float x0 = cx + -1.0f * cover, x1 = cx + 1.0f * cover;
    const float y0 = cy + -1.0f * cover, y1 = cy + 1.0f * cover;
    c.loX = 2 * snappedWindowCoordinate(x0, width, bits), c.hiX = 2 * snappedWindowCoordinate(x1, width, bits);
    c.loY = 2 * snappedWindowCoordinate(y0, height, bits), c.hiY = 2 * snappedWindowCoordinate(y1, height, bits);
  }
  return c;
}

void coveredRange(std::int64_t lo, std::int64_t hi, int subpixelBits, std::int64_t& first, std::int64_t& last) {
  const std::int64_t unit = std::int64_t(1) << subpixelBits;  // (2i+1) * unit lies in [lo, hi)
  first = ceilDiv(lo - unit, 2 * unit);
  last = ceilDiv(hi - unit, 2 * unit) - 1;
}

}  // namespace psplat

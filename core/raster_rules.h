// Lavapipe's rasterizer rules for a splat's sprite, stated once: the hardware model's vertex
// stage (hwmodel/splat_unit.h) and the compute backend's coverage (core/tile_bins.h) both call
// them, so the pixels the model and the compute backend shade are the raster backend's.
#pragma once

#include <cstdint>
#include <string>

#include "core/splat_math.h"

namespace psplat {

// The sub-pixel precisions these rules are written for: a grid of 2^-0 to 2^-16 pixel (Vulkan
// devices report 4 to 8 bits, lavapipe 8; psplat hw --subpixel-bits takes the same range).
constexpr int kMaxSubpixelBits = 16;

// What the rules take from a device: its VkPhysicalDeviceLimits::subPixelPrecisionBits and the
// largest point (pointSizeRange[1]).
struct RasterLimits {
  int subpixelBits = 8;         // lavapipe's
  float maxPointSize = 255.0f;  // lavapipe's
};

// Device `deviceName`'s limits as the rules take them. Throws Error, naming the device, the
// limit and its value, for sub-pixel bits beyond kMaxSubpixelBits, which the rules (and the
// hardware model built on them) do not reproduce, or a largest point below 1 pixel.
RasterLimits rasterLimits(const std::string& deviceName, std::uint32_t subpixelBits, float maxPointSize);

// A window coordinate or point size in units of 2^-subpixelBits pixel, rounded to nearest with
// ties away from zero: lavapipe's fixed-point conversion (a centre at exactly half a unit
// rounds up, found on the terrain scene, where nearest-even dropped one fragment). Values beyond
// +-2^62 units, far outside any image, are clamped first so that the conversion is defined.
std::int64_t snapToSubpixel(float x, int subpixelBits);

// A sprite's coverage in units of 2^-subpixelBits pixel: pixel i is covered when
// lo <= (2i+1) * 2^(subpixelBits-1) * 2 < hi on each axis, all doubled so a point's half size
// stays an integer.
struct SpriteCoverage {
  std::int64_t loX = 0, hiX = 0, loY = 0, hiY = 0;
};

// The vertex stage's clip coordinates and the viewport transform back, snapped: a point
// (quad = false) of size 2 cover at the centre, clamped to [1, maxPointSize], or a quad
// [c - cover, c + cover]^2 of two triangles (the top-left rule covers [lo, hi) on each axis).
SpriteCoverage spriteCoverage(const f32::SplatSetup& setup, bool quad, float width, float height, int subpixelBits,
                              float maxPointSize);

// The pixel index range [first, last] on one axis that a coverage interval [lo, hi) (doubled
// units, see SpriteCoverage) covers; first > last when none. Not clipped to the image.
void coveredRange(std::int64_t lo, std::int64_t hi, int subpixelBits, std::int64_t& first, std::int64_t& last);

}  // namespace psplat

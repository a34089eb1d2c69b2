// The splat unit's stages, one splat and one pixel at a time: the vertex stage's snapping and
// point rules, the rasterizer's covered range and the fragment stage's footprint and table
// arithmetic, in float32 as lavapipe computes them (splat_unit.h declares them). The frame's
// simulation, tile by tile with the blend unit, is splat_unit.cpp.
#include "hwmodel/splat_unit.h"

#include <cmath>
#include <cstdint>

namespace psplat::hw {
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

std::int64_t snapToSubpixel(float x, int subpixelBits) {
  return std::int64_t(std::round(double(x) * double(std::int64_t(1) << subpixelBits)));
}

BlendOperator blendOperatorFor(Composite composite) {
  if (composite == Composite::Under) return BlendOperator::Under;
  return composite == Composite::Over ? BlendOperator::OverPremultiplied : BlendOperator::Additive;
}

FrameConstants frameConstants(const DrawList& list, int lutEntries) {
  FrameConstants f;
  f.params = frameParams(list.frame, lutEntries);
  f.math = splatFrame32(f.params);
  f.aa = std::uint32_t(list.frame.settings.aa);
  f.mapping = std::uint32_t(list.frame.settings.footprint);
  f.ellipsoids = list.frame.ellipsoids;
  return f;
}

VertexOutput shadeVertex(const DrawItem& item, const FrameConstants& frame, const SplatUnitConfig& config) {
  VertexOutput v;
  const glm::vec3 rel(item.splatF.relPosition);
  if (frame.ellipsoids) {
    const gpu::GpuShape& g = item.shapeF;
    v.setup = f32::setupEllipsoid(rel, glm::vec3(g.axis[0]), glm::vec3(g.axis[1]), glm::vec3(g.axis[2]),
                                  glm::vec3(g.axis[0].w, g.axis[1].w, g.axis[2].w), frame.math, frame.aa, frame.mapping);
  } else {
    v.setup = f32::setupSphere(rel, item.splatF.relPosition.w, frame.math, frame.aa, frame.mapping);
  }
  float attenuation = v.setup.alphaScale;
  static const NumberFormat kBinary32 = binary32Format();
  if (!(config.attenuationFormat == kBinary32))
    attenuation = float(config.attenuationFormat.decode(config.attenuationFormat.encode(attenuation, config.rounding)));
  v.colorAlpha = glm::vec4(glm::vec3(item.splatF.colorAlpha), item.splatF.colorAlpha.a * attenuation);

  const int bits = config.subpixelBits;
  const float cx = v.setup.center.x, cy = v.setup.center.y, cover = v.setup.cover;
  const float width = frame.math.width, height = frame.math.height;
  if (item.path == DrawPath::Point) {
    const float size = 2.0f * cover;
    const float clamped = std::clamp(size, 1.0f, float(config.maxPointSize));
    const std::int64_t s = snapToSubpixel(clamped, bits);
    const std::int64_t sx = snappedWindowCoordinate(cx, width, bits);
    const std::int64_t sy = snappedWindowCoordinate(cy, height, bits);
    v.loX = 2 * sx - s, v.hiX = 2 * sx + s;
    v.loY = 2 * sy - s, v.hiY = 2 * sy + s;
  } else {
    // Two triangles over [c - cover, c + cover]^2: the top-left rule covers [lo, hi) on each axis.
    const float x0 = cx + -1.0f * cover, x1 = cx + 1.0f * cover;
    const float y0 = cy + -1.0f * cover, y1 = cy + 1.0f * cover;
    v.loX = 2 * snappedWindowCoordinate(x0, width, bits);
    v.hiX = 2 * snappedWindowCoordinate(x1, width, bits);
    v.loY = 2 * snappedWindowCoordinate(y0, height, bits);
    v.hiY = 2 * snappedWindowCoordinate(y1, height, bits);
  }
  return v;
}

void coveredRange(std::int64_t lo, std::int64_t hi, int subpixelBits, std::int64_t& first, std::int64_t& last) {
  const std::int64_t unit = std::int64_t(1) << subpixelBits;  // (2i+1) * unit lies in [lo, hi)
  first = ceilDiv(lo - unit, 2 * unit);
  last = ceilDiv(hi - unit, 2 * unit) - 1;
}

float shadeFragment(const VertexOutput& v, float pixelX, float pixelY, const FrameConstants& frame,
                    const std::vector<float>& table) {
  const glm::vec2 coordinate = footprintCoordinate32(frame.math, frame.ellipsoids, FootprintMode(frame.mapping),
                                                     v.setup, {pixelX, pixelY});
  const float u = coordinate.x;
  if (!(u < 1.0f)) return -1.0f;
  const std::uint32_t entries = std::uint32_t(table.size());
  const float x = u * float(entries - 1u);
  const std::uint32_t i = std::min(std::uint32_t(x), entries - 2u);
  const float t = x - float(i);
  const float a = table[i], b = table[i + 1];
  const float difference = b - a;
  const float step = difference * t;
  float value = a + step;
  if (frame.ellipsoids) value = value * coordinate.y;  // the exact mapping's lambda_c / lambda_p
  return v.colorAlpha.a * value;
}

}  // namespace psplat::hw

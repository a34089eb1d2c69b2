// Which splats a frame draws, in which order, by which path: the one draw order the engine's
// backends and the hardware model share (hwmodel/draw_list.h adds the model's per-splat values).
#pragma once

#include <cstdint>
#include <vector>

#include "core/primitive.h"
#include "scenes/scene.h"

namespace psplat {

enum class DrawPath : std::uint8_t { Point, Quad };

struct DrawOrderEntry {
  double depth = 0.0;       // eye-space z, float64: the sort key
  std::uint32_t index = 0;  // into scene.splats
  DrawPath path = DrawPath::Point;
  bool atK = false;         // --show-k: drawn black (white in X-ray mode), opaque, last
};

struct DrawOrder {
  PrimitiveFrame frame;
  std::vector<DrawOrderEntry> entries;  // in draw order
};

// Cull, choose the draw path, sort back to front for `over` (equal depths keep input order) or
// keep input order for `xray` (points first), and with --show-k move the splats at k last.
// `maxPointSize`: the device's largest point (255 on lavapipe); wider splats take the quad path.
DrawOrder prepareDrawOrder(const Scene& scene, const PrimitiveSettings& settings, Composite composite, bool showK,
                           double maxPointSize);

// A point sprite is clipped by its centre, so splats whose centre lies within this margin of
// the image border or beyond it take the quad path; the margin covers float32 differences
// between the CPU's centre and the vertex stage's.
constexpr double kCentreMargin = 1.0 / 64.0;

}  // namespace psplat

// Which splats a frame draws, in which order, by which path: the one draw order the engine's
// backends and the hardware model share (hwmodel/draw_list.h adds the model's per-splat values).
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/primitive.h"
#include "core/scratch_array.h"
#include <psplat/scene.h>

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

// Working storage for the draw order's sort, kept between frames by a caller that prepares
// every frame.
using DrawOrderScratch = ScratchArray<DrawOrderEntry>;

// The same into `order`, reusing its storage and that of `scratch`: a caller that prepares
// every frame allocates nothing once both are large enough.
// `camera`: draw with it instead of the scene's own (core/primitive.h's FrameCamera).
void prepareDrawOrder(const Scene& scene, const PrimitiveSettings& settings, Composite composite, bool showK,
                      double maxPointSize, DrawOrder& order, DrawOrderScratch& scratch,
                      const FrameCamera* camera = nullptr);

// Back to front by depth, equal depths in their present order: the `over` order. A stable
// radix sort on the float64 depth's bits on every core (core/radix_sort.h; docs/performance.md
// measures it against std::sort); the result equals std::stable_sort by descending depth for any
// NaN-free depths, -0 and +0 counting as equal.
void sortBackToFront(std::vector<DrawOrderEntry>& entries, DrawOrderScratch& scratch);
void sortBackToFront(std::vector<DrawOrderEntry>& entries);

// The unsigned integer an ascending sort of which is a back-to-front sort of depths (greater
// depth, smaller key; -0 and +0 equal): the radix sorts' key.
std::uint64_t backToFrontKey(double depth);

// Whether splat `index` is drawn (in front of the near plane and overlapping the image), and
// if so its entry: depth, draw path and --show-k mark. prepareDrawOrder's test, which the
// compute backend's binner (core/tile_bins.h) makes splat by splat in input order too.
bool classifySplat(const PrimitiveFrame& frame, const Scene& scene, std::size_t index, double maxPointSize, bool showK,
                   DrawOrderEntry& entry);

// A point sprite is clipped by its centre, so splats whose centre lies within this margin of
// the image border or beyond it take the quad path; the margin covers float32 differences
// between the CPU's centre and the vertex stage's.
constexpr double kCentreMargin = 1.0 / 64.0;

}  // namespace psplat

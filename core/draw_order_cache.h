// A draw order kept between frames, so that a renderer redrawing an unchanged scene from an
// unchanged camera skips the prepare (cull, project, sort) altogether.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "core/draw_order.h"

namespace psplat {

class DrawOrderCache {
 public:
  // What prepareDrawOrder(scene, settings, composite, showK, maxPointSize) returns, prepared
  // again only when an input changed since the last call. The key, compared bit for bit: the
  // camera, the image size, the scene's spacing and kernel, `settings`, `composite`, `showK`,
  // `maxPointSize`, and the scene's identity: its address, the address and length of its splat
  // and shape arrays, and the positions, radii and shapes of at most 64 evenly spaced splats
  // (the first and the last among them).
  //
  // That identity cannot see every edit in place: a caller that changes splats or shapes
  // without reallocating them, or that reuses a Scene object for other splats of the same
  // count, must call invalidate() before the next get(). Colours and alphas do not change the
  // order; a caller that also skips its upload on a hit must invalidate() after editing those.
  //
  // The reference stays valid until the next get() or the cache's destruction.
  const DrawOrder& get(const Scene& scene, const PrimitiveSettings& settings, Composite composite, bool showK,
                       double maxPointSize);

  // Whether the last get() returned the kept order without preparing (false before any get()).
  bool lastWasHit() const { return lastWasHit_; }

  // Forget the kept order: the next get() prepares.
  void invalidate() { valid_ = false; }

 private:
  std::vector<std::uint64_t> key_, probe_;  // every input's bits, as above
  bool valid_ = false;
  bool lastWasHit_ = false;
  DrawOrder order_;
  DrawOrderScratch scratch_;
};

}  // namespace psplat

// What a prepared frame depends on (FrameKey), and a draw order kept between frames under that
// key, so that a renderer redrawing an unchanged scene from an unchanged camera skips the
// prepare (cull, project, sort) altogether. Both backends key their caches on FrameKey: the
// raster backend's order (DrawOrderCache) and the compute backend's whole prepare.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "core/draw_order.h"

namespace psplat {

// Every input that changes a frame's image, compared bit for bit: the camera, the image size,
// the scene's spacing and kernel, every splat (position, colour, alpha, radius, normal) and
// every shape through a 64-bit hash of their arrays' bytes with the arrays' lengths, `settings`,
// `composite`, `showK`, `maxPointSize`, and `extra`: the caller's own settings words (what else
// its prepare depends on, such as the table size or the compute backend's tile and bin shape).
// The scene's address and name are not part of it: two scenes of the same contents are the
// same frame. Building one reads every splat and shape once (hashBytes); docs/rendering.md
// measures it against the prepare it saves. With `revision`, the splats and shapes are keyed
// by that number instead (and their counts), read nowhere: the engine's renderers count
// their scene's explicit updates (psplat/psplat.h's Renderer::update) so.
class FrameKey {
 public:
  FrameKey() = default;  // matches no frame
  FrameKey(const Scene& scene, const PrimitiveSettings& settings, Composite composite, bool showK, double maxPointSize,
           std::span<const std::uint64_t> extra = {}, std::optional<std::uint64_t> revision = {},
           const FrameCamera* camera = nullptr);
  bool operator==(const FrameKey& other) const = default;

 private:
  std::vector<std::uint64_t> words_;
};

// A 64-bit hash of `bytes` bytes at `data` (xxHash64's rounds and avalanche, seed 0): FrameKey's
// hash of the splat and shape arrays.
std::uint64_t hashBytes(const void* data, std::size_t bytes);

class DrawOrderCache {
 public:
  // What prepareDrawOrder(scene, settings, composite, showK, maxPointSize) returns, prepared
  // again only when the FrameKey of these arguments (and `extra`) changed since the last call.
  // The key sees every edit in place, colours and alphas included, so no call to invalidate()
  // is needed after one. The reference stays valid until the next get() or the cache's
  // destruction.
  const DrawOrder& get(const Scene& scene, const PrimitiveSettings& settings, Composite composite, bool showK,
                       double maxPointSize, std::span<const std::uint64_t> extra = {},
                       std::optional<std::uint64_t> revision = {}, const FrameCamera* camera = nullptr);

  // Counts the orders prepared (not kept): a holder of the last order's copy compares it.
  std::uint64_t generation() const { return generation_; }

  // Whether the last get() returned the kept order without preparing (false before any get()).
  bool lastWasHit() const { return lastWasHit_; }

  // Forget the kept order: the next get() prepares (to time a prepare, as psplat bench does).
  void invalidate() { key_ = FrameKey{}; }

 private:
  FrameKey key_;  // of the kept order; empty when there is none
  bool lastWasHit_ = false;
  std::uint64_t generation_ = 0;
  DrawOrder order_;
  DrawOrderScratch scratch_;
};

}  // namespace psplat

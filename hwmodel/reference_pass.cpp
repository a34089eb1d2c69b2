// The float64 reference's pass: the same draw list, every value in double (exact projection,
// no snapping, the table in double, blending in double).
#include <algorithm>
#include <cmath>

#include "core/footprint.h"
#include "hwmodel/simulation.h"

namespace psplat::hw::sim {

// The float64 reference's pass.
std::size_t drawReference(const Preparation& p, const DrawList& list, BlendOperator op, TilePool& pool, double* image,
                          std::atomic<std::uint8_t>* changed) {
  const bool premultiplied = takesPremultiplied(op);
  const std::uint32_t width = p.width;
  return pool.run([&](std::uint32_t tile) {
    const int ts = p.ts;
    const std::int64_t tx0 = std::int64_t(tile % p.tilesX) * ts, ty0 = std::int64_t(tile / p.tilesX) * ts;
    const std::int64_t tx1 = std::min<std::int64_t>(tx0 + ts, p.width) - 1, ty1 = std::min<std::int64_t>(ty0 + ts, p.height) - 1;
    std::size_t fragments = 0;
    for (std::uint32_t n : p.tiles[tile]) {
      const DrawItem& item = list.items[n];
      bool referenceChanged = false;
      const glm::dvec2 c = item.projected.centerPx;
      const double r = item.projected.coverPx;
      const double a0 = item.alpha * item.projected.alphaScale;
      const std::int64_t x0 = std::max<std::int64_t>(tx0, std::int64_t(std::floor(c.x - r - 0.5)));
      const std::int64_t x1 = std::min<std::int64_t>(tx1, std::int64_t(std::ceil(c.x + r)));
      const std::int64_t y0 = std::max<std::int64_t>(ty0, std::int64_t(std::floor(c.y - r - 0.5)));
      const std::int64_t y1 = std::min<std::int64_t>(ty1, std::int64_t(std::ceil(c.y + r)));
      for (std::int64_t y = y0; y <= y1; ++y)
        for (std::int64_t x = x0; x <= x1; ++x) {
          const glm::dvec2 coordinate = footprintCoordinate64(list.frame, item.projected.setup, {x + 0.5, y + 0.5});
          if (!(coordinate.x < 1.0)) continue;
          ++fragments;
          const double alpha = a0 * sampleTable(p.tableD, coordinate.x) * coordinate.y;
          double* d = &image[(std::size_t(y) * width + std::size_t(x)) * 4];
          const double before[4] = {d[0], d[1], d[2], d[3]};
          const double da = d[3];
          for (int ch = 0; ch < 4; ++ch) {
            const double s = ch == 3 ? alpha : item.color[ch] * (premultiplied ? alpha : 1.0);
            switch (op) {
              case BlendOperator::OverPremultiplied: d[ch] = s + d[ch] * (1.0 - alpha); break;
              case BlendOperator::OverStraight: d[ch] = (ch == 3 ? s : s * alpha) + d[ch] * (1.0 - alpha); break;
              case BlendOperator::Under: d[ch] = s * (1.0 - da) + d[ch]; break;
              case BlendOperator::Additive: d[ch] = s + d[ch]; break;
            }
          }
          // A change within double rounding noise (white over opaque white) is no contribution.
          for (int ch = 0; ch < 4; ++ch) referenceChanged |= std::abs(d[ch] - before[ch]) > 0x1p-40 * std::abs(before[ch]);
        }
      if (referenceChanged && !changed[n].load(std::memory_order_relaxed)) changed[n].store(1, std::memory_order_relaxed);
    }
    return fragments;
  });
}

}  // namespace psplat::hw::sim

// The compute backend's CPU side (no Vulkan): each drawn splat's float32 set-up, exactly as the
// raster backend's vertex stage computes it (core/splat_math.glsl), the pixels the raster
// backend's point sprite or quad covers (lavapipe's rules, core/raster_rules.h, which the
// hardware model's vertex stage calls too), and the bins: per bin of 8 to 64 pixels (a rectangle, one
// subgroup of the tile pass), the splats that cover any of them, in draw order.
//
// One call does it all on every core: each thread sets up a contiguous chunk of the draw
// order and counts, per screen tile and per bin, what its chunk adds; prefix sums over the
// chunks give every thread its own place in each tile's records and each bin's list; each
// thread then writes its chunk's records and list entries there. Every list keeps the draw
// order (the chunks are in draw order and each writes in order) without sorting again, and the
// result does not depend on the number of threads.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "core/compute_shared.h"
#include "core/draw_order.h"
#include "core/splat_math.h"
#include "core/splat_shared.h"
#include <psplat/scene.h>

namespace psplat {

// An inclusive pixel range, clipped to the image; empty when x0 > x1 or y0 > y1.
struct PixelBox {
  std::int32_t x0 = 0, y0 = 0, x1 = -1, y1 = -1;
  bool empty() const { return x0 > x1 || y0 > y1; }
};

// What the rasterizer does with a splat's sprite (quad = false: a point of size 2 cover at the
// centre, clamped to [1, maxPointSize]) or quad ([c - cover, c + cover]^2, two triangles): the
// vertex stage's clip coordinate and the viewport transform back, snapped to
// 2^-subpixelBits pixel with ties away from zero, the top-left rule.
PixelBox coveredPixels(const f32::SplatSetup& setup, bool quad, const f32::SplatFrame& frame, int subpixelBits,
                       float maxPointSize);

// The splats of one frame, in draw order, as the raster backend uploads them.
struct TileInputs {
  const Scene* scene = nullptr;
  const std::vector<DrawOrderEntry>* entries = nullptr;  // the draw order
  View view{};                                            // the frame's (gpuSplat's positions are relative to its eye)
  glm::vec3 kColour{0.0f};                                // --show-k: the colour of the splats at k (opaque)
  gpu::FrameParams params{};
  bool ellipsoids = false;
  std::uint32_t aa = 0, mapping = 0;
  int subpixelBits = 8;
  float maxPointSize = 255.0f;
};

// The image, its bins and the tile pass's workgroups. binWidth x binHeight, powers of two, is the
// bin's 8, 16, 32 or 64 pixels; tiles are whole numbers of bins.
struct BinLayout {
  std::uint32_t width = 0, height = 0;
  std::uint32_t binWidth = PSPLAT_BIN_WIDTH, binHeight = PSPLAT_BIN_HEIGHT;
  std::uint32_t tileWidth = 8, tileHeight = 8;
  std::uint32_t binsX() const { return (width + binWidth - 1) / binWidth; }
  std::uint32_t binsY() const { return (height + binHeight - 1) / binHeight; }
  std::uint32_t binPixels() const { return binWidth * binHeight; }
  // 32-bit words per list entry (compute_shared.h): one in bins of PSPLAT_BIN_PIXELS, two in larger ones.
  std::uint32_t listWords() const { return binPixels() > PSPLAT_BIN_PIXELS ? 2u : 1u; }
};

// Writes entry `at` of the bin lists (compute_shared.h's encoding, `words` = BinLayout::listWords()):
// the record's `slot` and `rect`, the bin's pixels the splat covers: first column | last column
// << log2 binWidth | first row << 2 log2 binWidth | last row << (2 log2 binWidth + log2 binHeight).
inline void writeListEntry(std::uint32_t* list, std::size_t at, std::uint32_t slot, std::uint32_t rect,
                           std::uint32_t words) {
  if (words == 1) {
    list[at] = slot | (rect << PSPLAT_LIST_SLOT_BITS);
  } else {
    list[2 * at] = slot;
    list[2 * at + 1] = rect;
  }
}

// Where the results go (the upload buffers, say), each asked for once its size is known.
struct TileStorage {
  std::function<gpu::TileSplat*(std::size_t records)> records;
  std::function<glm::vec4*(std::size_t texels)> shapes;  // ellipsoids' shape texels (compute_shared.h); asked for ellipsoids only
  std::function<std::uint32_t*(std::size_t words)> list;  // entries x BinLayout::listWords() words
};

struct TileBins {
  BinLayout layout;
  std::vector<std::uint32_t> ranges;   // per bin (row-major): first list entry, count
  std::size_t entries = 0;             // list length
  // Records: one per splat that covers a pixel, ordered by the screen tile of its first covered
  // pixel, and by draw order within a tile, so that the splats one workgroup reads lie together
  // in memory. (In draw order they are scattered over the whole record array, and the tile
  // pass measured 3x slower, waiting for memory.)
  std::uint32_t records = 0;
  std::uint64_t pixelEvaluations = 0;  // sum over bins of list length x the bin's pixels in the image
  std::uint32_t longestList = 0;
  double setupMs = 0.0, binMs = 0.0;   // wall time of the set-up and of counting, placing and writing
};

// Working storage kept between frames: it grows and never shrinks.
class TileBinner {
 public:
  // Set up, bin and write every splat of `in` on `threads` threads (0: all cores). Throws
  // Error when a frame has more records than a list entry can name (PSPLAT_LIST_SLOT_BITS).
  void run(const TileInputs& in, const BinLayout& layout, const TileStorage& storage, TileBins& bins,
           unsigned threads = 0);

 private:
  std::vector<PixelBox> covered_;
  std::vector<gpu::TileSplat> records_;  // in draw order
  std::vector<glm::vec4> shapes_;  // in draw order, each splat's shape texels
  std::vector<std::uint32_t> tileCounts_, binCounts_;  // per chunk, then each chunk's next place
  std::vector<std::uint32_t> tileOfColumn_, tileOfRow_;
};

}  // namespace psplat

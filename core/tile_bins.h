// The compute backend's CPU side (no Vulkan): the draw order, each drawn splat's float32 set-up,
// exactly as the raster backend's vertex stage computes it (core/splat_math.glsl), the pixels
// the raster backend's point sprite or quad covers (lavapipe's rules, core/raster_rules.h,
// which the hardware model's vertex stage calls too), and the bins: per bin of 8 to 64 pixels
// (a rectangle, one subgroup of the tile pass), the splats that cover any of them, in draw order.
//
// Every pass streams through memory in order, on every core; none gathers the scene in depth
// order (a random walk over all of it, which grew 57x from 1 M to 16 M splats here):
//  1. In input order, in one chunk per thread: classify each splat as prepareDrawOrder does,
//     set it up, find its pixels and count it in the screen tile of its first pixel and in
//     every bin it covers.
//     Each splat with pixels gets a 20-byte sort entry (depth key, index, covered pixels).
//  2. Prefix sums over (tile, chunk) give each chunk its records' places; again in input order,
//     each chunk writes each record straight to its place, by tile: spheres set up once more
//     (arithmetic is cheaper than storing 32 bytes a splat), ellipsoids copy what step 1 kept.
//  3. The entries are radix sorted back to front (core/radix_sort.h); `under` walks them
//     backwards, --show-k moves the splats at k last, xray puts the points first.
//  4. In draw order: each thread writes the list entries of its own band of bin rows, from the
//     start of each bin's range (step 1 counted every bin).
// Every list keeps the draw order, and the result does not depend on the number of threads.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "core/compute_shared.h"
#include "core/draw_order.h"
#include "core/primitive.h"
#include "core/scratch_array.h"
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

// The splats of one frame and how they are drawn (core/draw_order.h's inputs).
struct TileInputs {
  const Scene* scene = nullptr;
  const PrimitiveFrame* frame = nullptr;  // makePrimitiveFrame's: the view, k, the footprint settings
  Composite composite = Composite::Over;
  bool showK = false;
  glm::vec3 kColour{0.0f};                // --show-k: the colour of the splats at k (opaque)
  gpu::FrameParams params{};
  bool ellipsoids = false;
  std::uint32_t aa = 0, mapping = 0;
  int subpixelBits = 8;
  float maxPointSize = 255.0f;
  bool layers = false;  // also each record's TileLayer (TileStorage::layers)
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

// Where the results go (the upload buffers, say), each asked for once its size is known: after
// counting, with the TileBins' records, entries, ranges, longestList and drawn filled in, and
// records first, so that a caller can refuse a frame too large there (the list slots of
// PSPLAT_LIST_SLOT_BITS, 2^32 entries, its memory) before anything is allocated or written; it
// refuses by throwing, and run() writes nothing more.
struct TileStorage {
  std::function<gpu::TileSplat*(std::size_t records)> records;
  std::function<glm::vec4*(std::size_t texels)> shapes;  // ellipsoids' shape texels (compute_shared.h); asked for ellipsoids only
  std::function<std::uint32_t*(std::size_t words)> list;  // entries x BinLayout::listWords() words
  std::function<gpu::TileLayer*(std::size_t records)> layers;  // one a record; asked for with TileInputs::layers only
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
  std::size_t drawn = 0, pointPath = 0, quadPath = 0;  // visible splats, by draw path
  // Wall time of the set-up (steps 1 and 2), the sort (3) and the bins (4).
  double setupMs = 0.0, orderMs = 0.0, binMs = 0.0;
};

// One drawn splat as the sort carries it: 20 bytes.
struct BinEntry {
  std::uint32_t keyLow, keyHigh;  // backToFrontKey of its depth
  std::uint32_t slot;             // its record, and above PSPLAT_LIST_SLOT_BITS kBinEntry* flags
  std::uint16_t x0, y0, x1, y1;   // the pixels it covers (PixelBox)
};

// Working storage kept between frames: it grows and never shrinks.
class TileBinner {
 public:
  // Order, set up, bin and write every splat of `in` on `threads` threads (0: all cores). What
  // the lists can name is the storage's to check (TileStorage): ComputeSplatRenderer refuses
  // there. Throws Error for an image side over 65,535 pixels or a scene of 2^30 splats or more,
  // before asking `storage` for anything.
  void run(const TileInputs& in, const BinLayout& layout, const TileStorage& storage, TileBins& bins,
           unsigned threads = 0);

 private:
  ScratchArray<BinEntry> entries_, scratch_;  // input order, then draw order; the sort's other half
  ScratchArray<gpu::TileSplat> keptRecords_;   // ellipsoids: step 1's set-up, for step 2
  ScratchArray<glm::vec4> keptShapes_;
  std::vector<std::uint32_t> tileCounts_, binCounts_;  // per chunk, then each chunk's next place
  std::vector<std::uint32_t> chunkEntries_;  // per chunk of step 1: its splats with pixels
  std::vector<std::uint32_t> tileOfColumn_, tileOfRow_;
};

}  // namespace psplat

// The compute backend's CPU side gives the same records, shapes and bin lists whatever the
// number of threads it runs on (core/tile_bins.h), so that an image does not depend on the
// runner's core count (docs/rendering.md#determinism): each thread takes a chunk of the splats
// (of the input, then of the draw order) and the prefix sums place every chunk's output where
// one thread would have put it; the radix sort's result is the stable sort's.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "core/footprint.h"
#include "core/primitive.h"
#include "core/tile_bins.h"
#include "tests/common/random_scenes.h"

namespace psplat {
namespace {

// What one TileBinner::run wrote.
struct Binned {
  std::vector<gpu::TileSplat> records;
  std::vector<glm::vec4> shapes;
  std::vector<std::uint32_t> list;
  TileBins bins;
};

Binned bin(const Scene& scene, const PrimitiveFrame& frame, FootprintMode mapping, Composite composite, bool showK,
           unsigned threads) {
  TileInputs in;
  in.scene = &scene;
  in.frame = &frame;
  in.composite = composite;
  in.showK = showK;
  in.params = frameParams(frame, kDefaultLutEntries);
  in.ellipsoids = frame.ellipsoids;
  in.aa = std::uint32_t(AAMode::Swan);
  in.mapping = std::uint32_t(mapping);
  BinLayout layout;
  layout.width = scene.image.width;
  layout.height = scene.image.height;
  Binned out;
  TileStorage storage;
  storage.records = [&](std::size_t n) { out.records.resize(n); return out.records.data(); };
  storage.shapes = [&](std::size_t n) { out.shapes.resize(n); return out.shapes.data(); };
  storage.list = [&](std::size_t n) { out.list.resize(n); return out.list.data(); };
  TileBinner binner;
  binner.run(in, layout, storage, out.bins, threads);
  return out;
}

template <class T>
bool sameBytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

// 160,000 splats: the binner gives a thread at least 20,000, so all 8 threads take part.
TEST(TileBinnerThreads, WritesTheSameBytesOnOneThreeAndEightThreads) {
  for (const bool ellipsoids : {false, true}) {
    Scene scene = psplat::test::randomSplats({.seed = 11, .count = 160000, .ellipsoids = ellipsoids});
    scene.image = {256, 192};
    // Spheres in the plane mapping, ellipsoids in the exact one (four shape texels each).
    const FootprintMode mapping = ellipsoids ? FootprintMode::Exact : FootprintMode::Plane;
    const PrimitiveFrame frame =
        makePrimitiveFrame(scene, {AAMode::Swan, mapping, KernelType::Gaussian, 1.0, false}, nullptr);
    // Every draw order: sorted back to front (under walks it backwards), additive, the line at k.
    for (const auto& [composite, showK] : {std::pair{Composite::Over, false}, std::pair{Composite::Under, true},
                                           std::pair{Composite::Xray, true}}) {
      const Binned one = bin(scene, frame, mapping, composite, showK, 1);
      ASSERT_GT(one.records.size(), 80000u);
      ASSERT_GT(one.list.size(), one.records.size());
      for (const unsigned threads : {3u, 8u}) {
        const Binned many = bin(scene, frame, mapping, composite, showK, threads);
        const std::string what = std::string(ellipsoids ? "ellipsoids" : "spheres") + ", composite " +
                                 std::to_string(int(composite)) + ", " + std::to_string(threads) + " threads";
        EXPECT_TRUE(sameBytes(one.records, many.records)) << what;
        EXPECT_TRUE(sameBytes(one.shapes, many.shapes)) << what;
        EXPECT_TRUE(sameBytes(one.list, many.list)) << what;
        EXPECT_EQ(one.bins.ranges, many.bins.ranges) << what;
        EXPECT_EQ(one.bins.records, many.bins.records) << what;
        EXPECT_EQ(one.bins.longestList, many.bins.longestList) << what;
      }
    }
  }
}

}  // namespace
}  // namespace psplat

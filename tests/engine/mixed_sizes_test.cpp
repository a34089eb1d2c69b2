// A scan with two populations of splat radii, 0.1 and 1.0: which splats the per-splat k
// (k_i = f s_i, s_i = spacing r_i / kernel.radius: core/splat_math.glsl) widens and attenuates
// beyond their own k, against the one k per scene of before (k = f spacing, the spacing half the
// median radius). docs/loaders.md quotes what this prints. It writes the two PLY files it
// measures to build/tests/engine/ so that `psplat render` can draw them.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "engine_fixture.h"
#include "scenes/scene_loader.h"

using namespace psplat;
using namespace psplat::test;

namespace {

// A sheet rising toward the back, y = 0.3 z, x in [-20, 20), z in [0, 80), sampled every 0.5;
// every `bigEvery`-th point has radius 1.0, the rest 0.1. Binary little-endian x y z radius.
std::string writeSheet(const std::string& name, int bigEvery, bool bigIsMajority) {
  std::vector<float> body;
  std::size_t count = 0;
  for (int iz = 0; iz < 160; ++iz)
    for (int ix = 0; ix < 80; ++ix) {
      const float x = -20.0f + 0.5f * float(ix), z = 0.5f * float(iz);
      const bool every = (ix + iz * 80) % bigEvery == 0;
      const float radius = (every != bigIsMajority) ? 1.0f : 0.1f;
      body.insert(body.end(), {x, 0.3f * z, z, radius});
      ++count;
    }
  const std::string header = "ply\nformat binary_little_endian 1.0\ncomment psplat tests/engine/mixed_sizes_test.cpp\n"
                             "element vertex " + std::to_string(count) +
                             "\nproperty float x\nproperty float y\nproperty float z\nproperty float radius\nend_header\n";
  const std::filesystem::path dir = std::filesystem::path(PSPLAT_BINARY_DIR) / "tests" / "engine";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream out(path, std::ios::binary);
  out << header;
  out.write(reinterpret_cast<const char*>(body.data()), std::streamsize(body.size() * sizeof(float)));
  return path;
}

struct Population {
  std::size_t count = 0;
  std::size_t beyondOwnK = 0;    // depth > k_i: widened and attenuated now
  std::size_t beyondSceneK = 0;  // depth > k: what one k per scene widened
  double k = 0.0;                // this population's k_i
};

}  // namespace

class MixedSizes : public RenderTest {
 protected:
  void measure(const std::string& name, int bigEvery, bool bigIsMajority) {
    const std::string path = writeSheet(name, bigEvery, bigIsMajority);
    const Scene scene = loadScene(path);
    ASSERT_EQ(scene.splats.size(), 12800u);
    ASSERT_TRUE(scene.warnings.empty()) << scene.warnings[0];
    // Half the median radius.
    EXPECT_NEAR(scene.spacing, bigIsMajority ? 0.5 : 0.05, 1e-8);
    const PrimitiveFrame frame = makePrimitiveFrame(scene, {AAMode::Swan, FootprintMode::Plane, KernelType::Gaussian});
    Population pops[2];  // 0: radius 0.1, 1: radius 1.0
    for (std::size_t i = 0; i < scene.splats.size(); ++i) {
      const ProjectedSplat p = projectSplat(frame, scene, i);
      const double r = scene.splats[i].radius;
      Population& pop = pops[r > 0.5 ? 1 : 0];
      ++pop.count;
      // k_i = f s_i with s_i = spacing r_i / kernel.radius, here r_i / 2.
      const double expectedK = frame.view.focalPx * scene.spacing * r / scene.kernel.radius;
      EXPECT_NEAR(p.k, expectedK, 1e-9 * expectedK);
      EXPECT_NEAR(expectedK, frame.view.focalPx * r / 2.0, 1e-5 * expectedK);
      pop.k = p.k;
      if (p.depth > p.k) {
        ++pop.beyondOwnK;
        EXPECT_LT(p.alphaScale, 1.0);  // Eq. 12: attenuated by (k_i / d)^2
        EXPECT_NEAR(p.radiusPx, r * frame.view.focalPx / p.k, 1e-9);  // Eq. 4: held at its size at k_i, 2 px
      } else {
        EXPECT_EQ(p.alphaScale, 1.0);
        EXPECT_NEAR(p.radiusPx, r * frame.view.focalPx / p.depth, 1e-9);
      }
      if (p.depth > frame.k) ++pop.beyondSceneK;
    }
    // Each population's energy (alpha summed over the image, additive compositing, float
    // target) and coverage (pixels with alpha above 1e-6) with and without anti-aliasing.
    double energy[2][2] = {}, covered[2][2] = {};
    for (int population = 0; population < 2; ++population) {
      Scene only = scene;
      only.splats.clear();
      for (const Splat& s : scene.splats)
        if ((s.radius > 0.5f) == (population == 1)) only.splats.push_back(s);
      for (int swan = 0; swan < 2; ++swan) {
        RenderOptions options;
        options.aa = swan ? AAMode::Swan : AAMode::None;
        options.composite = Composite::Xray;
        options.format = TargetFormat::Rgba32f;
        const RenderResult result = render(only, options);
        energy[population][swan] = channelSum(result.image, 3);
        for (std::size_t p = 3; p < result.image.rgba.size(); p += 4) covered[population][swan] += result.image.rgba[p] > 1e-6f;
      }
    }
    std::printf("%s: spacing %.3g, scene k %.4g (f = %.4g px)\n", name.c_str(), scene.spacing, frame.k, frame.view.focalPx);
    for (int population = 0; population < 2; ++population) {
      const Population& pop = pops[population];
      std::printf("  radius %.1f: %zu splats, own k %.4g, beyond own k %zu, beyond the scene k %zu; energy none %.1f swan %.1f, "
                  "pixels covered none %.0f swan %.0f\n",
                  population ? 1.0 : 0.1, pop.count, pop.k, pop.beyondOwnK, pop.beyondSceneK, energy[population][0],
                  energy[population][1], covered[population][0], covered[population][1]);
    }
    results_[name] = {pops[0], pops[1]};
  }
  std::map<std::string, std::pair<Population, Population>> results_;
};

TEST_F(MixedSizes, EachSplatIsWidenedBeyondItsOwnK) {
  // Three of four small: the median is 0.1, so the scene's k is the small splats' own.
  measure("mixed_sizes_small_majority.ply", 4, false);
  // Three of four large: the median is 1.0, the scene's k the large splats' own.
  measure("mixed_sizes_large_majority.ply", 4, true);
  const auto& [smallMajoritySmall, smallMajorityLarge] = results_["mixed_sizes_small_majority.ply"];
  const auto& [largeMajoritySmall, largeMajorityLarge] = results_["mixed_sizes_large_majority.ply"];
  // The sheet's depths run from about 57 to 137: every small splat lies beyond its k (11.1), the
  // large ones only beyond 111.
  EXPECT_EQ(smallMajoritySmall.beyondOwnK, smallMajoritySmall.count);
  EXPECT_EQ(largeMajoritySmall.beyondOwnK, largeMajoritySmall.count);
  EXPECT_GT(smallMajorityLarge.beyondOwnK, 0u);
  EXPECT_LT(smallMajorityLarge.beyondOwnK, smallMajorityLarge.count);
  // Where the scene's k is the small splats' k, one k widened every large splat too; where it
  // is the large splats', one k left the small ones before it unwidened.
  EXPECT_EQ(smallMajorityLarge.beyondSceneK, smallMajorityLarge.count);
  EXPECT_LT(largeMajoritySmall.beyondSceneK, largeMajoritySmall.count);
  EXPECT_EQ(largeMajorityLarge.beyondSceneK, largeMajorityLarge.beyondOwnK);
}

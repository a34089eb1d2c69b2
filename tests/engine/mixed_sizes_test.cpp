// A scan with two populations of splat radii, 0.1 and 1.0: which splats the per-splat k
// (k_i = f s_i, s_i = spacing r_i / kernel.radius: core/splat_math.glsl) widens and attenuates
// beyond their own k, against the one k per scene of before (k = f spacing, the spacing half the
// median radius); that widening keeps each population's energy, alpha F R^2 summed (Eq. 12),
// and that it covers the pixels the small splats, aliasing, missed. docs/loaders.md quotes what
// this prints. It writes the two PLY files it measures into the test's own folder, removed
// afterwards, or, when PSPLAT_MIXED_SIZES_DIR names a folder, there, for `psplat render` to draw.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "engine_fixture.h"
#include "scenes/scene_loader.h"
#include "tests/common/temp_folder.h"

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
  const char* keep = std::getenv("PSPLAT_MIXED_SIZES_DIR");
  std::string path = tempPath(name);
  if (keep && *keep) {
    std::filesystem::create_directories(keep);
    path = (std::filesystem::path(keep) / name).string();
  }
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
  double analyticEnergy = 0.0;   // alpha F R^2 summed, R = r f / d each splat's unwidened radius
  double energy[2] = {};         // alpha summed over the image, --aa none and swan
  double covered[2] = {};        // pixels with alpha above 1e-6, --aa none and swan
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
      const double unwidenedPx = r * frame.view.focalPx / p.depth;
      pop.analyticEnergy += scene.splats[i].alpha * footprintEnergy(scene.kernel.type) * unwidenedPx * unwidenedPx;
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
        pops[population].energy[swan] = channelSum(result.image, 3);
        for (std::size_t p = 3; p < result.image.rgba.size(); p += 4)
          pops[population].covered[swan] += result.image.rgba[p] > 1e-6f;
      }
    }
    std::printf("%s: spacing %.3g, scene k %.4g (f = %.4g px)\n", name.c_str(), scene.spacing, frame.k, frame.view.focalPx);
    for (int population = 0; population < 2; ++population) {
      const Population& pop = pops[population];
      std::printf(
          "  radius %.1f: %zu splats, own k %.4g, beyond own k %zu, beyond the scene k %zu; energy none %.1f swan %.1f "
          "(Eq. 12: %.1f), pixels covered none %.0f swan %.0f\n",
          population ? 1.0 : 0.1, pop.count, pop.k, pop.beyondOwnK, pop.beyondSceneK, pop.energy[0], pop.energy[1],
          pop.analyticEnergy, pop.covered[0], pop.covered[1]);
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

  // Eq. 12: widened to its size at k_i and attenuated by (k_i / d)^2, every splat keeps the
  // alpha F R^2 of its unwidened footprint; with swan every footprint is at least 2 px in
  // radius, which point sampling measures well, so each population's summed alpha is the sum of
  // those within 2%. So is --aa none's for the large splats, never under 2 px themselves; the
  // small ones' is not (0.2 to 0.4 px, they hit whichever pixel centres they happen to cover).
  const std::pair<const char*, const Population*> populations[] = {{"small majority, radius 0.1", &smallMajoritySmall},
                                                                   {"small majority, radius 1.0", &smallMajorityLarge},
                                                                   {"large majority, radius 0.1", &largeMajoritySmall},
                                                                   {"large majority, radius 1.0", &largeMajorityLarge}};
  for (const auto& [what, pop] : populations) {
    ASSERT_GT(pop->analyticEnergy, 100.0) << what;
    EXPECT_NEAR(pop->energy[1] / pop->analyticEnergy, 1.0, 0.02) << what << ", swan";
  }
  for (const Population* large : {&smallMajorityLarge, &largeMajorityLarge})
    EXPECT_NEAR(large->energy[0] / large->analyticEnergy, 1.0, 0.02) << "radius 1.0, none";
  // Coverage: a small splat unwidened reaches pi R^2 < 0.5 pixel centres on average, held at
  // 2 px about 12; overlaps in the sheet keep the union's gain smaller (4.2 and 9.0 times
  // here), but it is more than threefold. The large splats cover what they covered within 1%:
  // only those beyond their own k are widened, from 1.6 to 2 px, to 2 px.
  for (const Population* small : {&smallMajoritySmall, &largeMajoritySmall})
    EXPECT_GT(small->covered[1], 3.0 * small->covered[0]) << "radius 0.1";
  for (const Population* large : {&smallMajorityLarge, &largeMajorityLarge})
    EXPECT_NEAR(large->covered[1] / large->covered[0], 1.0, 0.01) << "radius 1.0";
}

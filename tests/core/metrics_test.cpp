// core/metrics.h: each measure on inputs whose answer is known.
#include <gtest/gtest.h>

#include <cmath>

#include "core/metrics.h"

namespace psplat::metrics {
namespace {

TEST(Metrics, CompareImagesGivesRmseMaxPsnrAndEnergy) {
  const std::vector<double> reference{0.5, 0.5, 0.5, 0.5, 0.0, 0.0, 0.0, 0.5};
  const std::vector<double> image{0.5, 0.6, 0.5, 0.5, 0.0, 0.0, 0.0, 0.7};  // +0.1 G, +0.2 A
  const ImageErrors e = compareImages(image, reference);
  EXPECT_NEAR(e.maxAbs, 0.2, 1e-15);
  EXPECT_NEAR(e.rmse, std::sqrt((0.01 + 0.04) / 8.0), 1e-15);
  EXPECT_NEAR(e.psnrDb, -20.0 * std::log10(e.rmse), 1e-12);
  EXPECT_NEAR(e.energyError, 0.2, 1e-12);  // summed alpha 1.2 against 1.0
  EXPECT_TRUE(std::isinf(compareImages(reference, reference).psnrDb));
  std::vector<double> nan = reference;
  nan[0] = NAN;
  EXPECT_TRUE(std::isinf(compareImages(nan, reference).maxAbs));
}

TEST(Metrics, PowerAboveSplitsASingleFrequencyOnTheRightSide) {
  // A pure cosine of 0.375 cycles/pixel along x: all of its AC power lies above 0.25, none
  // above 0.45 (the Hann window spreads it by a few bins of 1/32).
  const int w = 32;
  std::vector<double> image(std::size_t(w) * w * 4, 0.0);
  for (int y = 0; y < w; ++y)
    for (int x = 0; x < w; ++x) image[(std::size_t(y) * w + x) * 4 + 1] = 0.5 + 0.5 * std::cos(2 * M_PI * 0.375 * x);
  EXPECT_GT(powerAbove(image, w, {0, 0, w, w}, 1, 0.25), 0.99);
  EXPECT_LT(powerAbove(image, w, {0, 0, w, w}, 1, 0.45), 0.01);
}

TEST(Metrics, TemporalVariationIsTheMeanChangePerFrame) {
  // Two rows, three frames; row 0 steps by 0.3 in red, row 1 is still.
  const std::vector<double> strip{0.0, 0, 0, 1, 0.3, 0, 0, 1, 0.6, 0, 0, 1,
                                  0.5, 0.5, 0.5, 1, 0.5, 0.5, 0.5, 1, 0.5, 0.5, 0.5, 1};
  EXPECT_NEAR(temporalVariation(strip, 3, 2), (0.3 + 0.3) / (2.0 * 2.0 * 3.0), 1e-15);
}

}  // namespace
}  // namespace psplat::metrics

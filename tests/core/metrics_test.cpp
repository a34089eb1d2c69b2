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

TEST(Metrics, CompareChannelsGivesEachChannelAndTheBoxBeyondTheTolerance) {
  // 3x2 pixels of two channels; the image differs at (1,0) by 0.3 in channel 1 and at (2,1) by
  // 0.05 in channel 0.
  const std::vector<double> reference(12, 0.5);
  std::vector<double> image = reference;
  image[(0 * 3 + 1) * 2 + 1] += 0.3;
  image[(1 * 3 + 2) * 2 + 0] -= 0.05;
  const ImageDifference d = compareChannels(image, reference, 3, 2, 2, 0.1);
  ASSERT_EQ(d.channels.size(), 2u);
  EXPECT_NEAR(d.channels[0].maxAbs, 0.05, 1e-15);
  EXPECT_NEAR(d.channels[0].meanAbs, 0.05 / 6, 1e-15);
  EXPECT_NEAR(d.channels[0].rmse, std::sqrt(0.05 * 0.05 / 6), 1e-15);
  EXPECT_NEAR(d.channels[1].maxAbs, 0.3, 1e-15);
  EXPECT_NEAR(d.channels[1].psnrDb, -20.0 * std::log10(std::sqrt(0.09 / 6)), 1e-9);
  EXPECT_NEAR(d.all.rmse, std::sqrt((0.09 + 0.0025) / 12), 1e-15);
  // Only the 0.3 is beyond 0.1: one pixel, box x 1..2, y 0..1 (half-open).
  EXPECT_EQ(d.pixelsBeyond, 1u);
  EXPECT_EQ(d.beyondBox.x0, 1);
  EXPECT_EQ(d.beyondBox.y0, 0);
  EXPECT_EQ(d.beyondBox.x1, 2);
  EXPECT_EQ(d.beyondBox.y1, 1);
  // At 0.01 both pixels are beyond, and the box spans them; at 0.31 none is.
  const ImageDifference tight = compareChannels(image, reference, 3, 2, 2, 0.01);
  EXPECT_EQ(tight.pixelsBeyond, 2u);
  EXPECT_EQ(tight.beyondBox.x1, 3);
  EXPECT_EQ(tight.beyondBox.y1, 2);
  EXPECT_EQ(compareChannels(image, reference, 3, 2, 2, 0.31).pixelsBeyond, 0u);
  // A NaN is beyond any tolerance.
  image[0] = NAN;
  EXPECT_EQ(compareChannels(image, reference, 3, 2, 2, 1e300).pixelsBeyond, 1u);
}

TEST(Metrics, CompareImagesIsCompareChannelsOverFourChannels) {
  std::vector<double> reference(64 * 4), image(64 * 4);
  for (std::size_t i = 0; i < reference.size(); ++i) reference[i] = std::fmod(i * 0.37, 1.0), image[i] = std::fmod(i * 0.41, 1.0);
  const ImageErrors a = compareImages(image, reference);
  const ImageErrors b = compareChannels(image, reference, 8, 8, 4, 0.0).all;
  EXPECT_EQ(a.rmse, b.rmse);
  EXPECT_EQ(a.maxAbs, b.maxAbs);
  EXPECT_EQ(a.energyError, b.energyError);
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

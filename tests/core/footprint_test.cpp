// Footprints: line integrals of the 3D kernels, their exact normalisation, and the lookup table
// the fragment stage samples.
#include <gtest/gtest.h>

#include <cmath>

#include "core/footprint.h"
#include "model/error.h"

namespace psplat {
namespace {

class FootprintTest : public ::testing::TestWithParam<KernelType> {};

TEST_P(FootprintTest, IsOneAtTheCentreAndZeroAtTheEdge) {
  EXPECT_DOUBLE_EQ(footprintValue(GetParam(), 0.0), 1.0);
  EXPECT_EQ(footprintValue(GetParam(), 1.0), 0.0);
  EXPECT_EQ(footprintValue(GetParam(), 1.5), 0.0);
}

TEST_P(FootprintTest, DecreasesMonotonically) {
  double previous = 1.0;
  for (int i = 1; i <= 1000; ++i) {
    const double v = footprintValue(GetParam(), i / 1000.0);
    EXPECT_LE(v, previous) << "u = " << i / 1000.0;
    previous = v;
  }
}

TEST_P(FootprintTest, EnergyEqualsTheKernelsIntegralOverSpace) {
  // Fubini: the plane integral of the line integral is the volume integral. Closed form
  // against 3D quadrature, two independent routes.
  EXPECT_NEAR(footprintEnergy(GetParam()) / kernelVolumeIntegral(GetParam()), 1.0, 1e-12);
}

TEST_P(FootprintTest, LookupTableIntegralEqualsTheKernelsIntegral) {
  // What the GPU draws is the table's linear interpolant: at the default size its energy is
  // the kernel's within 1e-6.
  const auto table = footprintTable(GetParam(), kDefaultLutEntries);
  EXPECT_NEAR(tableEnergy(table) / kernelVolumeIntegral(GetParam()), 1.0, 1e-6);
}

TEST_P(FootprintTest, TableInterpolatesTheFootprint) {
  const auto table = footprintTable(GetParam(), kDefaultLutEntries);
  for (double u : {0.0, 0.1234, 0.5, 0.77777, 0.99}) {
    EXPECT_NEAR(sampleTable(table, u), footprintValue(GetParam(), u), 2e-4) << "u = " << u;
  }
}

INSTANTIATE_TEST_SUITE_P(Kernels, FootprintTest,
                         ::testing::Values(KernelType::Gaussian, KernelType::Cubic),
                         [](const auto& info) { return std::string(toString(info.param)); });

TEST(GaussianFootprint, MatchesNumericalLineIntegral) {
  // The closed form erf expression against a direct midpoint sum of the 3D kernel.
  for (double u : {0.0, 0.3, 0.6, 0.9}) {
    const int n = 200000;
    const double half = std::sqrt(1.0 - u * u);
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
      const double t = -half + (i + 0.5) * 2.0 * half / n;
      sum += kernelValue(KernelType::Gaussian, std::sqrt(u * u + t * t));
    }
    EXPECT_NEAR(sum * 2.0 * half / n, footprintValue(KernelType::Gaussian, u), 1e-8) << "u = " << u;
  }
}

TEST(GaussianFootprint, EnergyIsTheTruncatedGaussiansArea) {
  // Untruncated, a Gaussian footprint with peak 1 has area 2 pi sigma^2. A 3D Gaussian keeps
  // 97.1% of its mass inside 3 sigma and the peak normalisation loses 0.3%: 2.7% less in all.
  const double s = kGaussianSigma;
  EXPECT_NEAR(footprintEnergy(KernelType::Gaussian) / (2.0 * M_PI * s * s), 0.9733, 0.0005);
}

TEST(FootprintTable, RefusesTooFewEntries) { EXPECT_THROW(footprintTable(KernelType::Cubic, 1), Error); }

TEST(Footprint, AxisVariancesAreTheKernelsSecondMoments) {
  // The EWA and Mip filters add their variance to these (docs/kernels.md). The cubic B-spline
  // B3(2u) has (1/3) E[u^2] = 3/40 exactly; the Gaussian truncated at 3 sigma a little under 1/9.
  EXPECT_NEAR(kernelAxisVariance(KernelType::Cubic), 3.0 / 40.0, 1e-9);
  EXPECT_NEAR(kernelAxisVariance(KernelType::Gaussian), 0.10198, 1e-5);
  EXPECT_LT(kernelAxisVariance(KernelType::Gaussian), 1.0 / 9.0);
}

}  // namespace
}  // namespace psplat

#include "core/footprint.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/splat_math.h"
#include "model/error.h"

namespace psplat {
namespace {

// 64-point Gauss-Legendre nodes and weights on [-1, 1], computed once by Newton iteration.
struct GaussLegendre {
  static constexpr int kOrder = 64;
  std::array<double, kOrder> nodes{}, weights{};
  GaussLegendre() {
    for (int i = 0; i < kOrder; ++i) {
      double x = std::cos(M_PI * (i + 0.75) / (kOrder + 0.5));
      double dp = 0.0;
      for (int iter = 0; iter < 100; ++iter) {
        double p0 = 1.0, p1 = x;
        for (int n = 2; n <= kOrder; ++n) {
          const double p2 = ((2.0 * n - 1.0) * x * p1 - (n - 1.0) * p0) / n;
          p0 = p1;
          p1 = p2;
        }
        dp = kOrder * (x * p1 - p0) / (x * x - 1.0);
        const double dx = p1 / dp;
        x -= dx;
        if (std::abs(dx) < 1e-16) break;
      }
      nodes[i] = x;
      weights[i] = 2.0 / ((1.0 - x * x) * dp * dp);
    }
  }
  template <class F>
  double integrate(F&& f, double a, double b) const {
    const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
    double sum = 0.0;
    for (int i = 0; i < kOrder; ++i) sum += weights[i] * f(mid + half * nodes[i]);
    return sum * half;
  }
};
const GaussLegendre& gaussLegendre() {
  static const GaussLegendre rule;
  return rule;
}

// Unnormalised radial profiles g(u), u in units of the support radius.
double gaussianProfile(double u) { return std::exp(-u * u / (2.0 * kGaussianSigma * kGaussianSigma)); }

// Cubic kernel: the radially symmetric uniform cubic B-spline, support radius 1, i.e. B3(2u)
// with B3(x) = (4 - 6x^2 + 3|x|^3)/6 for |x| < 1 and (2 - |x|)^3/6 for 1 <= |x| < 2.
// docs/kernels.md says why this stands in for Crawfis and Max's optimised cubic.
double cubicProfile(double u) {
  const double x = 2.0 * u;
  if (x >= 2.0) return 0.0;
  if (x < 1.0) return (4.0 - 6.0 * x * x + 3.0 * x * x * x) / 6.0;
  const double y = 2.0 - x;
  return y * y * y / 6.0;
}

double profile(KernelType type, double u) {
  if (u >= 1.0) return 0.0;
  return type == KernelType::Gaussian ? gaussianProfile(u) : cubicProfile(u);
}

// Line integral of the unnormalised profile through distance u from the centre.
double rawFootprint(KernelType type, double u) {
  if (u >= 1.0) return 0.0;
  const double halfChord = std::sqrt(1.0 - u * u);
  if (type == KernelType::Gaussian) {
    // integral_{-T}^{T} exp(-(u^2+t^2)/(2 sigma^2)) dt = exp(-u^2/2s^2) sigma sqrt(2 pi) erf(T/(sigma sqrt 2))
    const double s = kGaussianSigma;
    return gaussianProfile(u) * s * std::sqrt(2.0 * M_PI) * std::erf(halfChord / (s * std::sqrt(2.0)));
  }
  // The cubic's pieces meet at rho = 1/2, where its second derivative jumps: integrate either
  // side of that point on its own (one rule across it is off by up to 1e-8).
  auto f = [&](double t) { return profile(type, std::sqrt(u * u + t * t)); };
  const double kink = u < 0.5 ? std::sqrt(0.25 - u * u) : 0.0;
  return 2.0 * (gaussLegendre().integrate(f, 0.0, kink) + gaussLegendre().integrate(f, kink, halfChord));
}

double normalisation(KernelType type) {
  static const double gaussian = rawFootprint(KernelType::Gaussian, 0.0);
  static const double cubic = rawFootprint(KernelType::Cubic, 0.0);
  return type == KernelType::Gaussian ? gaussian : cubic;
}

}  // namespace

double kernelValue(KernelType type, double u) { return profile(type, u) / normalisation(type); }

double footprintValue(KernelType type, double u) {
  if (u <= 0.0) return 1.0;
  return rawFootprint(type, u) / normalisation(type);
}

double footprintEnergy(KernelType type) {
  // integral over the unit ball of the profile, 4 pi integral_0^1 g(u) u^2 du, in closed form.
  double volume;
  if (type == KernelType::Gaussian) {
    const double s = kGaussianSigma, a = 1.0 / (s * std::sqrt(2.0));
    // integral_0^1 u^2 exp(-a^2 u^2) du = sqrt(pi) erf(a) / (4 a^3) - exp(-a^2) / (2 a^2)
    volume = 4.0 * M_PI *
             (std::sqrt(M_PI) * std::erf(a) / (4.0 * a * a * a) - std::exp(-a * a) / (2.0 * a * a));
  } else {
    // integral_0^1 B3(2u) u^2 du = (1/8) integral_0^2 B3(x) x^2 dx = (1/8)(19/180 + 11/180)
    volume = 4.0 * M_PI * (19.0 / 180.0 + 11.0 / 180.0) / 8.0;
  }
  return volume / normalisation(type);
}

double kernelVolumeIntegral(KernelType type) {
  // Split [0,1] into 16 panels so the quadrature resolves the Gaussian's curvature.
  double sum = 0.0;
  for (int panel = 0; panel < 16; ++panel)
    sum += gaussLegendre().integrate([&](double u) { return kernelValue(type, u) * u * u; },
                                     panel / 16.0, (panel + 1) / 16.0);
  return 4.0 * M_PI * sum;
}

double kernelAxisVariance(KernelType type) {
  auto compute = [](KernelType t) {
    double second = 0.0, fourth = 0.0;
    for (int panel = 0; panel < 16; ++panel) {
      second += gaussLegendre().integrate([&](double u) { return profile(t, u) * u * u; }, panel / 16.0, (panel + 1) / 16.0);
      fourth += gaussLegendre().integrate([&](double u) { return profile(t, u) * u * u * u * u; }, panel / 16.0,
                                          (panel + 1) / 16.0);
    }
    return fourth / (3.0 * second);
  };
  static const double gaussian = compute(KernelType::Gaussian);
  static const double cubic = compute(KernelType::Cubic);
  return type == KernelType::Gaussian ? gaussian : cubic;
}

std::vector<double> footprintTable(KernelType type, int entries) {
  if (entries < 2)
    throw Error("the footprint table needs at least 2 entries; " + std::to_string(entries) + " were asked for");
  std::vector<double> table(entries);
  for (int i = 0; i < entries; ++i) table[i] = footprintValue(type, double(i) / (entries - 1));
  table.back() = 0.0;
  return table;
}

double tableEnergy(const std::vector<double>& table) {
  // Over each segment [a, b] the interpolant is linear, f = fa + (fb - fa)(u - a)/h, and
  // integral_a^b u f(u) du = h (fa (2a + b) + fb (a + 2b)) / 6.
  const int n = int(table.size());
  const double h = 1.0 / (n - 1);
  double sum = 0.0;
  for (int i = 0; i + 1 < n; ++i) {
    const double a = i * h, b = (i + 1) * h;
    sum += h * (table[i] * (2.0 * a + b) + table[i + 1] * (a + 2.0 * b)) / 6.0;
  }
  return 2.0 * M_PI * sum;
}

double sampleTable(const std::vector<double>& table, double u) {
  if (u >= 1.0) return 0.0;
  const f64::TablePosition at = f64::tablePosition(std::max(u, 0.0), std::uint32_t(table.size()));
  return f64::interpolateTable(table[at.index], table[at.index + 1], at.fraction);
}

}  // namespace psplat

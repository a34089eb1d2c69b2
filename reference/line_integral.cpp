#include "reference/line_integral.h"

#include <cmath>

namespace psplat::ref {
namespace {

// Antiderivatives in t of x^k, x = sqrt(b^2 + t^2), for k = 0..3.
struct Powers {
  double b2;
  double at(int k, double t) const {
    const double x = std::sqrt(b2 + t * t);
    // b^2 ln(t + x) and b^4 ln(t + x): at t = 0 and b = 0 they are 0 * ln 0, whose limit is 0.
    const double logTerm = b2 > 0.0 ? std::log(t + x) : 0.0;
    switch (k) {
      case 0: return t;
      case 1: return 0.5 * (t * x + b2 * logTerm);
      case 2: return b2 * t + t * t * t / 3.0;
      default: return t * (2.0 * t * t + 5.0 * b2) * x / 8.0 + 3.0 * b2 * b2 * logTerm / 8.0;
    }
  }
  double between(int k, double t0, double t1) const { return at(k, t1) - at(k, t0); }
};

// Half the line integral of B3(x) (x = 2 rho, so the support is x < 2) along a line at x-distance
// beta: inner piece (4 - 6x^2 + 3x^3)/6 for x < 1, outer (8 - 12x + 6x^2 - x^3)/6 for 1 <= x < 2.
double cubicHalfIntegral(double beta) {
  if (beta >= 2.0) return 0.0;
  const Powers p{beta * beta};
  const double tOuter = std::sqrt(4.0 - beta * beta);
  const double tInner = beta < 1.0 ? std::sqrt(1.0 - beta * beta) : 0.0;
  double sum = 0.0;
  if (beta < 1.0) sum += (4.0 * p.between(0, 0.0, tInner) - 6.0 * p.between(2, 0.0, tInner) + 3.0 * p.between(3, 0.0, tInner)) / 6.0;
  sum += (8.0 * p.between(0, tInner, tOuter) - 12.0 * p.between(1, tInner, tOuter) + 6.0 * p.between(2, tInner, tOuter) -
          p.between(3, tInner, tOuter)) / 6.0;
  return sum;
}

}  // namespace

double normalisedLineIntegral(KernelType kernel, double u) {
  if (!(u < 1.0)) return 0.0;
  if (u < 0.0) u = -u;
  if (kernel == KernelType::Gaussian) {
    constexpr double sigma = 1.0 / 3.0;
    const double scale = 1.0 / (sigma * std::sqrt(2.0));
    static const double centre = std::erf(scale);
    return std::exp(-u * u / (2.0 * sigma * sigma)) * std::erf(std::sqrt(1.0 - u * u) * scale) / centre;
  }
  static const double centre = cubicHalfIntegral(0.0);
  return cubicHalfIntegral(2.0 * u) / centre;
}

}  // namespace psplat::ref

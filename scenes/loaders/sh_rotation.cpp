#include "scenes/loaders/sh_rotation.h"

#include <cmath>
#include <random>

#include "core/splat_math.h"
#include "model/view_colour.h"

namespace psplat {

namespace {

// Solve the k x k system a x = b (b k x k, columns solved together) by Gauss-Jordan with
// partial pivoting; a is symmetric positive definite here (normal equations).
void solve(std::vector<double>& a, std::vector<double>& b, int k) {
  for (int col = 0; col < k; ++col) {
    int pivot = col;
    for (int r = col + 1; r < k; ++r)
      if (std::abs(a[r * k + col]) > std::abs(a[pivot * k + col])) pivot = r;
    for (int c = 0; c < k; ++c) std::swap(a[col * k + c], a[pivot * k + c]), std::swap(b[col * k + c], b[pivot * k + c]);
    const double d = a[col * k + col];
    for (int c = 0; c < k; ++c) a[col * k + c] /= d, b[col * k + c] /= d;
    for (int r = 0; r < k; ++r) {
      if (r == col) continue;
      const double f = a[r * k + col];
      for (int c = 0; c < k; ++c) a[r * k + c] -= f * a[col * k + c], b[r * k + c] -= f * b[col * k + c];
    }
  }
}

}  // namespace

glm::dmat3 rotationPart(const glm::dmat3& linear) {
  glm::dmat3 r = linear;
  for (int i = 0; i < 30; ++i) r = 0.5 * (r + glm::transpose(glm::inverse(r)));  // Newton's polar iteration
  return r;
}

void rotateSh(std::vector<float>& coefficients, std::uint32_t degree, const glm::dmat3& rotation) {
  if (degree == 0) return;
  const std::size_t stride = shFloatsPerSplat(degree);
  std::mt19937 rng(1);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int l = 1; l <= int(degree); ++l) {
    const int k = 2 * l + 1, offset = l * l - 1, samples = 6 * k;
    // Normal equations of Y(R^T d_i) = M Y(d_i): (A^T A) M^T = A^T B.
    std::vector<double> ata(std::size_t(k * k), 0.0), atb(std::size_t(k * k), 0.0);
    for (int i = 0; i < samples; ++i) {
      const glm::dvec3 d = glm::normalize(glm::dvec3(normal(rng), normal(rng), normal(rng)));
      double y[15], yr[15];
      f64::shBasis(d, y);
      f64::shBasis(glm::transpose(rotation) * d, yr);
      for (int p = 0; p < k; ++p)
        for (int q = 0; q < k; ++q) {
          ata[p * k + q] += y[offset + p] * y[offset + q];
          atb[p * k + q] += y[offset + p] * yr[offset + q];
        }
    }
    solve(ata, atb, k);  // atb is now M^T: atb[j * k + m] = M[m][j]
    for (std::size_t s = 0; s + stride <= coefficients.size(); s += stride)
      for (int channel = 0; channel < 3; ++channel) {
        double turned[7];
        for (int j = 0; j < k; ++j) {
          turned[j] = 0.0;
          for (int m = 0; m < k; ++m) turned[j] += atb[j * k + m] * coefficients[s + 3 * std::size_t(offset + m) + channel];
        }
        for (int j = 0; j < k; ++j) coefficients[s + 3 * std::size_t(offset + j) + channel] = float(turned[j]);
      }
  }
}

}  // namespace psplat

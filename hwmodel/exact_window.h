// Exact arithmetic for the exact policy's kernel (exact_blender.h): float32 values as odd
// integers times powers of two, sums of a few such terms in a 128-bit window, and rounding to
// nearest even from an exact value or from a double close enough to decide it.
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "hwmodel/number_format.h"

namespace psplat::hw::kernels {

using u128 = unsigned __int128;
using i128 = __int128;

inline int bitLength(u128 v) {
  const std::uint64_t hi = std::uint64_t(v >> 64), lo = std::uint64_t(v);
  return hi ? 128 - std::countl_zero(hi) : 64 - std::countl_zero(lo);
}

// A finite float32 as (-1)^negative * m * 2^e with m odd, or m = 0.
struct Dyadic32 {
  bool negative;
  std::uint32_t m;
  int e;
};

inline Dyadic32 split(float x) {
  const std::uint32_t bits = std::bit_cast<std::uint32_t>(x);
  Dyadic32 d{(bits >> 31) != 0, bits & 0x7fffffu, -149};
  const std::uint32_t exponent = (bits >> 23) & 0xffu;
  if (exponent) {
    d.m |= 0x800000u;
    d.e = int(exponent) - 150;
  }
  if (d.m) {
    const int zeros = std::countr_zero(d.m);
    d.m >>= zeros;
    d.e += zeros;
  }
  return d;
}

// An exact signed sum of up to three terms m * 2^e (m below 2^96).
class Window {
 public:
  void add(bool negative, u128 m, int e) {
    if (m == 0) return;
    negative_[count_] = negative;
    m_[count_] = m;
    e_[count_] = e;
    ++count_;
  }
  // The sum as (-1)^negative * mag * 2^exp, when the terms span at most 125 bits (then every
  // shifted term is below 2^125 and their sum below 2^127); false when they span more.
  bool sum(bool& negative, u128& mag, int& exp) const {
    negative = false;
    mag = 0;
    exp = 0;
    if (count_ == 0) return true;
    int lo = e_[0], hi = e_[0] + bitLength(m_[0]);
    for (int i = 1; i < count_; ++i) {
      lo = std::min(lo, e_[i]);
      hi = std::max(hi, e_[i] + bitLength(m_[i]));
    }
    if (hi - lo > 125) return false;
    i128 total = 0;
    for (int i = 0; i < count_; ++i) {
      const i128 v = i128(m_[i] << (e_[i] - lo));
      total += negative_[i] ? -v : v;
    }
    negative = total < 0;
    mag = negative ? u128(-total) : u128(total);
    exp = lo;
    return true;
  }

 private:
  int count_ = 0;
  bool negative_[3];
  u128 m_[3];
  int e_[3];
};

// roundMagnitude's result for a unorm, nearest-even, and the non-negative value mag * 2^exp given
// exactly (no sticky bits): the integer part, plus one above half or at half when it is odd,
// clamped to the largest code.
inline std::uint32_t roundUnormNearestEven(const NumberFormat& f, u128 mag, int exp, std::uint32_t max,
                                           const Rounding& rounding, std::uint64_t key) {
  if (exp == 0) return mag > max ? max : std::uint32_t(mag);
  if (exp < 0 && exp > -127) {
    const int shift = -exp;
    u128 n = mag >> shift;
    const u128 rest = mag & ((u128(1) << shift) - 1), half = u128(1) << (shift - 1);
    n += (rest > half || (rest == half && (n & 1))) ? 1 : 0;
    return n > max ? max : std::uint32_t(n);
  }
  return roundMagnitude(f, false, mag, exp, false, rounding, key);
}

// 2^e as a double, for e in [-1022, 1023].
inline double pow2(int e) { return std::bit_cast<double>(std::uint64_t(e + 1023) << 52); }

// Nearest-even rounding from an approximation: `scaled` (below 2^52) is y / 2^q for a double y
// within 2^-51 y of an exact value x (the quantum 2^q a power of two, so the scaling is exact).
// When scaled lies farther than 2^-50 scaled from every midpoint k + 1/2, x / 2^q rounds to the
// same integer as scaled does, and that integer is n; otherwise (a tie, or too near one to tell)
// false. Every operation here is exact: the sum with 2^52 rounds scaled to an integer (nearest
// even, the default mode) and the differences are of nearby values.
inline bool nearestFromApproximation(double scaled, std::uint64_t& n) {
  const double rounded = (scaled + 0x1p52) - 0x1p52;
  const double offset = scaled - rounded;
  if (!(0.5 - std::abs(offset) > scaled * 0x1p-50)) return false;
  n = std::uint64_t(rounded);
  return true;
}

}  // namespace psplat::hw::kernels

// An exact accumulator for the blend unit's "exact, then round once" arithmetic: a signed
// fixed-point integer wide enough that a sum of products of binary32 values and of decoded
// format values (at most 32 significant bits each) is held with no rounding at all (a Kulisch
// accumulator). Double arithmetic cannot do this: a product of two 24-bit mantissas plus a
// third term at a distant exponent needs more than 53 bits.
#pragma once

#include <array>
#include <cstdint>

#include "hwmodel/number_format.h"

namespace psplat::hw {

class ExactSum {
 public:
  // The accumulator's least and most significant bit positions: products of two binary32
  // subnormals reach 2^-298, scaled unorm products stay below 2^200.
  static constexpr int kLsbExponent = -448;
  static constexpr int kLimbs = 12;

  // Add (or subtract) a * b * c * 2^exp exactly; a zero factor adds nothing. The product is
  // formed in 128 bits, so the three factors' bit lengths must add up to at most 128 (the blend
  // unit's are binary32 values of at most 24 significant bits and codes or code scales of at
  // most 32). Throws std::logic_error if they do not, or if the 128-bit window starting at 2^exp
  // would begin below 2^-448 or reach into the top limb, which is kept for the sign and carries.
  void addProduct(bool negative, std::uint64_t a, std::uint64_t b, std::uint64_t c, int exp);

  // Divide the sum by `divisor` (its magnitude, truncated), remembering whether it was exact.
  void divide(std::uint64_t divisor);

  bool isNegative() const { return std::int64_t(limbs_[kLimbs - 1]) < 0; }

  // The code of the exact sum in `format` (a unorm's sum must be in code units), rounded once.
  std::uint32_t round(const NumberFormat& format, const Rounding& rounding, std::uint64_t key) const;

 private:
  std::array<std::uint64_t, kLimbs> limbs_{};  // two's complement, limb 0 least significant
  bool inexact_ = false;                       // a division left a remainder
};

}  // namespace psplat::hw

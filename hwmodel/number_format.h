// Number formats of the accumulation buffer, described by parameters at run time, and exact
// conversion into them with an explicit rounding mode.
//
// Three families (docs/hwmodel.md gives the grammar of their names):
//   unorm(n)   code c in [0, 2^n - 1] stands for c / (2^n - 1), as Vulkan's UNORM formats;
//   fixed I.F  unsigned fixed point, code c stands for c * 2^-F, I + F bits;
//   minifloat  sign, E exponent bits, M mantissa bits, bias 2^(E-1) - 1, the top exponent
//              reserved for Inf and NaN as in IEEE 754; with or without subnormals, and
//              saturating (overflow gives the largest finite value) or not (overflow gives Inf).
//              binary16 is e5m10, binary32 is e8m23.
// Every format stores at most 32 bits, so every code fits a uint32 and every value a double.
#pragma once

#include <cstdint>
#include <string>
#include "model/error.h"

namespace psplat::hw {

enum class FormatFamily { Unorm, Fixed, Minifloat };

// How a value that falls between two representable neighbours is resolved. Stochastic rounding
// rounds up with probability equal to the fraction of the gap covered, drawing its random bits
// from a counter-based generator keyed by (seed, key): the same seed and key give the same
// result on every thread and in every order.
enum class RoundingMode { NearestEven, NearestAway, TowardZero, TowardPositive, TowardNegative, Stochastic };

struct Rounding {
  RoundingMode mode = RoundingMode::NearestEven;
  std::uint64_t seed = 0;  // stochastic only
};

// Parse "nearest-even", "nearest-away", "toward-zero", "toward-positive", "toward-negative",
// "stochastic" or "stochastic:SEED"; throws Error naming `what` and the text.
Rounding parseRounding(const std::string& text, const std::string& what);
std::string toString(const Rounding& rounding);

struct NumberFormat {
  FormatFamily family = FormatFamily::Unorm;
  int intBits = 0, fracBits = 0;            // fixed point
  int unormBits = 8;                        // unorm
  int exponentBits = 0, mantissaBits = 0;   // minifloat
  bool subnormals = true;                   // minifloat: false flushes results below the
                                            // smallest normal to 0 or to it (by the rounding mode)
  bool saturate = false;                    // minifloat: overflow gives the largest finite value

  int bits() const;                 // storage bits, sign included
  std::uint32_t codeMask() const;   // all storage bits set
  std::string name() const;         // canonical name, parseable by parseNumberFormat

  // Exact value of a code (unorm: the double nearest c / (2^n - 1)). Minifloat codes with a zero
  // exponent field and a nonzero mantissa in a format without subnormals read as zero.
  double decode(std::uint32_t code) const;

  // The code of x rounded to this format. Unorm and fixed clamp to [0, max] and map NaN to 0
  // (Vulkan's float-to-unorm rule); minifloats keep the sign and map NaN to a quiet NaN.
  // `key` selects the random bits of stochastic rounding.
  std::uint32_t encode(double x, const Rounding& rounding, std::uint64_t key = 0) const;

  // True for every code that encode can produce (false for NaN payloads other than the
  // canonical one, for subnormal codes of a format without subnormals, and for Inf in a
  // saturating format).
  bool isCanonical(std::uint32_t code) const;
  bool isFinite(std::uint32_t code) const;

  std::uint32_t maxFiniteCode() const;
  double maxFinite() const { return decode(maxFiniteCode()); }

  // The value of a finite code times codeScale(), as mantissa * 2^exponent exactly: the form the
  // blend unit's exact arithmetic works in. codeScale() is 2^n - 1 for unorm, 1 otherwise.
  void scaledValue(std::uint32_t code, std::uint64_t& mantissa, int& exponent) const;
  std::uint64_t codeScale() const;

  bool operator==(const NumberFormat&) const = default;
};

// Constructors that check their parameters and throw Error with a sentence if impossible.
NumberFormat unormFormat(int bits);
NumberFormat fixedFormat(int intBits, int fracBits);
NumberFormat minifloatFormat(int exponentBits, int mantissaBits, bool subnormals, bool saturate);
NumberFormat binary16Format();
NumberFormat binary32Format();

// Parse a format name: unorm8, unorm(12), fixed1.15, e5m6, e4m3-ftz, e5m10-sat, fp16, binary16,
// half, bf16, fp32, binary32, float (docs/hwmodel.md). Throws Error with one sentence naming
// `what` (e.g. "--accum") and the text, and saying what is wrong.
NumberFormat parseNumberFormat(const std::string& text, const std::string& what);

// The rounding core every conversion goes through: round the magnitude
// (mag + e) * 2^exp, with 0 < e < 1 when `sticky` (bits below 2^exp were dropped), to a code of
// `format`. For unorm the value must already be in code units (multiplied by 2^n - 1).
// `negative` gives the sign (unorm and fixed clamp negative values to 0).
std::uint32_t roundMagnitude(const NumberFormat& format, bool negative, unsigned __int128 mag, int exp,
                             bool sticky, const Rounding& rounding, std::uint64_t key);

// 64 random bits for stochastic rounding: splitmix64 of the seed and key.
std::uint64_t stochasticBits(std::uint64_t seed, std::uint64_t key);

}  // namespace psplat::hw

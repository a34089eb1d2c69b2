// The exact policy's specialised kernel (BlendUnit::blendExact for every operator), unorm and
// minifloat channels in any mix: S*Fs + D*Fd formed exactly in a 128-bit window when
// its terms span at most 125 bits (BlendUnit uses a 768-bit ExactSum for every blend), or
// decided from a double close enough, and rounded as roundMagnitude rounds. blend_kernels.h
// says how the kernels are chosen and checked.
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <climits>
#include <cmath>
#include <cstdint>

#include <glm/glm.hpp>

#include "hwmodel/blend_plan.h"
#include "hwmodel/blend_unit.h"
#include "hwmodel/exact_window.h"

namespace psplat::hw::kernels {

// The exact policy (BlendUnit::blendExact) for every operator, with unorm and minifloat channels
// in any mix. `under` (front to back: S*(1 - Da) + D) decides from a double or hands the channel
// to the exact path; it has no 128-bit window of its own.
template <BlendOperator Op>
class ExactBlender {
 public:
  ExactBlender(const BlendUnit& unit, const ChannelPlan& plan) : unit_(unit), plan_(plan) {
    const bool nearestEven = unit.rounding().mode == RoundingMode::NearestEven;
    for (int c = 0; c < 4; ++c) {
      const NumberFormat& f = unit.formats()[c];
      Channel& k = channels_[c];
      k.kind = f.family == FormatFamily::Unorm       ? Kind::Unorm
               : f.family == FormatFamily::Minifloat ? Kind::Minifloat
                                                     : Kind::General;
      k.format = f;
      k.max = f.codeMask();
      k.scale = f.codeScale();
      k.nearestEven = nearestEven;
      if (f.family == FormatFamily::Unorm) k.fraction = 62 - f.unormBits;
      if (f.family == FormatFamily::Minifloat) {
        k.mantissaBits = f.mantissaBits;
        k.exponentMask = (1u << f.exponentBits) - 1;
        k.bias = (1 << (f.exponentBits - 1)) - 1;
        k.signBit = 1u << (f.bits() - 1);
        k.subnormals = f.subnormals;
        k.maxFinite = f.maxFiniteCode();
        k.overflow = f.saturate ? k.maxFinite : k.exponentMask << f.mantissaBits;  // Inf, or saturation
        k.belowQuantum = f.subnormals ? 1 - k.bias - f.mantissaBits : 1 - k.bias;
        k.drop = 52 - f.mantissaBits;
        k.doubleOffset = std::uint64_t(1023 - k.bias) << 52;
        k.codeOffset = std::uint64_t(1023 - k.bias) << f.mantissaBits;
      }
    }
    alphaMinifloat_ = unit.formats()[3].family == FormatFamily::Minifloat;
  }

  [[gnu::always_inline]] bool operator()(std::uint32_t* __restrict codes, const glm::vec4& colorAlpha, float alpha,
                                         std::uint64_t key) const {
    bool normalOnly;
    return blendTracked(codes, colorAlpha, alpha, key, normalOnly);
  }

  // operator(), telling also whether every minifloat channel's exact value was zero or a
  // normal number of its format that rounded without overflow, with no tie to break (the
  // kernel's fast path; anything else counts as not normal). Then a format with more exponent
  // bits and the same mantissa, fed the same stored values, would round it to the same value.
  [[gnu::always_inline]] bool blendTracked(std::uint32_t* __restrict codes, const glm::vec4& colorAlpha, float alpha,
                                           std::uint64_t key, bool& normalOnly) const {
    normalOnly = true;
    const std::array<float, 4> src = fragmentOutput<Op != BlendOperator::OverStraight>(colorAlpha, alpha);
    const float sa = std::clamp(src[3], 0.0f, 1.0f);
    const std::uint32_t da = codes[3];
    const Channel& ka = channels_[3];  // a minifloat alpha's top exponent is Inf or NaN
    const bool alphaFinite =
        std::isfinite(sa) && (!alphaMinifloat_ || ((da >> ka.mantissaBits) & ka.exponentMask) != ka.exponentMask);
    bool changed = false;
    [[maybe_unused]] const Under under = Op == BlendOperator::Under && alphaFinite ? underFactor(da) : Under{};
    // Each computed channel reads only its own stored code and the alpha read above.
    for (int i = 0; i < plan_.count; ++i) {
      const int c = plan_.computed[i];
      const std::uint32_t d = codes[c];
      const std::uint64_t channelKey = key * 4 + std::uint64_t(c);
      const Channel& k = channels_[c];
      std::uint32_t result = 0;
      bool done = false, normal = false;
      if (alphaFinite && std::isfinite(src[c])) [[likely]] {
        if constexpr (Op == BlendOperator::Under) {
          done = under.fast && blendUnder(k, src[c], d, under, result, normal);
        } else {
          if (k.kind == Kind::Unorm) done = blendUnorm(k, c, src[c], sa, d, channelKey, result), normal = true;
          else if (k.kind == Kind::Minifloat) done = blendMinifloat(k, c, src[c], sa, d, channelKey, result, normal);
        }
      }
      if (!done) [[unlikely]] result = unit_.blendChannel(c, src[c], sa, d, da, channelKey);
      normalOnly = normalOnly && normal;
      changed |= result != d;
      codes[c] = result;
    }
    plan_.copy(codes);
    return changed;
  }

 private:
  enum class Kind { Unorm, Minifloat, General };
  struct Channel {
    Kind kind = Kind::General;
    NumberFormat format;
    std::uint32_t max = 0;
    std::uint64_t scale = 1;
    bool nearestEven = false;
    int mantissaBits = 0, bias = 0;
    std::uint32_t exponentMask = 0, signBit = 0, maxFinite = 0, overflow = 0;
    bool subnormals = true;
    int fraction = 0;     // unorm: the fraction bits of the 64-bit fixed point, 62 - n
    int belowQuantum = 0; // minifloat: the quantum's exponent below the smallest normal
    int drop = 0;         // minifloat: 52 - M, the bits a double has beyond the format's mantissa
    std::uint64_t doubleOffset = 0, codeOffset = 0;  // minifloat: (1023 - bias) << 52, << M
  };

  // A unorm: S clamped to [0, 1], D = d in code units; S*Fs*M + d*Fd, at most 2^33, formed in
  // fixed point with 64 fraction bits when every term's exponent is at least -64 (otherwise in a
  // Window), then rounded.
  [[gnu::always_inline]] bool blendUnorm(const Channel& k, int c, float s, float sa, std::uint32_t d,
                                         std::uint64_t key, std::uint32_t& result) const {
    const bool srcAlpha = sourceFactor<Op>(c) == Factor::SrcAlpha;
    const bool oneMinusSrcAlpha = destinationFactor<Op>() == Factor::OneMinusSrcAlpha;
    const float clamped = std::clamp(s, 0.0f, 1.0f);
    if (k.nearestEven) [[likely]] {
      // y = fl(fl(S*Fs*M) + fl(d*fl(1 - Sa))): S*Sa is exact in double, and each of the (at most)
      // four roundings errs by at most 2^-53 of a non-negative term, so |y - x| < 2^-51 y.
      const double source = (srcAlpha ? double(clamped) * double(sa) : double(clamped)) * double(k.max);
      const double stored = oneMinusSrcAlpha ? double(d) * (1.0 - double(sa)) : double(d);
      std::uint64_t n;
      if (nearestFromApproximation(source + stored, n)) {
        result = n > k.max ? k.max : std::uint32_t(n);
        return true;
      }
    }
    const Dyadic32 S = split(clamped), A = split(sa);
    const u128 sourceM = srcAlpha ? u128(S.m) * A.m * k.scale : u128(S.m) * k.scale;
    const int sourceE = srcAlpha ? S.e + A.e : S.e;
    // The value, at most 2^(n+1), in 64-bit fixed point with q = 62 - n fraction bits when the
    // terms' exponents reach no lower: the common case (over-straight's S*Sa may not fit).
    const int q = k.fraction;
    const bool sourceZero = sourceM == 0, alphaTerm = oneMinusSrcAlpha && A.m != 0;
    if (!srcAlpha && (sourceZero || sourceE + q >= 0) && (!alphaTerm || A.e + q >= 0)) [[likely]] {
      const std::uint64_t source = std::uint64_t(sourceM) << (sourceZero ? 0 : sourceE + q);
      const std::uint64_t lost = alphaTerm ? (std::uint64_t(d) * A.m) << (A.e + q) : 0;
      const std::uint64_t v = source + (std::uint64_t(d) << q) - lost;
      if (k.nearestEven) {
        std::uint64_t n = v >> q;
        const std::uint64_t rest = v & ((std::uint64_t(1) << q) - 1), half = std::uint64_t(1) << (q - 1);
        n += std::uint64_t(rest > half) | (std::uint64_t(rest == half) & n & 1);
        result = n > k.max ? k.max : std::uint32_t(n);
      } else {
        result = roundMagnitude(k.format, false, v, -q, false, unit_.rounding(), key);
      }
      return true;
    }
    const bool sourceFits = sourceM == 0 || sourceE >= -64;
    const bool destinationFits = !oneMinusSrcAlpha || A.m == 0 || d == 0 || A.e >= -64;
    if (sourceFits && destinationFits) [[likely]] {
      u128 v = u128(d) << 64;
      if (sourceM) v += sourceM << (sourceE + 64);
      if (oneMinusSrcAlpha && A.m) v -= (u128(d) * A.m) << (A.e + 64);
      if (k.nearestEven) {
        std::uint64_t n = std::uint64_t(v >> 64);
        const std::uint64_t rest = std::uint64_t(v), half = std::uint64_t(1) << 63;
        n += (rest > half || (rest == half && (n & 1))) ? 1 : 0;
        result = n > k.max ? k.max : std::uint32_t(n);
      } else {
        result = roundMagnitude(k.format, false, v, -64, false, unit_.rounding(), key);
      }
      return true;
    }
    Window w;
    w.add(false, sourceM, sourceE);
    w.add(false, d, 0);
    if (oneMinusSrcAlpha) w.add(true, u128(d) * A.m, A.e);
    bool negative;
    u128 mag;
    int exp;
    if (!w.sum(negative, mag, exp)) return false;
    result = k.nearestEven && !negative ? roundUnormNearestEven(k.format, mag, exp, k.max, unit_.rounding(), key)
                                        : roundMagnitude(k.format, negative, mag, exp, false, unit_.rounding(), key);
    return true;
  }

  // A minifloat: S as it is (a minifloat keeps its sign), D the stored value: S*Fs + D*Fd. A
  // negative source or stored value, or a stored Inf or NaN, goes to the general path.
  [[gnu::always_inline]] bool blendMinifloat(const Channel& k, int c, float s, float sa, std::uint32_t d,
                                             std::uint64_t key, std::uint32_t& result, bool& normal) const {
    if (std::signbit(s) && s != 0.0f) return false;
    const std::uint32_t biased = (d >> k.mantissaBits) & k.exponentMask;
    if (biased == k.exponentMask || (d & k.signBit)) return false;
    std::uint64_t dm = d & ((std::uint32_t(1) << k.mantissaBits) - 1);
    int de;
    if (biased == 0) {
      if (!k.subnormals) dm = 0;
      de = 1 - k.bias - k.mantissaBits;
    } else {
      dm |= std::uint64_t(1) << k.mantissaBits;
      de = int(biased) - k.bias - k.mantissaBits;
    }
    const bool srcAlpha = sourceFactor<Op>(c) == Factor::SrcAlpha;
    const bool oneMinusSrcAlpha = destinationFactor<Op>() == Factor::OneMinusSrcAlpha;
    if (k.nearestEven) [[likely]] {
      // y = fl(S*Fs + fl(D*fl(1 - Sa))) errs by less than 2^-51 y, 4 units in its last place
      // (as for unorm); D = dm 2^de and S*Sa are exact in double.
      const double stored = biased ? std::bit_cast<double>((std::uint64_t(d) << k.drop) + k.doubleOffset)
                                   : double(dm) * pow2(de);
      const double y = (srcAlpha ? double(s) * double(sa) : double(s)) +
                       (oneMinusSrcAlpha ? stored * (1.0 - double(sa)) : stored);
      if (roundApproximation(k, y, result, normal)) return true;
    }
    // The terms S*Fs (below 2^48 or 2^24 times 2^se), D (below 2^24 times 2^de) and -D*Sa (at
    // most D, at 2^(de + A.e)), summed exactly from the lowest exponent when they span at most
    // 125 bits: then the sum, S + D(1 - Sa) >= 0, is below 2^126.
    const Dyadic32 S = split(s), A = split(sa);
    const u128 sm = srcAlpha ? u128(S.m) * A.m : u128(S.m);
    const int se = srcAlpha ? S.e + A.e : S.e;
    const bool hasS = sm != 0, hasD = dm != 0, hasSa = oneMinusSrcAlpha && hasD && A.m != 0;
    if (!hasS && !hasD) {
      result = 0;  // +0 in every rounding mode
      return true;
    }
    // The common case in 64 bits: terms that span at most 62 bits (their sum S + D is then below
    // 2^63), without branches on which terms are zero (the checkerboard's green is 0 in every
    // other square).
    if (!srcAlpha && k.nearestEven) {
      const int top = std::max(hasS ? se + int(std::bit_width(S.m)) : INT_MIN / 2,
                               hasD ? de + int(std::bit_width(std::uint32_t(dm))) : INT_MIN / 2);
      const int lo = std::min(std::min(hasS ? se : INT_MAX, hasD ? de : INT_MAX), hasSa ? de + A.e : INT_MAX);
      if (top - lo <= 62) [[likely]] {
        const std::uint64_t source = std::uint64_t(S.m) << (hasS ? se - lo : 0);
        const std::uint64_t stored = dm << (hasD ? de - lo : 0);
        const std::uint64_t lost = hasSa ? (dm * A.m) << (de + A.e - lo) : 0;
        result = roundMinifloatNearestEven64(k, source + stored - lost, lo);
        return true;
      }
    }
    int lo = hasS ? se : de, hi = hasS ? se + (srcAlpha ? 48 : 24) : de + 24;
    if (hasD) lo = std::min(lo, de), hi = std::max(hi, de + 24);
    if (hasSa) lo = std::min(lo, de + A.e);
    bool negative = false;
    u128 mag;
    int exp = lo;
    if (hi - lo <= 125) [[likely]] {
      mag = hasS ? sm << (se - lo) : 0;
      if (hasD) mag += u128(dm) << (de - lo);
      if (hasSa) mag -= (u128(dm) * A.m) << (de + A.e - lo);
    } else {
      Window w;
      w.add(false, sm, se);
      w.add(false, dm, de);
      if (oneMinusSrcAlpha) w.add(true, u128(dm) * A.m, de + A.e);
      if (!w.sum(negative, mag, exp)) return false;
    }
    result = k.nearestEven && !negative ? roundMinifloatNearestEven(k, mag, exp)
                                        : roundMagnitude(k.format, negative, mag, exp, false, unit_.rounding(), key);
    return true;
  }

  // roundMagnitude's result for a minifloat, nearest-even, and the non-negative value
  // mag * 2^exp given exactly (mag below 2^127): the quantum where the value lies (subnormal,
  // or flush to 0 or the smallest normal without subnormals), the integer part plus one above
  // half or at half when it is odd, and the code, with the carry into the next binade and
  // overflow to Inf or, saturating, the largest finite value.
  static std::uint32_t roundMinifloatNearestEven(const Channel& k, u128 mag, int exp) {
    if (mag == 0) return 0;
    const int emin = 1 - k.bias;
    const int leading = exp + bitLength(mag) - 1;
    const bool below = leading < emin;
    const int quantum = below ? (k.subnormals ? emin - k.mantissaBits : emin) : leading - k.mantissaBits;
    const int shift = quantum - exp;
    std::uint64_t n;
    if (shift <= 0) {
      n = std::uint64_t(mag << -shift);  // the value is a multiple of the quantum: below 2^(M+1) of them
    } else if (shift < 128) {
      n = std::uint64_t(mag >> shift);
      const u128 rest = mag & ((u128(1) << shift) - 1), half = u128(1) << (shift - 1);
      n += (rest > half || (rest == half && (n & 1))) ? 1 : 0;
    } else {
      n = 0;  // mag < 2^127: below half the quantum
    }
    return minifloatCode(k, below, leading, n);
  }

  // roundMinifloatNearestEven for mag below 2^63.
  static std::uint32_t roundMinifloatNearestEven64(const Channel& k, std::uint64_t mag, int exp) {
    if (mag == 0) return 0;
    const int emin = 1 - k.bias;
    const int leading = exp + int(std::bit_width(mag)) - 1;
    const bool below = leading < emin;
    const int quantum = below ? k.belowQuantum : leading - k.mantissaBits;
    const int shift = quantum - exp;
    std::uint64_t n;
    if (shift <= 0) {
      n = mag << -shift;  // a multiple of the quantum: below 2^(M+1) of them
    } else if (shift < 64) {
      n = mag >> shift;
      const std::uint64_t rest = mag & ((std::uint64_t(1) << shift) - 1), half = std::uint64_t(1) << (shift - 1);
      n += std::uint64_t(rest > half) | (std::uint64_t(rest == half) & n & 1);
    } else {
      n = 0;  // mag < 2^63: below half the quantum
    }
    return minifloatCode(k, below, leading, n);
  }

  // A minifloat's nearest-even code for y, a double within 2^-51 y of the exact value x >= 0 (4
  // units in y's last place), when y tells which way x rounds; else false (the exact path decides).
  [[gnu::always_inline]] static bool roundApproximation(const Channel& k, double y, std::uint32_t& result,
                                                        bool& normal) {
    if (y == 0.0) {
      result = 0;
      normal = true;
      return true;
    }
    const std::uint64_t bits = std::bit_cast<std::uint64_t>(y);
    const int leading = int(bits >> 52) - 1023;
    if (leading >= 1 - k.bias) [[likely]] {
      // A normal result: round y's own bit pattern to M mantissa bits (a carry runs into the
      // exponent), when the bits it drops are more than 8 units from half of M's unit (so x
      // rounds the same way; a y in another binade than x lies within 4 units of the edge,
      // where both round to the edge). Then the double's exponent bias becomes the format's.
      const std::uint64_t dropped = bits & ((std::uint64_t(1) << k.drop) - 1), half = std::uint64_t(1) << (k.drop - 1);
      const std::uint64_t distance = dropped > half ? dropped - half : half - dropped;
      if (distance > 8) [[likely]] {
        const std::uint64_t code = ((bits + half) >> k.drop) - k.codeOffset;
        normal = code <= k.maxFinite;
        result = normal ? std::uint32_t(code) : k.overflow;
        return true;
      }
    }
    const int emin = 1 - k.bias;
    const bool below = leading < emin;
    const int quantum = below ? k.belowQuantum : leading - k.mantissaBits;
    std::uint64_t n;
    if (!nearestFromApproximation(y * pow2(-quantum), n)) return false;
    result = minifloatCode(k, below, leading, n);
    return true;
  }

  // `under`'s source factor 1 - Da for the stored alpha code da, once per fragment: for a unorm
  // alpha (Ma - da) / Ma, its numerator exact; for a minifloat alpha in [0, 1], 1 - Da. `fast` is
  // false where the exact path must decide (nearest even not the rounding, a fixed-point alpha, a
  // negative or Inf/NaN stored alpha, one above 1).
  struct Under {
    bool fast = false;
    double factor = 0.0;     // 1 - Da, within one rounding
    double numerator = -1.0; // a unorm alpha: Ma - da, exactly; else -1
    std::uint32_t alphaMax = 0;
  };
  Under underFactor(std::uint32_t da) const {
    const Channel& ka = channels_[3];
    Under u;
    if (!ka.nearestEven) return u;
    if (ka.kind == Kind::Unorm) {
      u.numerator = double(ka.max - da);
      u.factor = u.numerator / double(ka.max);
      u.alphaMax = ka.max;
      u.fast = true;
    } else if (ka.kind == Kind::Minifloat) {
      const std::uint32_t biased = (da >> ka.mantissaBits) & ka.exponentMask;
      if (biased == ka.exponentMask || (da & ka.signBit)) return u;
      const double value = storedValue(ka, da);
      if (!(value <= 1.0)) return u;
      u.factor = 1.0 - value;
      u.fast = true;
    }
    return u;
  }

  // A minifloat's finite, non-negative stored code as a double, exactly.
  static double storedValue(const Channel& k, std::uint32_t d) {
    const std::uint32_t biased = (d >> k.mantissaBits) & k.exponentMask;
    if (biased) return std::bit_cast<double>((std::uint64_t(d) << k.drop) + k.doubleOffset);
    return k.subnormals ? double(d & ((std::uint32_t(1) << k.mantissaBits) - 1)) * pow2(1 - k.bias - k.mantissaBits)
                        : 0.0;
  }

  // `under` (S*(1 - Da) + D) in channel k, nearest even, from a double y: every term is
  // non-negative and y takes at most four roundings of 2^-53 (1 - Da; S*M, a 32-bit unorm's;
  // the product; the sum), so it lies within 2^-51 y of the exact value, as for `over`. A
  // unorm source is clamped to [0, 1]; a negative minifloat source, a negative or Inf/NaN stored
  // value and every other format go to the exact path.
  [[gnu::always_inline]] bool blendUnder(const Channel& k, float s, std::uint32_t d, const Under& u,
                                         std::uint32_t& result, bool& normal) const {
    if (!k.nearestEven) return false;
    if (k.kind == Kind::Unorm) {
      const double clamped = std::clamp(double(s), 0.0, 1.0);
      const double source = u.numerator >= 0.0 && k.max == u.alphaMax ? clamped * u.numerator
                                                                        : clamped * double(k.max) * u.factor;
      std::uint64_t n;
      if (!nearestFromApproximation(source + double(d), n)) return false;
      result = n > k.max ? k.max : std::uint32_t(n);
      normal = true;
      return true;
    }
    if (k.kind != Kind::Minifloat || (std::signbit(s) && s != 0.0f)) return false;
    const std::uint32_t biased = (d >> k.mantissaBits) & k.exponentMask;
    if (biased == k.exponentMask || (d & k.signBit)) return false;
    return roundApproximation(k, double(s) * u.factor + storedValue(k, d), result, normal);
  }

  // The code of n quanta: below the normal range a subnormal (or, flushed, the smallest normal
  // when n is 1), otherwise n plus the binade of `leading` (a carry into the next binade adds
  // one to the exponent); past the largest finite value, Inf or, saturating, that value.
  static std::uint32_t minifloatCode(const Channel& k, bool below, int leading, std::uint64_t n) {
    std::uint64_t code;
    if (below) code = k.subnormals ? n : (n << k.mantissaBits);
    else code = (std::uint64_t(leading - (1 - k.bias)) << k.mantissaBits) + n;
    return code > k.maxFinite ? k.overflow : std::uint32_t(code);
  }

  const BlendUnit& unit_;
  ChannelPlan plan_;
  std::array<Channel, 4> channels_;
  bool alphaMinifloat_ = false;
};

}  // namespace psplat::hw::kernels

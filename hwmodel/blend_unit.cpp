#include "hwmodel/blend_unit.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include "hwmodel/exact_sum.h"
#include <psplat/scene.h>
#include "model/error.h"

namespace psplat::hw {
namespace {

// A finite value as sign * m * 2^e with m an integer of at most 53 bits.
struct Dyadic {
  bool negative = false;
  std::uint64_t m = 0;
  int e = 0;
};

Dyadic dyadic(double x) {
  Dyadic d;
  d.negative = std::signbit(x);
  int exp = 0;
  const double fraction = std::frexp(std::abs(x), &exp);
  d.m = std::uint64_t(std::ldexp(fraction, 53));
  d.e = exp - 53;
  if (d.m) {  // drop trailing zeros: a binary32 value keeps at most 24 significant bits
    const int zeros = std::countr_zero(d.m);
    d.m >>= zeros;
    d.e += zeros;
  }
  return d;
}

// A stored code as its value in the format's code units (value * codeScale()).
Dyadic scaled(const NumberFormat& f, std::uint32_t code) {
  Dyadic d;
  f.scaledValue(code, d.m, d.e);
  d.negative = f.family == FormatFamily::Minifloat && ((code >> (f.bits() - 1)) & 1);
  return d;
}

bool isLavapipeTargetFormat(const NumberFormat& f) {
  return f == unormFormat(8) || f == unormFormat(16) || f == binary16Format() || f == binary32Format();
}

// Sub-keys so that each rounding of one fragment draws its own stochastic bits.
std::uint64_t subKey(std::uint64_t key, int step) { return key * 4 + std::uint64_t(step); }

}  // namespace

BlendOperator parseBlendOperator(const std::string& text, const std::string& what) {
  if (text == "over" || text == "over-premultiplied") return BlendOperator::OverPremultiplied;
  if (text == "over-straight") return BlendOperator::OverStraight;
  if (text == "under") return BlendOperator::Under;
  if (text == "additive" || text == "xray") return BlendOperator::Additive;
  throw Error(what + " \"" + text + "\" is not a blend operator; known: over-premultiplied, over-straight, under, additive");
}

ArithmeticPolicy parseArithmeticPolicy(const std::string& text, const std::string& what) {
  if (text == "exact") return ArithmeticPolicy::Exact;
  if (text == "round-each") return ArithmeticPolicy::RoundEach;
  if (text == "lavapipe") return ArithmeticPolicy::Lavapipe;
  throw Error(what + " \"" + text + "\" is not an arithmetic policy; known: exact, round-each, lavapipe");
}

const char* toString(BlendOperator op) {
  switch (op) {
    case BlendOperator::OverPremultiplied: return "over-premultiplied";
    case BlendOperator::OverStraight: return "over-straight";
    case BlendOperator::Under: return "under";
    case BlendOperator::Additive: return "additive";
  }
  return "?";
}

const char* toString(ArithmeticPolicy policy) {
  switch (policy) {
    case ArithmeticPolicy::Exact: return "exact";
    case ArithmeticPolicy::RoundEach: return "round-each";
    case ArithmeticPolicy::Lavapipe: return "lavapipe";
  }
  return "?";
}

bool takesPremultiplied(BlendOperator op) { return op != BlendOperator::OverStraight; }

BlendUnit::BlendUnit(BlendOperator op, ArithmeticPolicy policy, const ChannelFormats& formats,
                     const Rounding& rounding, bool roundingGiven)
    : op_(op), policy_(policy), formats_(formats), rounding_(rounding) {
  if (policy != ArithmeticPolicy::Lavapipe) return;
  for (const NumberFormat& f : formats)
    if (!(f == formats[0]) || !isLavapipeTargetFormat(f))
      throw Error("policy lavapipe models lavapipe's blending of rgba8, rgba16, rgba16f and rgba32f targets, so "
                  "every channel must be unorm8, unorm16, fp16 or fp32 alike; the channels here are " +
                  formats[0].name() + ", " + formats[1].name() + ", " + formats[2].name() + ", " + formats[3].name());
  if (roundingGiven && rounding.mode != RoundingMode::NearestEven)
    throw Error("policy lavapipe rounds as lavapipe does (to nearest even, fp16 stores toward zero); the chosen "
                "SplatUnitConfig::rounding " + toString(rounding) + " cannot apply to it");
}

BlendUnit::Equation BlendUnit::equation(int channel) const {
  switch (op_) {
    case BlendOperator::OverPremultiplied: return {Factor::One, Factor::OneMinusSrcAlpha};
    case BlendOperator::OverStraight:
      return {channel == 3 ? Factor::One : Factor::SrcAlpha, Factor::OneMinusSrcAlpha};
    case BlendOperator::Under: return {Factor::OneMinusDstAlpha, Factor::One};
    case BlendOperator::Additive: return {Factor::One, Factor::One};
  }
  return {Factor::One, Factor::One};
}

bool BlendUnit::blend(const std::array<float, 4>& src, std::array<std::uint32_t, 4>& dst, std::uint64_t key,
                      unsigned channelMask) const {
  const float sa = std::clamp(src[3], 0.0f, 1.0f);  // an opacity, whatever the format
  const std::uint32_t da = dst[3];
  bool changed = false;
  for (int c = 0; c < 4; ++c) {
    if (!((channelMask >> c) & 1)) continue;
    const std::uint32_t result = blendChannel(c, src[c], sa, dst[c], da, key * 4 + std::uint64_t(c));
    changed |= result != dst[c];
    dst[c] = result;
  }
  return changed;
}

std::uint32_t BlendUnit::blendChannel(int c, float s, float sa, std::uint32_t d, std::uint32_t da,
                                      std::uint64_t channelKey) const {
  const bool finite = formats_[c].isFinite(d) && formats_[3].isFinite(da) && std::isfinite(s);
  if (!finite) return blendInDouble(c, s, sa, d, da, channelKey);
  if (policy_ == ArithmeticPolicy::Exact) return blendExact(c, s, sa, d, da, channelKey);
  if (policy_ == ArithmeticPolicy::RoundEach) return blendRoundEach(c, s, sa, d, da, channelKey);
  return blendLavapipe(c, s, sa, d, da);
}

// The source clamped to the channel's range (a minifloat keeps its sign), the source alpha and
// the stored code's value in code units, as exact values; the channel's format, its code scale
// and its operator's equation.
struct BlendUnit::Operands {
  const NumberFormat& f;
  std::uint64_t scale;
  Equation eq;
  Dyadic S, A, D;
};

BlendUnit::Operands BlendUnit::operands(int c, float s, float sa, std::uint32_t d) const {
  const NumberFormat& f = formats_[c];
  const double sClamped = f.family == FormatFamily::Minifloat ? double(s) : std::clamp(double(s), 0.0, f.maxFinite());
  return {f, f.codeScale(), equation(c), dyadic(sClamped), dyadic(sa), scaled(f, d)};
}

std::uint64_t BlendUnit::addSourceTerm(ExactSum& sum, const Operands& o, std::uint32_t da) const {
  const Dyadic& S = o.S;
  switch (o.eq.source) {
    case Factor::One: sum.addProduct(S.negative, S.m, o.scale, 1, S.e); return 1;
    case Factor::SrcAlpha: sum.addProduct(S.negative, S.m, o.A.m, o.scale, S.e + o.A.e); return 1;
    case Factor::OneMinusDstAlpha: {  // S*(Ca - Da) in alpha code units
      const NumberFormat& fa = formats_[3];
      const Dyadic Da = scaled(fa, da);
      const std::uint64_t divisor = fa.codeScale();
      sum.addProduct(S.negative, S.m, o.scale, divisor, S.e);
      sum.addProduct(S.negative != !Da.negative, S.m, o.scale, Da.m, S.e + Da.e);
      return divisor;
    }
    case Factor::OneMinusSrcAlpha: break;  // not a source factor of any operator
  }
  return 1;
}

// S*Fs + D*Fd in the channel's code units. When Fs = 1 - Da reads a unorm alpha, whose value
// Da/Ca is no dyadic rational, the sum is formed times Ca and divided by it before rounding.
std::uint32_t BlendUnit::blendExact(int c, float s, float sa, std::uint32_t d, std::uint32_t da,
                                    std::uint64_t key) const {
  const Operands o = operands(c, s, sa, d);
  ExactSum sum;
  const std::uint64_t divisor = addSourceTerm(sum, o, da);
  const Dyadic& D = o.D;
  sum.addProduct(D.negative, D.m, divisor, 1, D.e);
  if (o.eq.destination == Factor::OneMinusSrcAlpha) sum.addProduct(!D.negative, D.m, o.A.m, 1, D.e + o.A.e);
  if (divisor > 1) sum.divide(divisor);
  return sum.round(o.f, rounding_, key);
}

std::uint32_t BlendUnit::blendRoundEach(int c, float s, float sa, std::uint32_t d, std::uint32_t da,
                                        std::uint64_t key) const {
  const Operands o = operands(c, s, sa, d);
  const NumberFormat& f = o.f;
  ExactSum sourceTerm, destinationTerm;
  const std::uint64_t divisor = addSourceTerm(sourceTerm, o, da);
  if (divisor > 1) sourceTerm.divide(divisor);
  const Dyadic& D = o.D;
  destinationTerm.addProduct(D.negative, D.m, 1, 1, D.e);
  if (o.eq.destination == Factor::OneMinusSrcAlpha) destinationTerm.addProduct(!D.negative, D.m, o.A.m, 1, D.e + o.A.e);
  const std::uint32_t t1 = sourceTerm.round(f, rounding_, subKey(key, 0));
  const std::uint32_t t2 = destinationTerm.round(f, rounding_, subKey(key, 1));
  if (f.family != FormatFamily::Minifloat) return std::uint32_t(std::min<std::uint64_t>(f.codeMask(), std::uint64_t(t1) + t2));
  NumberFormat saturating = f;
  saturating.saturate = true;
  // An infinite term (a non-saturating format overflowed): IEEE addition, then saturation.
  if (!f.isFinite(t1) || !f.isFinite(t2)) return saturating.encode(f.decode(t1) + f.decode(t2), rounding_, subKey(key, 2));
  const Dyadic a = scaled(f, t1), b = scaled(f, t2);
  ExactSum total;
  total.addProduct(a.negative, a.m, 1, 1, a.e);
  total.addProduct(b.negative, b.m, 1, 1, b.e);
  return total.round(saturating, rounding_, subKey(key, 2));
}

std::uint32_t BlendUnit::blendLavapipe(int c, float s, float sa, std::uint32_t d, std::uint32_t da) const {
  const NumberFormat& f = formats_[c];
  const Equation eq = equation(c);
  if (f.family == FormatFamily::Unorm) {
    const int n = f.unormBits;
    const std::uint32_t M = f.codeMask();
    // Fragment outputs enter the blend as unorm codes: fl32(clamp(x) * M), rounded to nearest even.
    auto toUnorm = [&](float x) { return std::uint32_t(std::nearbyint(std::clamp(x, 0.0f, 1.0f) * float(M))); };
    const std::uint32_t source = toUnorm(s), alpha = toUnorm(sa);
    std::uint32_t fs = M, fd = M;
    if (eq.source == Factor::SrcAlpha) fs = alpha;
    if (eq.source == Factor::OneMinusDstAlpha) fs = M - da;
    if (eq.destination == Factor::OneMinusSrcAlpha) fd = M - alpha;
    return std::min(M, lavapipeUnormMultiply(source, fs, n) + lavapipeUnormMultiply(d, fd, n));
  }
  // rgba16f and rgba32f: float32 terms, no FMA (hwmodel is built with -ffp-contract=off).
  const float D = float(f.decode(d)), Da = float(formats_[3].decode(da));
  float fs = 1.0f, fd = 1.0f;
  if (eq.source == Factor::SrcAlpha) fs = sa;
  if (eq.source == Factor::OneMinusDstAlpha) fs = 1.0f - Da;
  if (eq.destination == Factor::OneMinusSrcAlpha) fd = 1.0f - sa;
  const float sourceTerm = s * fs, destinationTerm = D * fd;
  const float result = sourceTerm + destinationTerm;
  const Rounding store{f == binary16Format() ? RoundingMode::TowardZero : RoundingMode::NearestEven, 0};
  return f.encode(double(result), store);
}

std::uint32_t BlendUnit::blendInDouble(int c, float s, float sa, std::uint32_t d, std::uint32_t da,
                                       std::uint64_t key) const {
  // Infinities or NaN stored in a non-saturating minifloat: IEEE arithmetic decides.
  const NumberFormat& f = formats_[c];
  const Equation eq = equation(c);
  const double D = f.decode(d), Da = formats_[3].decode(da);
  double fs = 1.0, fd = 1.0;
  if (eq.source == Factor::SrcAlpha) fs = sa;
  if (eq.source == Factor::OneMinusDstAlpha) fs = 1.0 - Da;
  if (eq.destination == Factor::OneMinusSrcAlpha) fd = 1.0 - sa;
  return f.encode(double(s) * fs + D * fd, rounding_, key);
}

}  // namespace psplat::hw

#include "hwmodel/number_format.h"

#include <bit>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include <psplat/scene.h>
#include "model/error.h"

namespace psplat::hw {
namespace {

using u128 = unsigned __int128;

int bitLength(u128 v) {
  const std::uint64_t hi = std::uint64_t(v >> 64), lo = std::uint64_t(v);
  return hi ? 128 - std::countl_zero(hi) : 64 - std::countl_zero(lo);
}

int bias(const NumberFormat& f) { return (1 << (f.exponentBits - 1)) - 1; }
int minNormalExponent(const NumberFormat& f) { return 1 - bias(f); }

// Whether `mode` moves a value of this sign toward zero: overflow then gives the largest finite
// value rather than Inf (IEEE 754, 7.4).
bool roundsTowardZero(RoundingMode mode, bool negative) {
  return mode == RoundingMode::TowardZero || (mode == RoundingMode::TowardPositive && negative) ||
         (mode == RoundingMode::TowardNegative && !negative);
}

// Round-up decision for a value n + F, F in [0, 1) given as its top 64 bits plus a sticky bit.
bool roundUp(const Rounding& r, bool negative, bool nOdd, std::uint64_t frac64, bool sticky, std::uint64_t key) {
  constexpr std::uint64_t half = std::uint64_t(1) << 63;
  const bool nonzero = frac64 != 0 || sticky;
  switch (r.mode) {
    case RoundingMode::NearestEven:
      return frac64 > half || (frac64 == half && (sticky || nOdd));
    case RoundingMode::NearestAway: return frac64 >= half;
    case RoundingMode::TowardZero: return false;
    case RoundingMode::TowardPositive: return nonzero && !negative;
    case RoundingMode::TowardNegative: return nonzero && negative;
    case RoundingMode::Stochastic: {
      const std::uint64_t draw = stochasticBits(r.seed, key);
      return draw < frac64 || (draw == frac64 && sticky);
    }
  }
  return false;
}

[[noreturn]] void formatError(const std::string& what, const std::string& text, const std::string& why) {
  throw Error(what + " \"" + text + "\" is not a number format: " + why);
}

// Parse a non-negative decimal integer occupying all of `s`; -1 if it is not one.
int parseCount(const std::string& s) {
  if (s.empty() || s.size() > 3) return -1;
  for (char c : s)
    if (c < '0' || c > '9') return -1;
  return std::atoi(s.c_str());
}

}  // namespace

std::uint64_t stochasticBits(std::uint64_t seed, std::uint64_t key) {
  std::uint64_t z = seed * 0x9E3779B97F4A7C15ull + key + 0x632BE59BD9B4E019ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

Rounding parseRounding(const std::string& text, const std::string& what) {
  static const std::pair<const char*, RoundingMode> names[] = {
      {"nearest-even", RoundingMode::NearestEven},     {"nearest-away", RoundingMode::NearestAway},
      {"toward-zero", RoundingMode::TowardZero},       {"toward-positive", RoundingMode::TowardPositive},
      {"toward-negative", RoundingMode::TowardNegative}, {"stochastic", RoundingMode::Stochastic}};
  std::string name = text, seed;
  if (const auto colon = text.find(':'); colon != std::string::npos) {
    name = text.substr(0, colon);
    seed = text.substr(colon + 1);
  }
  for (const auto& [n, mode] : names) {
    if (name != n) continue;
    Rounding r{mode, 0};
    if (!seed.empty() || text.find(':') != std::string::npos) {
      char* end = nullptr;
      r.seed = std::strtoull(seed.c_str(), &end, 10);
      if (mode != RoundingMode::Stochastic || seed.empty() || *end != '\0' || seed[0] == '-')
        throw Error(what + " \"" + text + "\": only stochastic takes a seed, written stochastic:N with N a whole number");
    }
    return r;
  }
  throw Error(what + " \"" + text + "\" is not a rounding mode; known: nearest-even, nearest-away, toward-zero, "
              "toward-positive, toward-negative, stochastic[:SEED]");
}

std::string toString(const Rounding& r) {
  switch (r.mode) {
    case RoundingMode::NearestEven: return "nearest-even";
    case RoundingMode::NearestAway: return "nearest-away";
    case RoundingMode::TowardZero: return "toward-zero";
    case RoundingMode::TowardPositive: return "toward-positive";
    case RoundingMode::TowardNegative: return "toward-negative";
    case RoundingMode::Stochastic: return "stochastic:" + std::to_string(r.seed);
  }
  return "?";
}

NumberFormat unormFormat(int bits) {
  if (bits < 1 || bits > 32)
    throw Error("unorm" + std::to_string(bits) + " is impossible: unorm takes 1 to 32 bits");
  NumberFormat f;
  f.family = FormatFamily::Unorm;
  f.unormBits = bits;
  return f;
}

NumberFormat fixedFormat(int intBits, int fracBits) {
  const std::string name = "fixed" + std::to_string(intBits) + "." + std::to_string(fracBits);
  if (intBits < 0 || fracBits < 0 || intBits + fracBits < 1 || intBits + fracBits > 32)
    throw Error(name + " is impossible: integer plus fraction bits must be 1 to 32");
  NumberFormat f;
  f.family = FormatFamily::Fixed;
  f.intBits = intBits;
  f.fracBits = fracBits;
  return f;
}

NumberFormat minifloatFormat(int exponentBits, int mantissaBits, bool subnormals, bool saturate) {
  const std::string name = "e" + std::to_string(exponentBits) + "m" + std::to_string(mantissaBits);
  if (exponentBits < 2 || exponentBits > 8)
    throw Error(name + " is impossible: a minifloat takes 2 to 8 exponent bits (8 is binary32's range)");
  if (mantissaBits < 1 || mantissaBits > 23)
    throw Error(name + " is impossible: a minifloat takes 1 to 23 mantissa bits (23 is binary32's)");
  NumberFormat f;
  f.family = FormatFamily::Minifloat;
  f.exponentBits = exponentBits;
  f.mantissaBits = mantissaBits;
  f.subnormals = subnormals;
  f.saturate = saturate;
  return f;
}

NumberFormat binary16Format() { return minifloatFormat(5, 10, true, false); }
NumberFormat binary32Format() { return minifloatFormat(8, 23, true, false); }

NumberFormat parseNumberFormat(const std::string& text, const std::string& what) {
  const std::string known = "; formats are unormN, fixedI.F, eXmY[-ftz][-sat], fp16, bf16 and fp32";
  if (text.empty()) formatError(what, text, "the name is empty" + known);
  try {
    if (text.rfind("unorm", 0) == 0) {
      std::string n = text.substr(5);
      if (n.size() >= 2 && n.front() == '(' && n.back() == ')') n = n.substr(1, n.size() - 2);
      const int bits = parseCount(n);
      if (bits < 0) formatError(what, text, "unorm must be followed by its bit count, as in unorm8 or unorm(12)");
      return unormFormat(bits);
    }
    if (text.rfind("fixed", 0) == 0) {
      const std::string rest = text.substr(5);
      const auto dot = rest.find('.');
      const int i = dot == std::string::npos ? -1 : parseCount(rest.substr(0, dot));
      const int f = dot == std::string::npos ? -1 : parseCount(rest.substr(dot + 1));
      if (i < 0 || f < 0)
        formatError(what, text, "fixed must be followed by integer and fraction bits, as in fixed1.15");
      return fixedFormat(i, f);
    }
    // Minifloats: a base name, then modifiers.
    std::string base = text;
    bool ftz = false, sat = false;
    for (;;) {
      const auto dash = base.rfind('-');
      if (dash == std::string::npos) break;
      const std::string mod = base.substr(dash + 1);
      if (mod == "ftz" && !ftz) ftz = true;
      else if (mod == "sat" && !sat) sat = true;
      else formatError(what, text, "\"-" + mod + "\" is not a modifier; minifloats take -ftz (no subnormals) and -sat (saturate)");
      base = base.substr(0, dash);
    }
    int e = -1, m = -1;
    if (base == "fp16" || base == "binary16" || base == "half") e = 5, m = 10;
    else if (base == "fp32" || base == "binary32" || base == "float") e = 8, m = 23;
    else if (base == "bf16") e = 8, m = 7;
    else if (base.size() >= 4 && base[0] == 'e' && base.find('m') != std::string::npos) {
      const auto mpos = base.find('m');
      e = parseCount(base.substr(1, mpos - 1));
      m = parseCount(base.substr(mpos + 1));
      if (e < 0 || m < 0) formatError(what, text, "a minifloat is written eXmY with X exponent and Y mantissa bits, as in e5m6");
    } else {
      formatError(what, text, "the name is not known" + known);
    }
    return minifloatFormat(e, m, !ftz, sat);
  } catch (const Error& error) {
    const std::string why = error.what();
    if (why.rfind(what, 0) == 0) throw;
    formatError(what, text, why.substr(why.find("is impossible: ") + 15));
  }
}

int NumberFormat::bits() const {
  switch (family) {
    case FormatFamily::Unorm: return unormBits;
    case FormatFamily::Fixed: return intBits + fracBits;
    case FormatFamily::Minifloat: return 1 + exponentBits + mantissaBits;
  }
  return 0;
}

std::uint32_t NumberFormat::codeMask() const { return std::uint32_t((std::uint64_t(1) << bits()) - 1); }

std::string NumberFormat::name() const {
  switch (family) {
    case FormatFamily::Unorm: return "unorm" + std::to_string(unormBits);
    case FormatFamily::Fixed: return "fixed" + std::to_string(intBits) + "." + std::to_string(fracBits);
    case FormatFamily::Minifloat: {
      std::string n;
      if (exponentBits == 5 && mantissaBits == 10) n = "fp16";
      else if (exponentBits == 8 && mantissaBits == 23) n = "fp32";
      else if (exponentBits == 8 && mantissaBits == 7) n = "bf16";
      else n = "e" + std::to_string(exponentBits) + "m" + std::to_string(mantissaBits);
      return n + (subnormals ? "" : "-ftz") + (saturate ? "-sat" : "");
    }
  }
  return "?";
}

std::uint64_t NumberFormat::codeScale() const {
  return family == FormatFamily::Unorm ? (std::uint64_t(1) << unormBits) - 1 : 1;
}

std::uint32_t NumberFormat::maxFiniteCode() const {
  if (family != FormatFamily::Minifloat) return codeMask();
  return std::uint32_t((((std::uint64_t(1) << exponentBits) - 2) << mantissaBits) |
                       ((std::uint64_t(1) << mantissaBits) - 1));
}

bool NumberFormat::isFinite(std::uint32_t code) const {
  if (family != FormatFamily::Minifloat) return true;
  return ((code >> mantissaBits) & ((1u << exponentBits) - 1)) != (1u << exponentBits) - 1;
}

bool NumberFormat::isCanonical(std::uint32_t code) const {
  if ((code & ~codeMask()) != 0) return false;
  if (family != FormatFamily::Minifloat) return true;
  const std::uint32_t exponent = (code >> mantissaBits) & ((1u << exponentBits) - 1);
  const std::uint32_t mantissa = code & ((1u << mantissaBits) - 1);
  if (exponent == (1u << exponentBits) - 1 && mantissa != 0)
    return mantissa == (1u << (mantissaBits - 1)) && (code >> (bits() - 1)) == 0;  // the quiet NaN
  if (exponent == (1u << exponentBits) - 1) return !saturate;  // a saturating format makes no Inf
  return subnormals || exponent != 0 || mantissa == 0;
}

double NumberFormat::decode(std::uint32_t code) const {
  switch (family) {
    case FormatFamily::Unorm: return double(code) / double(codeScale());
    case FormatFamily::Fixed: return std::ldexp(double(code), -fracBits);
    case FormatFamily::Minifloat: break;
  }
  const bool negative = (code >> (bits() - 1)) & 1;
  const std::uint32_t exponent = (code >> mantissaBits) & ((1u << exponentBits) - 1);
  const std::uint32_t mantissa = code & ((1u << mantissaBits) - 1);
  double v;
  if (exponent == (1u << exponentBits) - 1) v = mantissa ? NAN : INFINITY;
  else if (exponent == 0) v = subnormals ? std::ldexp(double(mantissa), minNormalExponent(*this) - mantissaBits) : 0.0;
  else v = std::ldexp(double(mantissa | (1u << mantissaBits)), int(exponent) - bias(*this) - mantissaBits);
  return negative ? -v : v;
}

void NumberFormat::scaledValue(std::uint32_t code, std::uint64_t& mantissa, int& exponent) const {
  switch (family) {
    case FormatFamily::Unorm: mantissa = code; exponent = 0; return;
    case FormatFamily::Fixed: mantissa = code; exponent = -fracBits; return;
    case FormatFamily::Minifloat: break;
  }
  const std::uint32_t biased = (code >> mantissaBits) & ((1u << exponentBits) - 1);
  mantissa = code & ((1u << mantissaBits) - 1);
  if (biased == 0) {
    if (!subnormals) mantissa = 0;
    exponent = minNormalExponent(*this) - mantissaBits;
  } else {
    mantissa |= std::uint64_t(1) << mantissaBits;
    exponent = int(biased) - bias(*this) - mantissaBits;
  }
}

std::uint32_t NumberFormat::encode(double x, const Rounding& rounding, std::uint64_t key) const {
  if (std::isnan(x)) {
    if (family != FormatFamily::Minifloat) return 0;
    return (((1u << exponentBits) - 1) << mantissaBits) | (1u << (mantissaBits - 1));
  }
  const bool negative = std::signbit(x);
  if (std::isinf(x)) {
    if (family != FormatFamily::Minifloat) return negative ? 0 : maxFiniteCode();
    const std::uint32_t magnitude = saturate ? maxFiniteCode() : (((1u << exponentBits) - 1) << mantissaBits);
    return magnitude | (std::uint32_t(negative) << (bits() - 1));
  }
  int exp = 0;
  const double m = std::frexp(std::abs(x), &exp);  // |x| = m * 2^exp, m in [0.5, 1)
  const std::uint64_t mantissa = std::uint64_t(std::ldexp(m, 53));
  return roundMagnitude(*this, negative, u128(mantissa) * codeScale(), exp - 53, false, rounding, key);
}

std::uint32_t roundMagnitude(const NumberFormat& f, bool negative, u128 mag, int exp, bool sticky,
                             const Rounding& rounding, std::uint64_t key) {
  const bool minifloat = f.family == FormatFamily::Minifloat;
  if (!minifloat && negative) return 0;  // unorm and fixed clamp at zero
  // The exponent of the quantum (the gap between neighbours) where the value lies.
  const int length = bitLength(mag);
  const int leading = exp + length - 1;  // the value lies in [2^leading, 2^(leading+1))
  int quantum;
  bool below = false;  // a minifloat value below the smallest normal
  if (f.family == FormatFamily::Unorm) quantum = 0;
  else if (f.family == FormatFamily::Fixed) quantum = -f.fracBits;
  else {
    const int emin = minNormalExponent(f);
    below = length == 0 || leading < emin;
    quantum = below ? (f.subnormals ? emin - f.mantissaBits : emin) : leading - f.mantissaBits;
  }
  // n = floor(value / 2^quantum), and the fraction left over as 64 bits and a sticky bit.
  const int shift = quantum - exp;
  std::uint64_t n = 0, frac64 = 0;
  bool lost = sticky, overflow = false;
  if (shift <= 0) {
    if (length > 0 && length - shift > 63) overflow = true;
    else n = std::uint64_t(mag) << -shift;
  } else {
    const u128 whole = shift >= 128 ? 0 : mag >> shift;
    if (whole >> 63) overflow = true;
    n = std::uint64_t(whole);
    const u128 rest = shift >= 128 ? mag : mag & ((u128(1) << shift) - 1);
    if (shift <= 64) frac64 = std::uint64_t(rest << (64 - shift));
    else if (shift - 64 < 128) {
      frac64 = std::uint64_t(rest >> (shift - 64));
      lost |= (rest & ((u128(1) << (shift - 64)) - 1)) != 0;
    } else {
      lost |= rest != 0;
    }
  }
  if (!overflow) n += roundUp(rounding, negative, n & 1, frac64, lost, key);

  if (!minifloat) {
    const std::uint64_t max = f.codeMask();
    return overflow || n > max ? std::uint32_t(max) : std::uint32_t(n);
  }
  std::uint64_t code;
  if (below) code = f.subnormals ? n : (n << f.mantissaBits);
  else code = overflow ? ~std::uint64_t(0) : (std::uint64_t(leading - minNormalExponent(f)) << f.mantissaBits) + n;
  if (overflow || code > f.maxFiniteCode()) {
    code = (f.saturate || roundsTowardZero(rounding.mode, negative))
               ? f.maxFiniteCode()
               : (((std::uint64_t(1) << f.exponentBits) - 1) << f.mantissaBits);
  }
  return std::uint32_t(code) | (std::uint32_t(negative) << (f.bits() - 1));
}

}  // namespace psplat::hw

// The blend unit: the fixed-function stage that composites a fragment into the accumulation
// buffer. Each channel has its own number format (8-bit colour with a 16-bit alpha, say), and
// the arithmetic inside the unit is a named policy, because that, not the storage format alone,
// decides which far-field splats survive.
//
// Operators, with S the fragment's output and D the stored value (result = S*Fs + D*Fd):
//   over-premultiplied  S = (c*a, a):  Fs = 1,       Fd = 1 - Sa   (back to front; the engine's)
//   over-straight       S = (c, a):    Fs = Sa (rgb) or 1 (alpha), Fd = 1 - Sa
//   under               S = (c*a, a):  Fs = 1 - Da,  Fd = 1        (front to back)
//   additive            S = (c*a, a):  Fs = 1,       Fd = 1        (X-ray; the engine's xray)
//
// Policies:
//   exact       S*Fs + D*Fd computed exactly (ExactSum), rounded once by the rounding mode.
//   round-each  S*Fs and D*Fd each computed exactly and rounded by the rounding mode, then
//               added with saturation (and, for minifloats, rounded again).
//   lavapipe    Mesa 22.3's llvmpipe blend as measured (docs/hwmodel.md): for unorm8/unorm16,
//               src = RNE(fl32(clamp(S) * M)), mn(x, y) = (t + (t >> n) + 2^(n-1)) >> n with
//               t = x*y, result = min(M, mn(s, Fs) + mn(d, Fd)); for fp16 and fp32 the terms
//               in float32 without FMA, then stored toward zero (fp16) or as is (fp32).
// With a unorm or fixed channel, S and the factors are clamped to the format's range first, as
// Vulkan requires for fixed-point attachments.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "hwmodel/number_format.h"

namespace psplat::hw {

class ExactSum;

enum class BlendOperator { OverPremultiplied, OverStraight, Under, Additive };
enum class ArithmeticPolicy { Exact, RoundEach, Lavapipe };

BlendOperator parseBlendOperator(const std::string& text, const std::string& what);
ArithmeticPolicy parseArithmeticPolicy(const std::string& text, const std::string& what);
const char* toString(BlendOperator);
const char* toString(ArithmeticPolicy);

// Whether the operator's fragment output is premultiplied (c*a, a) or straight (c, a).
bool takesPremultiplied(BlendOperator op);

// Formats of the four channels r, g, b, a.
using ChannelFormats = std::array<NumberFormat, 4>;

// lavapipe 22.3's mn(x, y) for n-bit unorm: the rounded product x*y/(2^n - 1) as its blend
// code computes it (it differs from exact rounding for 24 of the 65,536 8-bit pairs).
inline std::uint32_t lavapipeUnormMultiply(std::uint32_t x, std::uint32_t y, int n) {
  const std::uint64_t t = std::uint64_t(x) * y;
  return std::uint32_t((t + (t >> n) + (std::uint64_t(1) << (n - 1))) >> n);
}

class BlendUnit {
 public:
  // Throws Error with a sentence when the policy cannot serve the formats (lavapipe blends
  // only rgba8, rgba16, rgba16f and rgba32f targets, and rounds its own way).
  BlendUnit(BlendOperator op, ArithmeticPolicy policy, const ChannelFormats& formats, const Rounding& rounding,
            bool roundingGiven = false);

  // Blend one fragment into the stored codes of the channels set in `channelMask` (bit i for
  // channel i). `key` must differ between fragments for stochastic rounding to be
  // independent. Returns true when a stored code changed.
  bool blend(const std::array<float, 4>& src, std::array<std::uint32_t, 4>& dst, std::uint64_t key,
             unsigned channelMask = 0xF) const;

  // One channel of blend(): the new code of channel `c` from its source `s`, the clamped source
  // alpha `sa`, its stored code `d` and the stored alpha code `da`; `channelKey` is
  // key * 4 + c. The general path, which the specialised kernels (blend_kernels.h) fall back to.
  std::uint32_t blendChannel(int c, float s, float sa, std::uint32_t d, std::uint32_t da,
                             std::uint64_t channelKey) const;

  BlendOperator op() const { return op_; }
  ArithmeticPolicy policy() const { return policy_; }
  const ChannelFormats& formats() const { return formats_; }
  const Rounding& rounding() const { return rounding_; }

 private:
  enum class Factor { One, SrcAlpha, OneMinusSrcAlpha, OneMinusDstAlpha };
  struct Equation {
    Factor source, destination;
  };
  Equation equation(int channel) const;
  // The exact operands of channel c's blend (blend_unit.cpp), and its source term S*Fs in code
  // units added to `sum`. With Fs = 1 - Da, no dyadic rational for a unorm alpha, the term is
  // added times Ca, the alpha's code scale, which it returns for the caller to divide by (else 1).
  struct Operands;
  Operands operands(int c, float s, float sa, std::uint32_t d) const;
  std::uint64_t addSourceTerm(ExactSum& sum, const Operands& o, std::uint32_t da) const;
  std::uint32_t blendExact(int c, float s, float sa, std::uint32_t d, std::uint32_t da, std::uint64_t key) const;
  std::uint32_t blendRoundEach(int c, float s, float sa, std::uint32_t d, std::uint32_t da, std::uint64_t key) const;
  std::uint32_t blendLavapipe(int c, float s, float sa, std::uint32_t d, std::uint32_t da) const;
  std::uint32_t blendInDouble(int c, float s, float sa, std::uint32_t d, std::uint32_t da, std::uint64_t key) const;

  BlendOperator op_;
  ArithmeticPolicy policy_;
  ChannelFormats formats_;
  Rounding rounding_;
};

}  // namespace psplat::hw

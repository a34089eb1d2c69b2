// Specialised blend kernels: the blend unit's arithmetic for one policy and operator, chosen once
// per simulation instead of once per fragment, with BlendUnit's results bit for bit.
//
// Each kernel blends one fragment into a pixel's four stored codes. It has a fast path for the
// common case and hands anything else (non-finite values, negative sources or stored values,
// terms too far apart, fixed-point channels) to BlendUnit::blendChannel,
// the general path, channel by channel:
//   exact     S*Fs + D*Fd is formed exactly in a 128-bit integer window when its terms span at
//             most 125 bits (BlendUnit uses a 768-bit ExactSum for every blend), and rounded by
//             the same rounding core, roundMagnitude, whose result depends only on the value:
//             the same exact value gives the same code, whatever its representation. Unorm
//             channels rounded to nearest even are rounded inline (the same rule, written out).
//   lavapipe  unorm8 and unorm16: the measured integer arithmetic, with the fragment's values
//             converted to codes by round-to-nearest-even without a libm call.
// Colour channels the ChannelPlan marks as copies are not computed; their codes are copied from
// the channel they equal.
// tests/hwmodel/blend_kernels_test.cpp compares every kernel with BlendUnit::blend.
//
// This header holds the general and lavapipe kernels and brings in the rest: the exact kernel
// (exact_blender.h), its exact arithmetic (exact_window.h), and what every kernel shares
// (blend_plan.h: the channel plan, the operator's factors, the fragment's output).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include <glm/glm.hpp>

#include "hwmodel/blend_plan.h"
#include "hwmodel/blend_unit.h"
#include "hwmodel/exact_blender.h"

namespace psplat::hw::kernels {

// Every fragment through BlendUnit::blend: the general path, for any policy, operator and format.
class GeneralBlender {
 public:
  GeneralBlender(const BlendUnit& unit, const ChannelPlan& plan) : unit_(unit), plan_(plan), mask_(plan.mask()) {}
  bool operator()(std::uint32_t* codes, const glm::vec4& colorAlpha, float alpha, std::uint64_t key) const {
    const std::array<float, 4> src = takesPremultiplied(unit_.op()) ? fragmentOutput<true>(colorAlpha, alpha)
                                                                    : fragmentOutput<false>(colorAlpha, alpha);
    std::array<std::uint32_t, 4> dst;
    std::copy_n(codes, 4, dst.begin());
    const bool changed = unit_.blend(src, dst, key, mask_);
    for (int c = 0; c < 4; ++c) codes[c] = dst[plan_.copyOf[c]];
    return changed;
  }

 private:
  const BlendUnit& unit_;
  ChannelPlan plan_;
  unsigned mask_;
};

// lavapipe's unorm8 / unorm16 blend (BlendUnit::blendLavapipe) for N-bit channels, every channel
// the same format.
template <BlendOperator Op, int N>
class LavapipeUnormBlender {
 public:
  LavapipeUnormBlender(const BlendUnit& unit, const ChannelPlan& plan) : unit_(unit), plan_(plan) {}

  [[gnu::always_inline]] bool operator()(std::uint32_t* __restrict codes, const glm::vec4& colorAlpha, float alpha,
                                         std::uint64_t key) const {
    const std::array<float, 4> src = fragmentOutput<Op != BlendOperator::OverStraight>(colorAlpha, alpha);
    const float sa = std::clamp(src[3], 0.0f, 1.0f);
    const bool alphaFinite = std::isfinite(sa);
    const std::uint32_t a = alphaFinite ? toUnorm(sa) : 0, da = codes[3];
    bool changed = false;
    // Each computed channel reads only its own stored code and the alpha read above, so each
    // can be written at once.
    for (int i = 0; i < plan_.count; ++i) {
      const int c = plan_.computed[i];
      const std::uint32_t d = codes[c];
      std::uint32_t result;
      if (!alphaFinite || !std::isfinite(src[c])) [[unlikely]] {
        result = unit_.blendChannel(c, src[c], sa, d, da, key * 4 + std::uint64_t(c));
      } else {
        std::uint32_t fs = kMax, fd = kMax;
        if (sourceFactor<Op>(c) == Factor::SrcAlpha) fs = a;
        if (sourceFactor<Op>(c) == Factor::OneMinusDstAlpha) fs = kMax - da;
        if (destinationFactor<Op>() == Factor::OneMinusSrcAlpha) fd = kMax - a;
        result = std::min(kMax, lavapipeUnormMultiply(toUnorm(src[c]), fs, N) + lavapipeUnormMultiply(d, fd, N));
      }
      changed |= result != d;
      codes[c] = result;
    }
    plan_.copy(codes);
    return changed;
  }

 private:
  static constexpr std::uint32_t kMax = (std::uint32_t(1) << N) - 1;

  // RNE(fl32(clamp(x, 0, 1) * M)) as std::nearbyint gives it in the default rounding mode: below
  // 2^23, adding 2^23 rounds to an integer by the current (nearest-even) mode and subtracting it
  // back is exact.
  static std::uint32_t toUnorm(float x) {
    const float scaled = std::clamp(x, 0.0f, 1.0f) * float(kMax);
    const float rounded = (scaled + 0x1p23f) - 0x1p23f;
    return std::uint32_t(rounded);
  }

  const BlendUnit& unit_;
  ChannelPlan plan_;
};

}  // namespace psplat::hw::kernels

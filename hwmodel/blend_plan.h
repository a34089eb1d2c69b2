// What every specialised blend kernel (blend_kernels.h) shares: the plan of which channels a
// fragment computes and which it copies, the operator's factors at compile time, and the
// fragment's output as the splat unit hands it to the blend unit.
#pragma once

#include <array>
#include <cstdint>

#include <glm/glm.hpp>

#include "hwmodel/blend_unit.h"

namespace psplat::hw::kernels {

// Which channels a fragment computes, and for each channel the computed one whose code it takes.
struct ChannelPlan {
  int computed[4] = {0, 1, 2, 3};
  int count = 4;
  int copyOf[4] = {0, 1, 2, 3};
  int copies = 0, copyTo[4] = {}, copyFrom[4] = {};  // the channels that are copies, and of which

  // The plan for copyOf[c] (c itself when computed; a computed channel otherwise).
  static ChannelPlan from(const int (&copyOf)[4]) {
    ChannelPlan plan;
    plan.count = 0;
    for (int c = 0; c < 4; ++c) {
      plan.copyOf[c] = copyOf[c];
      if (copyOf[c] == c) plan.computed[plan.count++] = c;
      else plan.copyTo[plan.copies] = c, plan.copyFrom[plan.copies++] = copyOf[c];
    }
    return plan;
  }
  unsigned mask() const {
    unsigned m = 0;
    for (int i = 0; i < count; ++i) m |= 1u << computed[i];
    return m;
  }
  // Give the copies their channels' new codes.
  void copy(std::uint32_t* codes) const {
    for (int i = 0; i < copies; ++i) codes[copyTo[i]] = codes[copyFrom[i]];
  }
};

// The operator's factors (BlendUnit::equation) at compile time.
enum class Factor { One, SrcAlpha, OneMinusSrcAlpha, OneMinusDstAlpha };
template <BlendOperator Op>
constexpr Factor sourceFactor(int c) {
  if constexpr (Op == BlendOperator::OverStraight) return c == 3 ? Factor::One : Factor::SrcAlpha;
  else if constexpr (Op == BlendOperator::Under) return Factor::OneMinusDstAlpha;
  else return Factor::One;
}
template <BlendOperator Op>
constexpr Factor destinationFactor() {
  if constexpr (Op == BlendOperator::OverPremultiplied || Op == BlendOperator::OverStraight)
    return Factor::OneMinusSrcAlpha;
  else return Factor::One;
}

// The fragment's output (c a, a) or (c, a), as the splat unit hands it to BlendUnit::blend.
template <bool Premultiplied>
inline std::array<float, 4> fragmentOutput(const glm::vec4& colorAlpha, float alpha) {
  std::array<float, 4> src;
  for (int c = 0; c < 3; ++c) src[c] = Premultiplied ? colorAlpha[c] * alpha : colorAlpha[c];
  src[3] = alpha;
  return src;
}

}  // namespace psplat::hw::kernels

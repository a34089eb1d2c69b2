// The specialised blend kernels (hwmodel/blend_kernels.h) against BlendUnit::blend, the general
// path, fragment by fragment: every code and every "changed" answer must agree, for every
// operator each kernel serves (`under` included), unorm formats of 1 to 32 bits, minifloats with and without
// subnormals and saturation, mixed colour and alpha formats, every rounding mode, and sources,
// alphas and stored codes drawn to reach the edges: 0, 1, -0, values above 1 and below 0, alphas
// down to 1e-12, Inf and NaN, stored Inf and NaN. The fast suite draws a few hundred fragments
// per case; PSPLAT_EXHAUSTIVE (ctest -L exhaustive) draws 50 times as many.
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "hwmodel/blend_kernels.h"

namespace psplat::hw {
namespace {

// The two builds' tests need their own names: ctest labels tests by name.
#ifdef PSPLAT_EXHAUSTIVE
constexpr int kFragments = 20000;
#define PSPLAT_KERNELS_SUITE BlendKernelsExhaustive
#else
constexpr int kFragments = 400;
#define PSPLAT_KERNELS_SUITE BlendKernels
#endif

class Draws {
 public:
  explicit Draws(unsigned seed) : random_(seed) {}
  double unit() { return std::uniform_real_distribution<double>(0.0, 1.0)(random_); }
  std::uint32_t bits() { return std::uint32_t(random_()); }

  // A colour: mostly in [0, 1], with the edges.
  float color() {
    const double p = unit();
    if (p < 0.15) return 1.0f;
    if (p < 0.25) return 0.0f;
    if (p < 0.27) return -0.0f;
    if (p < 0.30) return float(1.0 + unit());
    if (p < 0.32) return float(-unit());
    if (p < 0.33) return INFINITY;
    if (p < 0.335) return NAN;
    return float(unit());
  }
  // A fragment's alpha: from 1 down to 1e-12, with the edges.
  float alpha() {
    const double p = unit();
    if (p < 0.05) return 1.0f;
    if (p < 0.08) return 0.0f;
    if (p < 0.10) return float(1.0 + unit());
    if (p < 0.11) return float(-unit());
    if (p < 0.112) return NAN;
    if (p < 0.4) return float(unit());
    return float(std::pow(10.0, -12.0 * unit()));
  }
  // A stored code: one that a blend could have left, or any canonical code (Inf and NaN
  // included where the format has them).
  std::uint32_t code(const NumberFormat& f) {
    if (unit() < 0.5) return f.encode(unit() < 0.3 ? std::pow(10.0, -12.0 * unit()) : unit(), Rounding{});
    for (;;) {
      const std::uint32_t c = bits() & f.codeMask();
      if (f.isCanonical(c)) return c;
    }
  }

 private:
  std::mt19937_64 random_;
};

// Blend kFragments random fragments with `Kernel` and with the general path; every code and
// every "changed" must agree.
template <class Kernel>
void compareWithGeneral(const BlendUnit& unit, unsigned seed) {
  const kernels::ChannelPlan plan;  // every channel computed
  const Kernel kernel(unit, plan);
  const kernels::GeneralBlender general(unit, plan);
  Draws draws(seed);
  const ChannelFormats& f = unit.formats();
  for (int i = 0; i < kFragments; ++i) {
    const glm::vec4 colorAlpha(draws.color(), draws.color(), draws.color(), draws.alpha());
    const float alpha = draws.unit() < 0.5 ? colorAlpha.a : draws.alpha();
    std::uint32_t a[4], b[4];
    for (int c = 0; c < 4; ++c) a[c] = b[c] = draws.code(f[c]);
    const std::uint32_t before[4] = {a[0], a[1], a[2], a[3]};
    const std::uint64_t key = (std::uint64_t(draws.bits()) << 32) | draws.bits();
    // The general path refuses some impossible inputs (a NaN alpha with over-straight) with an
    // exception; the kernel must then refuse them too.
    bool changedA = false, changedB = false, threwA = false, threwB = false;
    try {
      changedA = kernel(a, colorAlpha, alpha, key);
    } catch (const std::logic_error&) {
      threwA = true;
    }
    try {
      changedB = general(b, colorAlpha, alpha, key);
    } catch (const std::logic_error&) {
      threwB = true;
    }
    ASSERT_EQ(threwA, threwB) << "alpha " << alpha;
    if (threwA) continue;
    for (int c = 0; c < 4; ++c)
      ASSERT_EQ(a[c], b[c]) << "channel " << c << " of " << f[c].name() << " (alpha " << f[3].name() << "), "
                            << toString(unit.op()) << ", " << toString(unit.policy()) << ", "
                            << toString(unit.rounding()) << ": colour " << colorAlpha[c] << " alpha " << alpha
                            << " stored " << before[c] << " stored alpha " << before[3];
    ASSERT_EQ(changedA, changedB);
  }
}

std::vector<ChannelFormats> exactCases() {
  std::vector<ChannelFormats> cases;
  auto all = [](const NumberFormat& f) { return ChannelFormats{f, f, f, f}; };
  for (int bits = 1; bits <= 32; ++bits) cases.push_back(all(unormFormat(bits)));
  for (int e : {2, 3, 4, 5, 6, 8})
    for (int m : {1, 2, 3, 7, 10, 12, 23})
      for (bool subnormals : {true, false})
        for (bool saturate : {true, false}) cases.push_back(all(minifloatFormat(e, m, subnormals, saturate)));
  const NumberFormat u8 = unormFormat(8), u16 = unormFormat(16), e5m6 = parseNumberFormat("e5m6-sat", "test");
  const NumberFormat e4m3 = parseNumberFormat("e4m3", "test"), fixed = parseNumberFormat("fixed1.15", "test");
  cases.push_back({u8, u8, u8, e5m6});
  cases.push_back({e5m6, e5m6, e5m6, u16});
  cases.push_back({e4m3, e4m3, e4m3, binary16Format()});
  cases.push_back({fixed, fixed, fixed, u16});
  cases.push_back({u8, u8, u8, fixed});
  return cases;
}

TEST(PSPLAT_KERNELS_SUITE, ExactMatchesTheGeneralPathForEveryOperatorFormatAndRoundingMode) {
  const Rounding roundings[] = {{RoundingMode::NearestEven, 0},    {RoundingMode::NearestAway, 0},
                                {RoundingMode::TowardZero, 0},     {RoundingMode::TowardPositive, 0},
                                {RoundingMode::TowardNegative, 0}, {RoundingMode::Stochastic, 7}};
  unsigned seed = 1;
  for (const ChannelFormats& formats : exactCases())
    for (const Rounding& rounding : roundings) {
      using Op = BlendOperator;
      compareWithGeneral<kernels::ExactBlender<Op::OverPremultiplied>>(
          BlendUnit(Op::OverPremultiplied, ArithmeticPolicy::Exact, formats, rounding), seed++);
      compareWithGeneral<kernels::ExactBlender<Op::Additive>>(
          BlendUnit(Op::Additive, ArithmeticPolicy::Exact, formats, rounding), seed++);
      compareWithGeneral<kernels::ExactBlender<Op::OverStraight>>(
          BlendUnit(Op::OverStraight, ArithmeticPolicy::Exact, formats, rounding), seed++);
      compareWithGeneral<kernels::ExactBlender<Op::Under>>(
          BlendUnit(Op::Under, ArithmeticPolicy::Exact, formats, rounding), seed++);
      if (HasFatalFailure()) return;
    }
}

TEST(PSPLAT_KERNELS_SUITE, LavapipeUnormMatchesTheGeneralPath) {
  unsigned seed = 1000;
  for (int bits : {8, 16}) {
    const NumberFormat f = unormFormat(bits);
    const ChannelFormats formats{f, f, f, f};
    using Op = BlendOperator;
    for (int repeat = 0; repeat < 10; ++repeat) {
      const BlendUnit over(Op::OverPremultiplied, ArithmeticPolicy::Lavapipe, formats, Rounding{});
      const BlendUnit additive(Op::Additive, ArithmeticPolicy::Lavapipe, formats, Rounding{});
      if (bits == 8) {
        compareWithGeneral<kernels::LavapipeUnormBlender<Op::OverPremultiplied, 8>>(over, seed++);
        compareWithGeneral<kernels::LavapipeUnormBlender<Op::Additive, 8>>(additive, seed++);
      } else {
        compareWithGeneral<kernels::LavapipeUnormBlender<Op::OverPremultiplied, 16>>(over, seed++);
        compareWithGeneral<kernels::LavapipeUnormBlender<Op::Additive, 16>>(additive, seed++);
      }
      if (HasFatalFailure()) return;
    }
  }
}

TEST(PSPLAT_KERNELS_SUITE, CopiedChannelsTakeTheCodeOfTheChannelTheyCopy) {
  const NumberFormat f = unormFormat(10);
  const BlendUnit unit(BlendOperator::OverPremultiplied, ArithmeticPolicy::Exact, {f, f, f, f}, Rounding{});
  const kernels::ChannelPlan plan = kernels::ChannelPlan::from({3, 1, 1, 3});
  EXPECT_EQ(plan.count, 2);
  const kernels::ExactBlender<BlendOperator::OverPremultiplied> kernel(unit, plan);
  const kernels::GeneralBlender general(unit, plan);
  std::uint32_t a[4] = {100, 200, 200, 100}, b[4] = {100, 200, 200, 100};
  // Red 1 (a copy of alpha), green and blue 0.25 (blue a copy of green).
  const glm::vec4 colorAlpha(1.0f, 0.25f, 0.25f, 0.6f);
  EXPECT_TRUE(kernel(a, colorAlpha, 0.3f, 5));
  EXPECT_TRUE(general(b, colorAlpha, 0.3f, 5));
  for (int c = 0; c < 4; ++c) EXPECT_EQ(a[c], b[c]) << c;
  EXPECT_EQ(a[0], a[3]);
  EXPECT_EQ(a[1], a[2]);
}

}  // namespace
}  // namespace psplat::hw

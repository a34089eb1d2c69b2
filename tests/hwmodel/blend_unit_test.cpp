// The blend unit: lavapipe's unorm product, each policy against exact rational arithmetic for
// every operator and mixed channel formats, and the sentences that refuse impossible setups.
#include <gtest/gtest.h>

#include <random>

#include "exact_reference.h"
#include "hwmodel/blend_unit.h"
#include <psplat/scene.h>
#include "model/error.h"

namespace psplat::hw {
namespace {

TEST(LavapipeUnormMultiply, DiffersFromExactRoundingFor24Of65536BytePairs) {
  int differ = 0;
  for (std::uint32_t x = 0; x < 256; ++x)
    for (std::uint32_t y = 0; y < 256; ++y) {
      const std::uint32_t exact = (x * y * 2 + 255) / 510;  // round(x*y/255), ties up (none occur)
      differ += lavapipeUnormMultiply(x, y, 8) != exact;
    }
  EXPECT_EQ(differ, 24);
}

TEST(LavapipeUnormMultiply, MultiplyingByOneIsExact) {
  for (std::uint32_t x = 0; x < 256; ++x) EXPECT_EQ(lavapipeUnormMultiply(x, 255, 8), x);
  for (std::uint32_t x = 0; x < 65536; ++x) ASSERT_EQ(lavapipeUnormMultiply(x, 65535, 16), x);
}

// The terms S*Fs and D*Fd as exact rationals, with unorm and fixed sources clamped as Vulkan does.
std::pair<mpq_class, mpq_class> exactTerms(BlendOperator op, const ChannelFormats& formats, int c,
                                           const std::array<float, 4>& src, const std::array<std::uint32_t, 4>& dst) {
  const NumberFormat& f = formats[c];
  double s = src[c];
  if (f.family != FormatFamily::Minifloat) s = std::clamp(s, 0.0, f.maxFinite());
  const mpq_class S(s), Sa(double(std::clamp(src[3], 0.0f, 1.0f)));
  const mpq_class D = test::exactValue(f, dst[c]), Da = test::exactValue(formats[3], dst[3]);
  switch (op) {
    case BlendOperator::OverPremultiplied: return {S, D * (1 - Sa)};
    case BlendOperator::OverStraight: return {c == 3 ? S : S * Sa, D * (1 - Sa)};
    case BlendOperator::Under: return {S * (1 - Da), D};
    case BlendOperator::Additive: return {S, D};
  }
  return {0, 0};
}

struct PolicyCase {
  const char* color;
  const char* alpha;
};

class BlendAgainstExact : public ::testing::TestWithParam<PolicyCase> {};

TEST_P(BlendAgainstExact, ExactRoundsOnceAndRoundEachRoundsEachProduct) {
  const NumberFormat fc = parseNumberFormat(GetParam().color, "test"), fa = parseNumberFormat(GetParam().alpha, "test");
  const ChannelFormats formats{fc, fc, fc, fa};
  const test::Ladder lc = test::ladder(fc), la = test::ladder(fa);
  NumberFormat saturatingColor = fc, saturatingAlpha = fa;
  saturatingColor.saturate = saturatingAlpha.saturate = true;
  const test::Ladder lcs = test::ladder(saturatingColor), las = test::ladder(saturatingAlpha);
  std::mt19937 random(17);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (BlendOperator op : {BlendOperator::OverPremultiplied, BlendOperator::OverStraight, BlendOperator::Under,
                           BlendOperator::Additive})
    for (RoundingMode mode : {RoundingMode::NearestEven, RoundingMode::TowardZero, RoundingMode::TowardPositive}) {
      const BlendUnit exact(op, ArithmeticPolicy::Exact, formats, {mode, 0});
      const BlendUnit roundEach(op, ArithmeticPolicy::RoundEach, formats, {mode, 0});
      for (int trial = 0; trial < 2000; ++trial) {
        // Fragments from opaque to far-field faint (alpha down to 1e-9), stored values anywhere.
        const float alpha = trial % 3 == 0 ? unit(random) : std::pow(10.0f, -9.0f * unit(random));
        const std::array<float, 4> src{unit(random) * alpha, unit(random) * alpha, 1.3f * alpha, alpha};
        std::array<std::uint32_t, 4> dst;
        for (int c = 0; c < 3; ++c) dst[c] = lc.codes[random() % (lc.codes.size() - 1)];
        dst[3] = la.codes[random() % (la.codes.size() - 1)];
        std::array<std::uint32_t, 4> a = dst, b = dst;
        exact.blend(src, a, trial);
        roundEach.blend(src, b, trial);
        for (int c = 0; c < 4; ++c) {
          const NumberFormat& f = formats[c];
          const test::Ladder& l = c == 3 ? la : lc;
          const auto [sourceTerm, destinationTerm] = exactTerms(op, formats, c, src, dst);
          ASSERT_EQ(a[c], test::roundExact(f, l, sourceTerm + destinationTerm, mode))
              << toString(op) << " channel " << c << " trial " << trial;
          // round-each: both products rounded, then a saturating add (rounded again for minifloats).
          const std::uint32_t t1 = test::roundExact(f, l, sourceTerm, mode), t2 = test::roundExact(f, l, destinationTerm, mode);
          std::uint32_t want;
          if (f.family != FormatFamily::Minifloat) want = std::min<std::uint32_t>(f.codeMask(), t1 + t2);
          else {
            NumberFormat saturating = f;
            saturating.saturate = true;
            if (!f.isFinite(t1) || !f.isFinite(t2)) want = saturating.encode(f.decode(t1) + f.decode(t2), {mode, 0});
            else want = test::roundExact(saturating, c == 3 ? las : lcs, test::exactValue(f, t1) + test::exactValue(f, t2), mode);
          }
          ASSERT_EQ(b[c], want) << toString(op) << " channel " << c << " trial " << trial;
        }
      }
    }
}

INSTANTIATE_TEST_SUITE_P(Formats, BlendAgainstExact,
                         ::testing::Values(PolicyCase{"unorm8", "unorm8"}, PolicyCase{"unorm8", "unorm16"},
                                           PolicyCase{"unorm12", "e5m6"}, PolicyCase{"fp16", "fp16"},
                                           PolicyCase{"e4m3-sat", "unorm10"}, PolicyCase{"fixed1.11", "fixed0.16"}),
                         [](const auto& info) {
                           std::string name = std::string(info.param.color) + "_" + info.param.alpha;
                           std::replace_if(name.begin(), name.end(), [](char ch) { return !std::isalnum(ch); }, '_');
                           return name;
                         });

TEST(LavapipePolicy, StoresHalfTowardZero) {
  // 0.3 lies 0.8 of a step above the half 0x34cc: lavapipe's rgba16f target truncates it where
  // nearest-even would round up.
  const NumberFormat h = binary16Format();
  const BlendUnit lavapipe(BlendOperator::Additive, ArithmeticPolicy::Lavapipe, {h, h, h, h}, {});
  std::array<std::uint32_t, 4> dst{0, 0, 0, 0};
  lavapipe.blend({0.3f, 0.3f, 0.3f, 0.3f}, dst, 0);
  EXPECT_EQ(dst[0], 0x34ccu);
  EXPECT_EQ(h.encode(double(0.3f), {}), 0x34cdu);
}

TEST(LavapipePolicy, RefusesFormatsAndRoundingsLavapipeDoesNotHave) {
  const NumberFormat e = parseNumberFormat("e5m6", "test"), u8 = unormFormat(8), u16 = unormFormat(16);
  try {
    BlendUnit(BlendOperator::OverPremultiplied, ArithmeticPolicy::Lavapipe, {e, e, e, e}, {});
    ADD_FAILURE();
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("must be unorm8, unorm16, fp16 or fp32 alike"), std::string::npos);
    EXPECT_NE(std::string(error.what()).find("e5m6"), std::string::npos);
  }
  EXPECT_THROW(BlendUnit(BlendOperator::OverPremultiplied, ArithmeticPolicy::Lavapipe, {u8, u8, u8, u16}, {}), Error);
  EXPECT_THROW(BlendUnit(BlendOperator::OverPremultiplied, ArithmeticPolicy::Lavapipe, {u8, u8, u8, u8},
                         {RoundingMode::TowardZero, 0}, true),
               Error);
  EXPECT_THROW(parseArithmeticPolicy("fast", "--policy"), Error);
  EXPECT_THROW(parseBlendOperator("atop", "--operator"), Error);
}

}  // namespace
}  // namespace psplat::hw

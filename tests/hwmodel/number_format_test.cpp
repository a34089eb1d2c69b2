// Number formats: the name grammar, its error sentences, bit patterns of known values in every
// rounding mode, and binary16 against Imath's half.
#include <gtest/gtest.h>

#include <Imath/half.h>

#include <bit>
#include <cmath>
#include <random>

#include "hwmodel/number_format.h"
#include <psplat/scene.h>
#include "model/error.h"

namespace psplat::hw {
namespace {

std::uint32_t bits(const char* text) {  // "0'01111'0000000000" -> integer, quotes ignored
  std::uint32_t v = 0;
  for (const char* p = text; *p; ++p)
    if (*p == '0' || *p == '1') v = v * 2 + std::uint32_t(*p - '0');
  return v;
}

const Rounding kNearestEven{RoundingMode::NearestEven, 0};
const Rounding kTowardZero{RoundingMode::TowardZero, 0};
const Rounding kTowardPositive{RoundingMode::TowardPositive, 0};
const Rounding kTowardNegative{RoundingMode::TowardNegative, 0};
const Rounding kNearestAway{RoundingMode::NearestAway, 0};

TEST(FormatGrammar, ParsesEveryFamilyAndPrintsTheCanonicalName) {
  const std::pair<const char*, const char*> cases[] = {
      {"unorm8", "unorm8"},       {"unorm(12)", "unorm12"}, {"fixed1.15", "fixed1.15"}, {"fixed0.16", "fixed0.16"},
      {"e5m6", "e5m6"},           {"e4m3-ftz", "e4m3-ftz"}, {"e5m10-sat", "fp16-sat"},  {"fp16", "fp16"},
      {"binary16", "fp16"},       {"half", "fp16"},         {"fp32", "fp32"},           {"binary32", "fp32"},
      {"bf16", "bf16"},           {"e5m2-sat-ftz", "e5m2-ftz-sat"}};
  for (const auto& [text, name] : cases) EXPECT_EQ(parseNumberFormat(text, "--accum").name(), name) << text;
  EXPECT_EQ(parseNumberFormat("e5m6", "--accum").bits(), 12);
  EXPECT_EQ(parseNumberFormat("fixed1.15", "--accum").bits(), 16);
  EXPECT_EQ(parseNumberFormat("fp32", "--accum"), binary32Format());
}

TEST(FormatGrammar, RefusesBadNamesWithOneSentenceNamingTheTextAndTheFault) {
  const std::pair<const char*, const char*> cases[] = {
      {"unorm40", "--accum \"unorm40\" is not a number format: unorm takes 1 to 32 bits"},
      {"unorm", "unorm must be followed by its bit count"},
      {"unorm0", "unorm takes 1 to 32 bits"},
      {"fixed1", "fixed must be followed by integer and fraction bits"},
      {"fixed20.20", "integer plus fraction bits must be 1 to 32"},
      {"e9m4", "a minifloat takes 2 to 8 exponent bits"},
      {"e5m0", "a minifloat takes 1 to 23 mantissa bits"},
      {"e5mx", "a minifloat is written eXmY"},
      {"fp16-fast", "\"-fast\" is not a modifier"},
      {"int8", "--accum \"int8\" is not a number format: the name is not known"},
      {"", "the name is empty"}};
  for (const auto& [text, message] : cases) {
    try {
      parseNumberFormat(text, "--accum");
      ADD_FAILURE() << text << " was accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    }
  }
}

TEST(RoundingGrammar, ParsesModesAndStochasticSeeds) {
  EXPECT_EQ(parseRounding("toward-zero", "--rounding").mode, RoundingMode::TowardZero);
  const Rounding s = parseRounding("stochastic:42", "--rounding");
  EXPECT_EQ(s.mode, RoundingMode::Stochastic);
  EXPECT_EQ(s.seed, 42u);
  EXPECT_EQ(toString(s), "stochastic:42");
  EXPECT_THROW(parseRounding("nearest", "--rounding"), Error);
  EXPECT_THROW(parseRounding("toward-zero:3", "--rounding"), Error);
  EXPECT_THROW(parseRounding("stochastic:x", "--rounding"), Error);
}

struct BitCase {
  const char* format;
  double value;
  Rounding rounding;
  const char* expected;
};

class BitPatterns : public ::testing::TestWithParam<BitCase> {};

TEST_P(BitPatterns, EncodeGivesTheExpectedCode) {
  const BitCase& c = GetParam();
  const NumberFormat f = parseNumberFormat(c.format, "test");
  EXPECT_EQ(f.encode(c.value, c.rounding), bits(c.expected)) << c.format << " " << c.value << " " << toString(c.rounding);
}

INSTANTIATE_TEST_SUITE_P(
    Known, BitPatterns,
    ::testing::Values(
        // unorm8: 0.5 * 255 = 127.5 is a tie; nearest-even picks 128, toward zero 127.
        BitCase{"unorm8", 0.5, kNearestEven, "1000'0000"}, BitCase{"unorm8", 0.5, kTowardZero, "0111'1111"},
        BitCase{"unorm8", 0.5, kNearestAway, "1000'0000"}, BitCase{"unorm8", 2.4 / 255, kNearestEven, "0000'0010"},
        BitCase{"unorm8", 2.6 / 255, kNearestEven, "0000'0011"}, BitCase{"unorm8", 2.6 / 255, kTowardZero, "0000'0010"},
        // A far-field alpha (k/d)^2 = 1/600 is 0.425 of an 8-bit step: it rounds away.
        BitCase{"unorm8", 1.0 / 600, kNearestEven, "0000'0000"}, BitCase{"unorm8", 1.0 / 600, kTowardPositive, "0000'0001"},
        BitCase{"unorm12", 1.0 / 600, kNearestEven, "0000'0000'0111"},
        BitCase{"unorm8", 1.7, kNearestEven, "1111'1111"}, BitCase{"unorm8", -0.2, kNearestEven, "0000'0000"},
        BitCase{"fixed1.15", 1.0, kNearestEven, "1000'0000'0000'0000"},
        BitCase{"fixed1.15", 0.75, kNearestEven, "0110'0000'0000'0000"},
        BitCase{"fixed1.15", 3.0, kNearestEven, "1111'1111'1111'1111"},
        BitCase{"fp16", 1.0, kNearestEven, "0'01111'0000000000"}, BitCase{"fp16", -2.0, kNearestEven, "1'10000'0000000000"},
        BitCase{"fp16", 65504.0, kNearestEven, "0'11110'1111111111"},
        BitCase{"fp16", 65520.0, kNearestEven, "0'11111'0000000000"},  // halfway to 2^16: Inf
        BitCase{"fp16", 65520.0, kTowardZero, "0'11110'1111111111"},
        BitCase{"fp16-sat", 1e9, kNearestEven, "0'11110'1111111111"},
        BitCase{"fp16", 0x1p-24, kNearestEven, "0'00000'0000000001"},  // smallest subnormal
        BitCase{"fp16", 0x1p-25, kNearestEven, "0'00000'0000000000"},  // tie with 0: even
        BitCase{"fp16", 0x1.8p-25, kNearestEven, "0'00000'0000000001"},
        BitCase{"fp16", -0x1p-30, kTowardNegative, "1'00000'0000000001"},
        BitCase{"fp16", -0x1p-30, kTowardPositive, "1'00000'0000000000"},
        BitCase{"fp16-ftz", 0x1p-15, kNearestEven, "0'00000'0000000000"},  // half the smallest normal
        BitCase{"fp16-ftz", 0x1.2p-15, kNearestEven, "0'00001'0000000000"},
        BitCase{"fp16-ftz", 0x1p-20, kTowardPositive, "0'00001'0000000000"},
        BitCase{"e5m6", 1.0 / 600, kNearestEven, "0'00101'101101"},
        BitCase{"e4m3", 1.0 + 1.0 / 16, kNearestEven, "0'0111'000"},  // tie, even mantissa
        BitCase{"e4m3", 1.0 + 3.0 / 16, kNearestEven, "0'0111'010"},
        BitCase{"e4m3", 240.0, kNearestEven, "0'1110'111"}, BitCase{"e4m3", 248.0, kNearestEven, "0'1111'000"},
        BitCase{"fp32", 0.1, kNearestEven, "0'01111011'10011001100110011001101"},
        BitCase{"fp32", 0.1, kTowardZero, "0'01111011'10011001100110011001100"},
        BitCase{"fp32", 0x1p-149, kNearestEven, "0'00000000'00000000000000000000001"},
        BitCase{"fp32", 0.0, kNearestEven, "0'00000000'00000000000000000000000"},
        BitCase{"unorm8", 0.0, kNearestEven, "0000'0000"}));

TEST(SpecialValues, NaNAndInfinityFollowEachFamilysRule) {
  const NumberFormat half = binary16Format(), u8 = unormFormat(8);
  EXPECT_TRUE(std::isnan(half.decode(half.encode(NAN, kNearestEven))));
  EXPECT_EQ(half.encode(INFINITY, kNearestEven), bits("0'11111'0000000000"));
  EXPECT_EQ(u8.encode(NAN, kNearestEven), 0u);  // Vulkan: NaN converts to unorm 0
  EXPECT_EQ(u8.encode(INFINITY, kNearestEven), 255u);
  EXPECT_EQ(half.encode(-0.0, kNearestEven), bits("1'00000'0000000000"));
}

TEST(StochasticRounding, IsReproducibleBySeedAndKeyAndUnbiased) {
  const NumberFormat u8 = unormFormat(8);
  const Rounding a{RoundingMode::Stochastic, 7}, b{RoundingMode::Stochastic, 8};
  const double x = 0.3 / 255;  // 0.3 of a step above 0
  int up = 0, differs = 0;
  const int n = 200000;
  for (int key = 0; key < n; ++key) {
    const std::uint32_t code = u8.encode(x, a, key);
    ASSERT_LE(code, 1u);
    EXPECT_EQ(code, u8.encode(x, a, key));
    up += int(code);
    differs += code != u8.encode(x, b, key);
  }
  // Binomial(n, 0.3): standard deviation 205; 5 sigma.
  EXPECT_NEAR(up, 0.3 * n, 1025);
  EXPECT_GT(differs, 0);
  // Values on the grid never move.
  for (int key = 0; key < 1000; ++key) EXPECT_EQ(u8.encode(17.0 / 255, a, key), 17u);
}

TEST(Binary16, DecodesEveryPatternAsImathHalfDoes) {
  const NumberFormat f = binary16Format();
  for (std::uint32_t code = 0; code < 65536; ++code) {
    half h;
    h.setBits(std::uint16_t(code));
    const float expected = float(h);
    const double got = f.decode(code);
    if (std::isnan(expected)) {
      EXPECT_TRUE(std::isnan(got)) << code;
      continue;
    }
    ASSERT_EQ(std::bit_cast<std::uint32_t>(float(got)), std::bit_cast<std::uint32_t>(expected)) << code;
    ASSERT_EQ(f.encode(got, kNearestEven), code);  // and back
  }
}

TEST(Binary16, RoundsFloatsToNearestEvenAsImathHalfDoes) {
  const NumberFormat f = binary16Format();
  std::mt19937 random(3);
  for (int i = 0; i < 1000000; ++i) {
    const float x = std::bit_cast<float>(std::uint32_t(random()));
    if (std::isnan(x)) continue;
    ASSERT_EQ(f.encode(double(x), kNearestEven), half(x).bits()) << x;
  }
}

TEST(Binary32, RoundsDoublesAsTheCpuDoes) {
  const NumberFormat f = binary32Format();
  std::mt19937_64 random(5);
  for (int i = 0; i < 1000000; ++i) {
    // Random sign and mantissa, exponents from binary32's subnormals to beyond its range.
    const std::uint64_t exponent = 1023 - 160 + random() % 290;
    const double x = std::bit_cast<double>((random() & 0x800FFFFFFFFFFFFFull) | (exponent << 52));
    ASSERT_EQ(f.encode(x, kNearestEven), std::bit_cast<std::uint32_t>(float(x))) << x;
    const std::uint32_t down = f.encode(x, kTowardZero);
    EXPECT_LE(std::abs(f.decode(down)), std::abs(x));
    EXPECT_GE(std::abs(f.decode(down + 1)), std::abs(x));
  }
}

}  // namespace
}  // namespace psplat::hw

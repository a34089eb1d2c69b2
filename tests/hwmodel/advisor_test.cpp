// psplat hw advise's sweep: the prepared sweep (the draw list, footprints and reference computed
// once, the specialised blend kernels) gives exactly the rows of the format-by-format sweep
// through the general path (a whole simulate() per format with BlendUnit::blend, advise_oracle.h),
// which is how advise ran before; the fast suite on small scenes, `exhaustive` on the full
// checkerboard against the rows recorded from that earlier advise (data/README.md says how to
// record them again).
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <fstream>
#include <tuple>

#include <nlohmann/json.hpp>

#include "hwmodel/advisor.h"
#include "tests/hwmodel/advise_oracle.h"
#include "scenes/scene_loader.h"
#include "tests/common/random_scenes.h"
#include "tests/common/small_checkerboard.h"

namespace psplat::hw {
namespace {

#ifndef PSPLAT_EXHAUSTIVE
// A row as a tuple, its errors as their bits: the same images give the same sums in the same
// order, so the two sweeps agree bit for bit.
auto fields(const AdviceRow& r) {
  return std::tuple(r.family, r.format.name(), std::bit_cast<std::uint64_t>(r.error.maxAbsError),
                    std::bit_cast<std::uint64_t>(r.error.rmsError), std::bit_cast<std::uint64_t>(r.error.psnrDb),
                    r.error.vanishedSplats, r.withinTolerance);
}

void expectSameAdvice(const Advice& a, const Advice& b, const std::string& what) {
  ASSERT_EQ(a.rows.size(), b.rows.size()) << what;
  for (std::size_t i = 0; i < a.rows.size(); ++i)
    EXPECT_EQ(fields(a.rows[i]), fields(b.rows[i])) << what << ", row " << i << " " << a.rows[i].format.name();
  EXPECT_EQ(std::tuple(a.requiredUnormBits, a.requiredMinifloatBits, a.requiredUnorm, a.requiredMinifloat),
            std::tuple(b.requiredUnormBits, b.requiredMinifloatBits, b.requiredUnorm, b.requiredMinifloat))
      << what;
}

struct AdviseCase {
  const char* name;
  Scene scene;
  ArithmeticPolicy policy;
  Rounding rounding;
  const char* color;  // kept colour format, or nullptr
  double tolerance;
};

TEST(Advise, GivesTheRowsOfTheFormatByFormatSweepThroughTheGeneralPath) {
  Scene xray = test::smallCheckerboard();
  xray.composite = Composite::Xray;
  Scene far = test::smallCheckerboard();
  far.camera.eye = {30.0, 60.0, -400.0};  // the whole sheet beyond k, faint
  const AdviseCase cases[] = {
      {"checkerboard", test::smallCheckerboard(), ArithmeticPolicy::Exact, {}, nullptr, 1.0},
      {"checkerboard xray", xray, ArithmeticPolicy::Exact, {}, nullptr, 1.0},
      {"checkerboard far", far, ArithmeticPolicy::Exact, {}, nullptr, 0.5},
      {"random spheres", test::randomSplats({.seed = 11, .count = 400}), ArithmeticPolicy::Exact, {}, nullptr, 1.0},
      {"random spheres, colour unorm8", test::randomSplats({.seed = 12, .count = 300}), ArithmeticPolicy::Exact, {},
       "unorm8", 1.0},
      {"checkerboard, round-each", test::smallCheckerboard(), ArithmeticPolicy::RoundEach, {}, nullptr, 2.0},
      {"checkerboard, stochastic", test::smallCheckerboard(), ArithmeticPolicy::Exact, {RoundingMode::Stochastic, 3},
       nullptr, 1.0},
      {"random ellipsoids, toward zero", test::randomSplats({.seed = 13, .count = 200, .ellipsoids = true}),
       ArithmeticPolicy::Exact, {RoundingMode::TowardZero, 0}, nullptr, 1.0},
  };
  for (const AdviseCase& c : cases) {
    const DrawList list = prepareDrawList(c.scene, false, 255.0);
    SplatUnitConfig base;
    base.policy = c.policy;
    base.rounding = c.rounding;
    if (c.color) {
      const NumberFormat f = parseNumberFormat(c.color, "test");
      base.formats = {f, f, f, f};
    }
    SplatUnitConfig general = base;
    general.specialised = false;
    const BlendOperator op = blendOperatorFor(c.scene.composite);
    const Advice fast = advise(list, c.scene.kernel.type, op, base, c.color != nullptr, c.tolerance, nullptr);
    const Advice old =
        oracle::adviseFormatByFormat(list, c.scene.kernel.type, op, general, c.color != nullptr, c.tolerance);
    EXPECT_GT(fast.rows.size(), 5u) << c.name;
    expectSameAdvice(fast, old, c.name);
  }
}
#else
// `psplat hw advise checkerboard` (256 x 256, policy exact, nearest-even, tolerance 1) as
// recorded from the format-by-format sweep before the prepared one replaced it
// (tests/hwmodel/data/advise_checkerboard.json, written by that psplat's --stats): every row,
// every number to the last bit.
TEST(AdviseExhaustive, CheckerboardGivesTheRecordedRowsOfTheFormatByFormatSweep) {
  std::ifstream in(std::string(PSPLAT_SOURCE_DIR) + "/tests/hwmodel/data/advise_checkerboard.json");
  ASSERT_TRUE(in) << "missing the recorded advice";
  const nlohmann::json recorded = nlohmann::json::parse(in);
  const Scene scene = loadScene("checkerboard");
  const DrawList list = prepareDrawList(scene, false, 255.0);
  const Advice advice = advise(list, scene.kernel.type, blendOperatorFor(scene.composite), SplatUnitConfig{}, false,
                               1.0, nullptr);
  ASSERT_EQ(advice.rows.size(), recorded["rows"].size());
  for (std::size_t i = 0; i < advice.rows.size(); ++i) {
    const AdviceRow& row = advice.rows[i];
    const nlohmann::json& r = recorded["rows"][i];
    EXPECT_EQ(row.format.name(), r["format"].get<std::string>()) << i;
    EXPECT_EQ(row.family, r["family"].get<std::string>()) << i;
    EXPECT_EQ(row.error.maxAbsError, r["max_abs_error"].get<double>()) << row.format.name();
    EXPECT_EQ(row.error.rmsError, r["rms_error"].get<double>()) << row.format.name();
    EXPECT_EQ(row.error.psnrDb, r["psnr_db"].get<double>()) << row.format.name();
    EXPECT_EQ(row.error.vanishedSplats, r["vanished_splats"].get<std::size_t>()) << row.format.name();
    EXPECT_EQ(row.withinTolerance, r["within_tolerance"].get<bool>()) << row.format.name();
  }
  EXPECT_EQ(advice.requiredUnormBits, recorded["required_bits"]["unorm"].get<int>());
  EXPECT_EQ(advice.requiredMinifloatBits, recorded["required_bits"]["minifloat"].get<int>());
  EXPECT_EQ(advice.requiredMinifloat, recorded["required_format"]["minifloat"].get<std::string>());
}
#endif

}  // namespace
}  // namespace psplat::hw

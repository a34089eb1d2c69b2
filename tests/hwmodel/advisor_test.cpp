// psplat hw advise's sweep: the prepared sweep (the draw list, footprints and reference computed
// once, the specialised blend kernels) gives exactly the rows of the format-by-format sweep
// through the general path (a whole simulate() per format with BlendUnit::blend), which is how
// advise ran before; the fast suite on small scenes, `exhaustive` on the full checkerboard
// against the rows recorded from that earlier advise.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

#include <nlohmann/json.hpp>

#include "hwmodel/advisor.h"
#include "scenes/scene_loader.h"
#include "tests/common/random_scenes.h"
#include "tests/common/small_checkerboard.h"

namespace psplat::hw {
namespace {

#ifndef PSPLAT_EXHAUSTIVE
void expectSameAdvice(const Advice& a, const Advice& b, const std::string& what) {
  ASSERT_EQ(a.rows.size(), b.rows.size()) << what;
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    const AdviceRow &x = a.rows[i], &y = b.rows[i];
    const std::string row = what + ", row " + std::to_string(i) + " " + x.format.name();
    EXPECT_EQ(x.family, y.family) << row;
    EXPECT_TRUE(x.format == y.format) << row << " vs " << y.format.name();
    // Bit for bit: the same images give the same sums in the same order.
    EXPECT_EQ(0, std::memcmp(&x.error.maxAbsError, &y.error.maxAbsError, sizeof(double))) << row;
    EXPECT_EQ(0, std::memcmp(&x.error.rmsError, &y.error.rmsError, sizeof(double))) << row;
    EXPECT_EQ(0, std::memcmp(&x.error.psnrDb, &y.error.psnrDb, sizeof(double))) << row;
    EXPECT_EQ(x.error.vanishedSplats, y.error.vanishedSplats) << row;
    EXPECT_EQ(x.withinTolerance, y.withinTolerance) << row;
  }
  EXPECT_EQ(a.requiredUnormBits, b.requiredUnormBits) << what;
  EXPECT_EQ(a.requiredMinifloatBits, b.requiredMinifloatBits) << what;
  EXPECT_EQ(a.requiredUnorm, b.requiredUnorm) << what;
  EXPECT_EQ(a.requiredMinifloat, b.requiredMinifloat) << what;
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
    const Advice old = adviseFormatByFormat(list, c.scene.kernel.type, op, general, c.color != nullptr, c.tolerance, nullptr);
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

// The hardware model's refusals name what its caller set (SplatUnitConfig's fields, the
// function called), never a flag of the psplat program, which words them as its flags
// (app/cli/engine_flags.h's flagWording; tests/hwmodel/hw_cli_test.cpp checks that wording).
#include <gtest/gtest.h>

#include <string>

#include "hwmodel/blend_unit.h"
#include "hwmodel/compute_model.h"
#include "model/error.h"

namespace psplat::hw {
namespace {

template <class F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(LibraryMessages, TheLavapipePolicyRefusesAChosenRoundingByItsField) {
  const NumberFormat u8 = unormFormat(8);
  const std::string message = errorOf([&] {
    BlendUnit(BlendOperator::OverPremultiplied, ArithmeticPolicy::Lavapipe, {u8, u8, u8, u8},
              Rounding{RoundingMode::TowardZero}, true);
  });
  EXPECT_NE(message.find("the chosen SplatUnitConfig::rounding toward-zero cannot apply to it"), std::string::npos)
      << message;
  EXPECT_EQ(message.find("--"), std::string::npos) << message;
}

TEST(LibraryMessages, TheComputePolicyRefusesAFormatTheBackendLacksNamingTheFunction) {
  Scene scene;
  scene.splats.push_back(Splat{});
  const DrawList list = prepareDrawList(scene, false, 255.0);
  const std::string message =
      errorOf([&] { simulateCompute(list, KernelType::Gaussian, parseNumberFormat("e5m6", "test"), SplatUnitConfig{}); });
  EXPECT_NE(message.find("the compute policy (simulateCompute) rounds once to the compute backend's target, unorm8, "
                         "unorm16, fp16 or fp32, not e5m6"),
            std::string::npos)
      << message;
  EXPECT_EQ(message.find("--"), std::string::npos) << message;
}

}  // namespace
}  // namespace psplat::hw

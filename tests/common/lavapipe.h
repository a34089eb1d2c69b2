// Which device the tests draw on, for the checks that hold only on Mesa's lavapipe: bit-exact
// comparisons with the hardware model (whose rasterizer rules and blend arithmetic are
// lavapipe's, core/raster_rules.h, hwmodel/blend_unit.h), the compute backend against the
// raster backend (the compute backend's coverage follows lavapipe's rules), and cases sized by
// lavapipe's 255-px point limit. ctest pins the device with PSPLAT_DEVICE (tests/CMakeLists.txt,
// PSPLAT_TEST_DEVICE); such a check starts with PSPLAT_SKIP_UNLESS_LAVAPIPE() and skips, saying
// why, on any other device.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <string>

#include "engine/context.h"

namespace psplat::test {

// Lavapipe names itself "llvmpipe (LLVM 15.0.6, 256 bits)".
inline bool isLavapipe(const std::string& deviceName) {
  std::string lower = deviceName;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return lower.rfind("llvmpipe", 0) == 0;
}

// The device a Context made from the environment picks (PSPLAT_DEVICE, else the best one): the
// one the render tests and the psplat program they run draw on.
inline const std::string& selectedDeviceName() {
  static const std::string name = Context::create(contextOptionsFromEnvironment())->deviceName();
  return name;
}

// Why a lavapipe-only check does not run on `deviceName`: "" on lavapipe, else one sentence.
inline std::string lavapipeOnlyReason(const std::string& deviceName) {
  if (isLavapipe(deviceName)) return "";
  const char* env = std::getenv("PSPLAT_DEVICE");
  return "this check holds only on lavapipe (its rasterizer rules, blend arithmetic or 255-px point limit), and the "
         "selected device is \"" + deviceName + "\" (PSPLAT_DEVICE " + (env ? "\"" + std::string(env) + "\"" : "unset") +
         "); run it with PSPLAT_DEVICE=llvmpipe";
}

}  // namespace psplat::test

// Skip the current test, saying why, unless the selected device is lavapipe.
#define PSPLAT_SKIP_UNLESS_LAVAPIPE()                                                                      \
  do {                                                                                                     \
    const std::string psplatSkipReason = ::psplat::test::lavapipeOnlyReason(::psplat::test::selectedDeviceName()); \
    if (!psplatSkipReason.empty()) GTEST_SKIP() << psplatSkipReason;                                        \
  } while (false)

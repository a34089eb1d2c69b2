// The oracle advisor_test.cpp compares psplat hw advise with: the sweep advise's header states,
// written out here, each format measured by a whole simulate() as advise measured it before the
// prepared sweep (PreparedSimulation, the specialised blend kernels) replaced that; with
// base.specialised = false, through the general blend path (BlendUnit::blend) too. It lives in
// the tests, not in psplat_hwmodel: nothing but the tests needs it.
#pragma once

#include "hwmodel/advisor.h"
#include "hwmodel/error_metrics.h"
#include "hwmodel/splat_unit.h"

namespace psplat::hw::oracle {

inline Advice adviseFormatByFormat(const DrawList& list, KernelType kernel, BlendOperator op,
                                   const SplatUnitConfig& base, bool keepColor, double toleranceLsb8) {
  Advice advice;
  advice.toleranceLsb8 = toleranceLsb8;
  // One row: `f` for alpha (and colour unless it is kept), simulated whole.
  auto passes = [&](const char* family, const NumberFormat& f) {
    SplatUnitConfig config = base;
    config.formats[3] = f;
    if (!keepColor) config.formats[0] = config.formats[1] = config.formats[2] = f;
    AdviceRow row{family, f, measureError(simulate(list, kernel, op, config)), false};
    row.withinTolerance = row.error.maxErrorLsb8() <= toleranceLsb8;
    advice.rows.push_back(row);
    return row.withinTolerance;
  };
  // unorm4 to unorm24, up to the first within tolerance.
  for (int bits = 4; bits <= 24 && advice.requiredUnormBits == 0; ++bits)
    if (passes("unorm", unormFormat(bits))) {
      advice.requiredUnormBits = bits;
      advice.requiredUnorm = unormFormat(bits).name();
    }
  // Minifloats with subnormals, saturating, for each exponent width in turn with mantissas of
  // 2 to 23 bits, up to the first within tolerance; once one passed, only narrower formats of
  // the later exponent widths are tried.
  for (int exponent : {4, 5, 6, 8}) {
    for (int mantissa = 2; mantissa <= 23; ++mantissa) {
      const NumberFormat f = minifloatFormat(exponent, mantissa, true, true);
      const bool narrower = advice.requiredMinifloatBits == 0 || f.bits() < advice.requiredMinifloatBits;
      if (!narrower) break;
      if (passes("minifloat", f)) {
        advice.requiredMinifloatBits = f.bits();
        advice.requiredMinifloat = f.name();
        break;
      }
    }
  }
  return advice;
}

}  // namespace psplat::hw::oracle

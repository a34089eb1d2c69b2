#include "hwmodel/advisor.h"

#include <psplat/scene.h>
#include "model/error.h"

namespace psplat::hw {
namespace {

// Codes of a minifloat as integers ordered by value, so that a difference counts steps.
std::int64_t ordered(const NumberFormat& f, std::uint32_t code) {
  if (f.family != FormatFamily::Minifloat) return code;
  const std::uint32_t sign = 1u << (f.bits() - 1);
  return (code & sign) ? -std::int64_t(code & ~sign) : std::int64_t(code);
}

}  // namespace

namespace {

ChannelFormats sweptFormats(const SplatUnitConfig& base, bool keepColor, const NumberFormat& f) {
  ChannelFormats formats;
  for (int c = 0; c < 4; ++c) formats[c] = (keepColor && c < 3) ? base.formats[c] : f;
  return formats;
}

// The sweep itself: each family up to its first format within tolerance, `evaluate` giving
// each format's error.
Advice sweep(double toleranceLsb8, const std::function<void(const NumberFormat&)>& progress,
             const std::function<ErrorMetrics(const NumberFormat&)>& evaluate) {
  Advice advice;
  advice.toleranceLsb8 = toleranceLsb8;
  auto tryFormat = [&](const std::string& family, const NumberFormat& f) {
    if (progress) progress(f);
    AdviceRow row{family, f, evaluate(f), false};
    row.withinTolerance = row.error.maxErrorLsb8() <= toleranceLsb8;
    advice.rows.push_back(row);
    return row.withinTolerance;
  };
  for (int bits = 4; bits <= 24; ++bits)
    if (tryFormat("unorm", unormFormat(bits))) {
      advice.requiredUnormBits = bits;
      advice.requiredUnorm = unormFormat(bits).name();
      break;
    }
  for (int exponent : {4, 5, 6, 8})
    for (int mantissa = 2; mantissa <= 23; ++mantissa) {
      const NumberFormat f = minifloatFormat(exponent, mantissa, true, true);
      if (advice.requiredMinifloatBits && f.bits() >= advice.requiredMinifloatBits) break;
      if (tryFormat("minifloat", f)) {
        advice.requiredMinifloatBits = f.bits();
        advice.requiredMinifloat = f.name();
        break;
      }
    }
  return advice;
}

}  // namespace

Advice advise(const DrawList& list, KernelType kernel, BlendOperator op, const SplatUnitConfig& base, bool keepColor,
              double toleranceLsb8, const std::function<void(const NumberFormat&)>& progress) {
  PreparedSimulation prepared(list, kernel, op, base);
  return sweep(toleranceLsb8, progress,
               [&](const NumberFormat& f) { return prepared.measure(sweptFormats(base, keepColor, f)); });
}

TargetComparison compareWithReadback(const SimulationResult& result, const std::vector<std::uint8_t>& raw,
                                     int bytesPerChannel, const ChannelFormats& formats) {
  TargetComparison out;
  const std::size_t pixels = std::size_t(result.width) * result.height;
  if (raw.size() != pixels * 4 * std::size_t(bytesPerChannel))
    throw Error("the read-back holds " + std::to_string(raw.size()) + " bytes; the model's image needs " +
                std::to_string(pixels * 4 * bytesPerChannel));
  for (std::size_t p = 0; p < pixels; ++p) {
    bool mismatch = false;
    for (int c = 0; c < 4; ++c) {
      std::uint32_t code = 0;
      const std::uint8_t* at = &raw[(p * 4 + c) * bytesPerChannel];
      for (int b = bytesPerChannel - 1; b >= 0; --b) code = (code << 8) | at[b];
      const std::uint32_t model = result.codes[p * 4 + c];
      if (code == model) continue;
      mismatch = true;
      const std::int64_t diff = ordered(formats[c], code) - ordered(formats[c], model);
      out.maxLsbDiff = std::max<std::uint64_t>(out.maxLsbDiff, std::uint64_t(diff < 0 ? -diff : diff));
    }
    if (mismatch && out.mismatchedPixels++ == 0) out.firstMismatch = p;
  }
  return out;
}

}  // namespace psplat::hw

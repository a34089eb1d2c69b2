#include "hwmodel/compute_model.h"

#include <Imath/half.h>

#include <algorithm>
#include <cstring>

#include "core/composite.h"
#include "core/footprint.h"
#include "hwmodel/stage_model.h"
#include "hwmodel/et_state.h"
#include "model/error.h"

namespace psplat::hw {

bool computeTargetFormat(const NumberFormat& f) {
  return f == unormFormat(8) || f == unormFormat(16) || f == binary16Format() || f == binary32Format();
}

namespace {

// The tile pass's final write: one rounding from the float32 accumulator to the target's code.
std::uint32_t storeCode(float value, const NumberFormat& target) {
  if (target.family == FormatFamily::Unorm)
    return std::uint32_t(f32::unormCode(value, target.unormBits == 8 ? 255.0f : 65535.0f));
  if (target.exponentBits == 5) return Imath::half(value).bits();  // packHalf2x16: nearest, ties to even
  std::uint32_t bits;
  std::memcpy(&bits, &value, 4);
  return bits;
}

std::uint32_t compositeId(Composite c) {
  return c == Composite::Over ? PSPLAT_COMPOSITE_OVER : c == Composite::Under ? PSPLAT_COMPOSITE_UNDER
                                                                                : PSPLAT_COMPOSITE_XRAY;
}

}  // namespace

SimulationResult simulateCompute(const DrawList& list, KernelType kernel, const NumberFormat& target,
                                 const SplatUnitConfig& config, ComputeCounters* counters) {
  if (!computeTargetFormat(target))
    throw Error("the compute policy (simulateCompute) rounds once to the compute backend's target, unorm8, "
                "unorm16, fp16 or fp32, not " + target.name());
  const std::uint32_t binW = counters ? counters->binWidth : PSPLAT_BIN_WIDTH, binH = PSPLAT_BIN_PIXELS / binW;
  if (binW != 8 && binW != 4 && binW != 2)
    throw Error("ComputeCounters::binWidth is " + std::to_string(binW) + "; the compute backend's bins are 8, 4 or 2 wide");
  if (config.merge.enabled())
    throw Error("merging (SplatUnitConfig::merge, --merge) models the blend unit's batches; the compute policy "
                "accumulates each pixel in float32 registers: drop it or choose another policy");
  checkEarlyTermination(config.earlyTermination, blendOperatorFor(list.composite), true, config.tileSize);
  // The float64 reference and the bookkeeping from the raster model, without its blend.
  SplatUnitConfig referenceOnly = config;
  referenceOnly.model = false;
  referenceOnly.formats = {target, target, target, target};
  SimulationResult result = simulate(list, kernel, blendOperatorFor(list.composite), referenceOnly);

  const std::uint32_t width = std::uint32_t(list.frame.view.width), height = std::uint32_t(list.frame.view.height);
  if (config.knobs.resorts() && config.knobs.sortScope == SortScope::Tile)
    throw Error("the compute policy draws one global order; --sort-scope tile is modelled by the raster policies");
  FrameConstants frame;
  std::vector<float> table;
  modelAlphaStage(list, kernel, config, frame, table);
  std::vector<std::uint32_t> order(list.items.size());
  for (std::uint32_t n = 0; n < order.size(); ++n) order[n] = n;
  order = depthKeyOrder(list, order, config.knobs.sortKeyBits);

  // Splat-major in draw order gives every pixel its splats in the tile pass's order.
  const std::uint32_t composite = compositeId(list.composite);
  std::vector<glm::vec4> acc(std::size_t(width) * height, glm::vec4(0.0f));
  // Early termination (et_state.h), front to back only: by default a pixel stops once its
  // float32 transmittance is below PSPLAT_UNDER_TERMINATION, as core/composite.glsl's terminated().
  EtState et(width, height, composite == PSPLAT_COMPOSITE_UNDER ? config.earlyTermination.thresholdFor(true) : 0.0,
             config.earlyTermination, binW);
  std::size_t fragments = 0;
  std::uint64_t skipped = 0;
  for (std::uint32_t n : order) {
    const DrawItem& item = list.items[n];
    const VertexOutput v = shadeVertex(item, frame, config);
    std::int64_t x0, x1, y0, y1;
    coveredRange(v.loX, v.hiX, config.subpixelBits, x0, x1);
    coveredRange(v.loY, v.hiY, config.subpixelBits, y0, y1);
    x0 = std::max<std::int64_t>(x0, 0), y0 = std::max<std::int64_t>(y0, 0);
    x1 = std::min<std::int64_t>(x1, width - 1), y1 = std::min<std::int64_t>(y1, height - 1);
    if (x0 > x1 || y0 > y1) continue;  // in no bin's list
    if (composite == PSPLAT_COMPOSITE_UNDER) {
      // Every pixel of the bins the splat covers walks its entry: one already terminated skips it.
      const std::int64_t bx0 = x0 / binW * binW, by0 = y0 / binH * binH;
      const std::int64_t bx1 = std::min<std::int64_t>(x1 / binW * binW + binW, width) - 1;
      const std::int64_t by1 = std::min<std::int64_t>(y1 / binH * binH + binH, height) - 1;
      for (std::int64_t y = by0; y <= by1; ++y)
        for (std::int64_t x = bx0; x <= bx1; ++x)
          skipped += et.check(std::size_t(y) * width + x) == EtState::Decision::Kill;
    }
    for (std::int64_t y = y0; y <= y1; ++y)
      for (std::int64_t x = x0; x <= x1; ++x) {
        const std::size_t pixel = std::size_t(y) * width + x;
        glm::vec4& a = acc[pixel];
        const EtState::Decision decision = et.check(pixel);
        const float alpha = shadeFragment(v, float(x) + 0.5f, float(y) + 0.5f, frame, table);
        if (alpha < 0.0f) continue;  // discarded
        if (decision == EtState::Decision::Kill) {
          et.killed(pixel);
          continue;
        }
        const glm::vec3 premultiplied = glm::vec3(v.colorAlpha) * alpha;
        a = f32::compositeStep(a, glm::vec4(premultiplied, alpha), composite);
        et.blended(pixel, double(a.w), decision);
        ++fragments;
      }
  }
  result.codes.resize(acc.size() * 4);
  result.model.resize(acc.size() * 4);
  for (std::size_t p = 0; p < acc.size(); ++p)
    for (int c = 0; c < 4; ++c) {
      const std::uint32_t code = storeCode(acc[p][c], target);
      result.codes[p * 4 + c] = code;
      result.model[p * 4 + c] = target.decode(code);
    }
  result.width = width;
  result.height = height;
  result.modelFragments = fragments;
  result.et = et.counts();
  if (counters) counters->skippedEvaluations = skipped;
  result.channelsComputed = 4;
  return result;
}

}  // namespace psplat::hw

// The compute backend (engine/compute_renderer.h, shaders/splat_tiles.comp) as a hardware-model
// policy: the same vertex stage, coverage and fragment stage as the raster model
// (hwmodel/splat_unit.h), but no blend unit: each pixel accumulates in float32 registers with
// core/composite.glsl's arithmetic (the shader's own source, compiled as C++), stops taking
// splats front to back below PSPLAT_UNDER_TERMINATION, and is rounded once to the target's
// format. `psplat hw SCENE --policy compute --accum FORMAT --compare-gpu` checks it against the
// compute backend bit for bit.
#pragma once

#include <cstdint>

#include "core/compute_shared.h"
#include "hwmodel/splat_unit.h"

namespace psplat::hw {

// The target formats the compute backend writes: unorm8, unorm16, binary16, binary32.
bool computeTargetFormat(const NumberFormat& format);

// What the compute backend counts on the device, as the model counts it.
struct ComputeCounters {
  // In: the bins' width, 8, 4 or 2 pixels (RenderSettings::binWidth; their height is
  // PSPLAT_BIN_PIXELS / binWidth). A pixel walks its bin's list.
  std::uint32_t binWidth = PSPLAT_BIN_WIDTH;
  // Out: FrameStats::skippedEvaluations, under only (0 otherwise): per pixel of the image, the
  // entries of its bin's list (the splats covering some pixel of the bin, in draw order) from
  // the first one the pixel meets terminated (shaders/splat_tiles.comp's count - i).
  std::uint64_t skippedEvaluations = 0;
};

// Simulate `list` as the compute backend draws it into a target of `target` format (all four
// channels). config.formats is ignored; the rest of `config` (table, subpixel bits, point size,
// threads) is the raster model's. The float64 reference (config.reference) is the raster
// model's for the operator of list.composite. `counters`, when given, receives the device's
// counters for its bin width. Throws Error for a format the backend lacks or a bad bin width.
SimulationResult simulateCompute(const DrawList& list, KernelType kernel, const NumberFormat& target,
                                 const SplatUnitConfig& config, ComputeCounters* counters = nullptr);

}  // namespace psplat::hw

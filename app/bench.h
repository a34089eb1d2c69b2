// Throughput measurements for `psplat bench`: splats and fragments per second for splats of a
// given screen size, and the device's own blended-fill rate on the same target as a baseline.
#pragma once

#include <cstdint>
#include <optional>

#include "engine/context.h"
#include "app/headless.h"
#include "engine/splat_renderer.h"
#include <psplat/scene.h>

namespace psplat {

// `count` splats with footprints `diameterPx` pixels wide, scattered uniformly over the image at
// one depth in front of k (so --aa does not change them), with seeded random colours.
Scene makeBenchScene(std::size_t count, double diameterPx, ImageSize image, std::uint32_t seed);

struct SplatThroughput {
  double prepareMs = 0.0;         // CPU: cull, sort, upload; median over the frames
  double drawMs = 0.0;            // GPU: one frame's submission to fence; median over the frames
  double frameMs = 0.0;           // one frame, prepare to fence, on its own clock; median over the frames
  // The compute backend's prepare by stage (FrameStats::orderMs, setupMs, binMs), medians.
  double orderMs = 0.0, setupMs = 0.0, binMs = 0.0;
  std::uint32_t binWidth = 0, binHeight = 0;  // the compute backend's bins (FrameStats::binWidth, binHeight)
  std::size_t listEntries = 0;                // and its lists' entries (FrameStats::tileEntries)
  std::uint64_t pixelEvaluations = 0;         // FrameStats::pixelEvaluations
  double splatsPerSecond = 0.0;
  double fragmentsPerSecond = 0.0;  // fragments shaded: the covered square of each point sprite
};
// `settings` chooses the primitive (AA scheme, footprint mapping, kernel), the compositing and the backend.
SplatThroughput measureSplats(Context& ctx, const Scene& scene, const RenderSettings& settings, TargetFormat format,
                              int repeat);

struct FillThroughput {
  double drawMs = 0.0;  // one full-target blended layer, mean
  double fragmentsPerSecond = 0.0;
};
FillThroughput measureFill(Context& ctx, TargetFormat format, VkExtent2D extent, int layers);

// The process's peak resident memory over one bench case (Linux). reset() first hands the heap
// memory freed so far back to the system (glibc's malloc_trim), so that what the previous case
// freed is not counted, then resets the kernel's high-water mark to the present resident size
// (writes "5" to /proc/self/clear_refs: Linux 4.0 and later). bytes() is VmHWM from
// /proc/self/status: the most the process has held resident since the reset; nullopt where
// either file is unavailable (another system, an older kernel) or the reset failed, since the
// mark would then be the whole run's.
class PeakResidentMemory {
 public:
  bool reset();
  std::optional<std::uint64_t> bytes() const;

 private:
  bool reset_ = false;
};

}  // namespace psplat

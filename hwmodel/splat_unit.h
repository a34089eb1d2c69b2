// The splat unit of the paper's Section 7 and its float64 reference.
//
// The model draws a DrawList with the engine's rules, operation by operation in float32
// (shaders/splat.vert, shaders/splat.frag): the self-scaling primitive (Eq. 4) and its
// attenuation (Eq. 12), the rasterizer's coverage of a point sprite or quad (centre, size and
// vertices snapped to 2^-subpixelBits pixel, top-left rule, point size clamped to
// [1, maxPointSize]), the footprint table (entries and entry format are parameters) sampled
// with linear interpolation, and the blend unit. The reference draws the same list with every
// value in double: exact projection, no snapping, the table in double, blending in double.
//
// Only what the scene needs is simulated: the image is cut into tiles, and only tiles that a
// splat touches are drawn, in parallel; colour channels that every splat gives the same value
// are computed once; only the scene kernel's table is built.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "hwmodel/blend_unit.h"
#include "core/raster_rules.h"
#include "hwmodel/draw_list.h"
#include "hwmodel/early_termination.h"
#include "hwmodel/number_format.h"
#include "hwmodel/stage_knobs.h"
#include "model/error.h"

namespace psplat::hw {

struct SplatUnitConfig {
  ChannelFormats formats{unormFormat(8), unormFormat(8), unormFormat(8), unormFormat(8)};
  ArithmeticPolicy policy = ArithmeticPolicy::Exact;
  Rounding rounding;
  bool roundingGiven = false;  // the user chose the rounding (lavapipe refuses one)
  int lutEntries = 4096;
  NumberFormat tableFormat = binary32Format();        // precision of each footprint table entry
  NumberFormat attenuationFormat = binary32Format();  // precision of the (k/d)^2 factor
  int subpixelBits = 8;                               // lavapipe: 8
  StageKnobs knobs;  // set-up format, sort key and scope, alpha evaluation (hwmodel/stage_knobs.h)
  double maxPointSize = 255.0;                        // lavapipe: 255
  int tileSize = 32;
  // Early termination and split-and-merge (hwmodel/early_termination.h); the defaults are the
  // policies' own: none for the blend unit, 2^-10 per pixel for the compute policy.
  EarlyTermination earlyTermination;
  Merge merge;
  int threads = 0;  // 0: one per hardware thread
  bool model = true, reference = true;  // which renderers run
  // Blend with the kernel specialised for the policy and operator (hwmodel/blend_kernels.h) and
  // shade spheres in the plane mapping inline; false sends every fragment through
  // BlendUnit::blend and shadeFragment, the general path (the tests compare the two).
  bool specialised = true;
  // PreparedSimulation keeps the shaded fragments (8 bytes each) for its formats when they take
  // at most this much memory, and shades them again for each format otherwise.
  std::size_t fragmentCacheBytes = std::size_t(256) << 20;
  // Called now and then from a worker thread with (tiles done, tiles in all).
  std::function<void(std::size_t, std::size_t)> progress;
  // A trial that asks only whether the model stays within `stopAboveLsb8` (a largest error in
  // steps of an 8-bit output, as ErrorMetrics::maxErrorLsb8 reads it) of `stopReference` (4 values per pixel, as the reference's):
  // the model's pass checks each tile when it is drawn and skips the tiles not yet begun once
  // one is past the bound; SimulationResult::stopped says so. Merging (whose values are final
  // only after the last tile) never stops. nullptr: every tile is drawn.
  const std::vector<double>* stopReference = nullptr;
  double stopAboveLsb8 = 0.0;
};

// The frame as the GPU's stages see it: push constants and the float32 frame built from them.
struct FrameConstants {
  gpu::FrameParams params{};
  f32::SplatFrame math;
  std::uint32_t aa = 0, mapping = 0;
  bool ellipsoids = false;
  AlphaEval alphaEval;                    // the fragment stage's evaluation (stage knob)
  KernelType kernel = KernelType::Gaussian;  // for AlphaEvalMode::Exact
};
FrameConstants frameConstants(const DrawList& list, int lutEntries);

// What the vertex stage hands the rasterizer and the fragment stage, in float32.
struct VertexOutput {
  f32::SplatSetup setup;       // core/splat_math.glsl's per-splat values (centre, radius, cover, ...)
  glm::vec4 colorAlpha{0.0f};  // straight colour; alpha after Eq. 12 or the filter's compensation
  // Coverage in units of 2^-subpixelBits pixel: pixel i is covered when
  // lo <= (2i+1) * 2^(subpixelBits-1) * 2 < hi on each axis, all doubled so a point's half size
  // stays an integer. Empty when the splat is culled.
  std::int64_t loX = 0, hiX = 0, loY = 0, hiY = 0;
};

VertexOutput shadeVertex(const DrawItem& item, const FrameConstants& frame, const SplatUnitConfig& config);

// The rasterizer's rules are core/raster_rules.h's, shared with the compute backend.
using psplat::coveredRange;
using psplat::snapToSubpixel;

// The footprint table as the fragment stage reads it: each float64 entry as float32, rounded to
// config.tableFormat (with config.rounding).
std::vector<float> modelTable(const std::vector<double>& table, const SplatUnitConfig& config);

// The fragment stage: alpha at a pixel centre, or a negative value when the fragment is
// discarded (u >= 1). `table` holds the entries as float32 after rounding to the entry format.
float shadeFragment(const VertexOutput& v, float pixelX, float pixelY, const FrameConstants& frame,
                    const std::vector<float>& table);

struct ErrorMetrics;

struct SimulationResult {
  std::uint32_t width = 0, height = 0;
  std::vector<std::uint32_t> codes;  // model: the stored codes, 4 per pixel, row 0 at the top
  std::vector<double> model;         // model: the codes decoded
  std::vector<double> reference;     // float64 reference, 4 per pixel
  std::size_t splatsDrawn = 0;
  std::size_t modelFragments = 0, referenceFragments = 0;  // blended fragments
  std::size_t tilesTouched = 0, tilesTotal = 0;
  EtCounts et;  // early termination's and merging's counts (hwmodel/early_termination.h)
  int channelsComputed = 4;
  // Splats whose reference contribution changed the image (by more than 2^-40 of a value: more
  // than double rounding noise) but whose every model contribution rounded to nothing, as
  // indices into scene.splats with their depth over k.
  std::vector<std::uint32_t> vanished;
  std::vector<double> vanishedDepthOverK;
  double k = 0.0;
  // The model's pass stopped at a tile past SplatUnitConfig::stopAboveLsb8: the image and the
  // counts hold only the tiles drawn (the others are 0, so an error measured on the image means
  // nothing), and stoppedAtLsb8 is the largest error of the tiles checked, a lower bound of the
  // whole image's.
  bool stopped = false;
  double stoppedAtLsb8 = 0.0;
};

// Throws Error when the configuration is impossible (the blend unit's policy and formats).
SimulationResult simulate(const DrawList& list, KernelType kernel, BlendOperator op, const SplatUnitConfig& config);

// One draw list simulated in many accumulation formats: the tables, the vertex stage, the
// binning, the float64 reference and (within base.fragmentCacheBytes) the fragment stage are
// computed once, so each format costs only its blends. run(formats) returns exactly what
// simulate() returns for `base` with those formats. `list` must outlive the object.
class PreparedSimulation {
 public:
  PreparedSimulation(const DrawList& list, KernelType kernel, BlendOperator op, const SplatUnitConfig& base);
  ~PreparedSimulation();
  PreparedSimulation(const PreparedSimulation&) = delete;
  PreparedSimulation& operator=(const PreparedSimulation&) = delete;

  SimulationResult run(const ChannelFormats& formats) const;
  // measureError(run(formats)), without building the result: buffers are reused from call to
  // call (so calls must not overlap).
  ErrorMetrics measure(const ChannelFormats& formats);
  // measure(formats), stopping at the first tile whose error against the reference exceeds
  // `stopAboveLsb8` steps of an 8-bit output (SplatUnitConfig::stopReference; ErrorMetrics::
  // partial then says so). Where the formats reuse an earlier run (format_reuse.cpp), every
  // tile is drawn.
  ErrorMetrics measure(const ChannelFormats& formats, double stopAboveLsb8);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// The blend operator the engine uses for a compositing mode.
BlendOperator blendOperatorFor(Composite composite);

}  // namespace psplat::hw

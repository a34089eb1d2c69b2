// Early termination as hardware does it, and split-and-merge compositing: the knobs
// SplatUnitConfig::earlyTermination and SplatUnitConfig::merge, and what they count
// (SimulationResult::et). docs/hwmodel.md, "Early termination and merging", says which hardware
// each knob stands for.
//
// Early termination (front to back, `under`, only): a fragment stops before the blend unit
// when the region it falls in (a pixel, a 2x2 quad, a bin of the compute backend, a 16x16 tile)
// is done, every pixel of it having a transmittance 1 - alpha, read in `format`, below
// `threshold`. The region's stop bit is set by the blend that finishes it and is sticky; with
// `latency` N the next N fragments the region's 16x16 tile blends still pass the test (they were
// in flight when the bit was set). Back to front (`over`) no fragment can know what will cover
// it later, and additive (`xray`) has no transmittance: neither terminates early.
//
// Merging: each pixel's fragments are cut into batches of `batch` fragments in arrival order;
// each batch is composited in the accumulation formats from zero, and the partial
// (colour, transmittance) pair is merged into the pixel's total in `format` (exact arithmetic,
// one rounding by SplatUnitConfig::rounding), whose values are the image.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "hwmodel/blend_unit.h"
#include "hwmodel/number_format.h"

namespace psplat::hw {

enum class EtGranularity { Pixel, Quad, Bin, Tile };

// The side of the tile of EtGranularity::Tile, and of the fragment stream the latency counts in:
// 16x16 pixels, 3D Gaussian splatting's tile (and GSCore's).
inline constexpr int kEtTilePixels = 16;

struct EarlyTermination {
  // Unset: the policy's own, 2^-10 (PSPLAT_UNDER_TERMINATION) for the compute policy and none
  // (0) for the blend unit. 0 turns early termination off.
  std::optional<double> threshold;
  NumberFormat format = binary32Format();  // of the transmittance the decision reads
  EtGranularity granularity = EtGranularity::Pixel;
  int latency = 0;  // fragments already in flight when the stop bit is set

  // The threshold in force: `threshold`, or the policy's own.
  double thresholdFor(bool computePolicy) const;
  // Whether anything differs from the policy's default (which the device implements).
  bool isDefault() const;
};

struct Merge {
  int batch = 0;  // K; 0: no merging
  NumberFormat format = binary32Format();
  bool enabled() const { return batch > 0; }
};

// What early termination and merging did, for the counters. Fragments the fragment stage
// discarded (outside the footprint) reach neither count.
struct EtCounts {
  bool terminates = false;            // early termination was in force
  std::uint64_t fragmentsBlended = 0;  // blended into the accumulation buffer (a batch, when merging)
  std::uint64_t fragmentsKilledEt = 0;  // kept from the blend unit by early termination
  // Of the blended, those whose region's stop bit was already set: in flight (latency).
  std::uint64_t fragmentsInFlightAfterStop = 0;
  std::uint64_t merges = 0;  // partial pairs merged into the totals (0 without merging)
};

// Parse the knobs' values; each throws Error with one sentence naming `what` and the text.
double parseEtThreshold(const std::string& text, const std::string& what);  // a number in [0, 1]
EtGranularity parseEtGranularity(const std::string& text, const std::string& what);
int parseEtLatency(const std::string& text, const std::string& what);  // a whole number >= 0
Merge parseMerge(const std::string& text, const std::string& what);    // K:FORMAT
const char* toString(EtGranularity granularity);
std::string toString(const Merge& merge);  // "K:FORMAT", or "none"

// Throws Error when the knobs cannot apply: early termination other than the policy's default
// with an operator other than under, or a tile size the 16x16 tiles do not divide.
void checkEarlyTermination(const EarlyTermination& et, BlendOperator op, bool computePolicy, int tileSize);

}  // namespace psplat::hw

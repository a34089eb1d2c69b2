// The state early termination and merging (hwmodel/early_termination.h) keep while a frame is
// simulated, not part of the model's interface: the stop bits per region, the in-flight window
// per 16x16 tile, the batches and totals per pixel, and the gate the model's pass puts in front
// of its blend kernel (model_pass.cpp) and the compute policy calls (compute_model.cpp).
//
// Threads: every region and every 16x16 tile lies in one of the model's tiles (its size a
// multiple of 16, checkEarlyTermination), and a model tile is drawn by one thread, so each
// entry here is written by one thread only.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include <glm/glm.hpp>

#include "hwmodel/early_termination.h"

namespace psplat::hw {

class EtState {
 public:
  enum class Decision { Blend, InFlight, Kill };

  // `threshold` 0 leaves every fragment to the blend unit. `binWidth`: the compute backend's bin
  // (EtGranularity::Bin), its height PSPLAT_BIN_PIXELS / binWidth.
  EtState(std::uint32_t width, std::uint32_t height, double threshold, const EarlyTermination& et,
          std::uint32_t binWidth);

  bool terminates() const { return threshold_ > 0.0; }

  // The test in front of the blend unit for a fragment at `pixel` (y * width + x).
  Decision check(std::size_t pixel) const {
    if (!terminates()) return Decision::Blend;
    const std::uint64_t stop = stopAt_[region(pixel)];
    if (stop == kNever) return Decision::Blend;
    return blendedIn_[stream(pixel)] - stop >= latency_ ? Decision::Kill : Decision::InFlight;
  }
  // A fragment that check() killed and the fragment stage would not have discarded.
  void killed(std::size_t pixel) { ++killed_[stream(pixel)]; }
  // After a fragment blended: `alpha` is the pixel's accumulated opacity now (as the decision
  // reads it: the stored alpha, or the merged total's).
  void blended(std::size_t pixel, double alpha, Decision decision);

  EtCounts counts() const;

 private:
  static constexpr std::uint64_t kNever = std::numeric_limits<std::uint64_t>::max();
  // Looked up, not divided: the test runs once per fragment.
  std::size_t region(std::size_t pixel) const { return regionOf_[pixel]; }
  std::size_t stream(std::size_t pixel) const { return streamOf_[pixel]; }
  bool below(double alpha) const;

  std::uint32_t width_, height_;
  double threshold_;
  NumberFormat format_;
  bool binary32_;
  std::uint64_t latency_;
  std::uint32_t regionW_ = 1, regionH_ = 1, regionsX_ = 0, streamsX_ = 0;
  std::vector<std::uint32_t> regionOf_, streamOf_;  // per pixel
  std::vector<std::uint8_t> done_;           // per pixel: its transmittance fell below the threshold
  std::vector<std::uint16_t> doneIn_, size_;  // per region: pixels done, pixels in the image
  std::vector<std::uint64_t> stopAt_;         // per region: the tile's blend count at the stop
  std::vector<std::uint64_t> blendedIn_, killed_, inFlight_;  // per 16x16 tile
};

// Merging: the batches are the accumulation buffer's codes; the totals are kept here.
class MergeState {
 public:
  MergeState(std::uint32_t width, std::uint32_t height, const Merge& merge, BlendOperator op,
             const ChannelFormats& accumulation, const Rounding& rounding);

  // After a fragment blended into `codes`, the batch of `pixel`: merges and clears a full batch.
  // Returns the total's alpha.
  double blended(std::size_t pixel, std::uint32_t* codes);
  // Merge every partial batch left in `codes` and replace them by the totals' codes, returning
  // the totals' decoded values (4 per pixel).
  std::vector<double> finish(std::uint32_t* codes);
  std::uint64_t merges() const;
  const NumberFormat& format() const { return merge_.format; }

 private:
  void mergeBatch(std::size_t pixel, std::uint32_t* batch);

  std::uint32_t width_, height_;
  Merge merge_;
  ChannelFormats accumulation_;
  BlendUnit unit_;  // the merge: exact arithmetic in merge_.format
  std::vector<std::uint32_t> count_;   // per pixel: fragments in its open batch
  std::vector<std::uint32_t> total_;   // 4 per pixel, in merge_.format
  std::vector<std::uint32_t> merges_;  // per pixel
};

// The blend kernel behind the early-termination test and the merge: the same call as the
// kernel's (blend_kernels.h), the pixel read from the key ((pixel << 32) | splat).
template <class Blender>
class EtGate {
 public:
  EtGate(const Blender& inner, EtState& et, MergeState* merge, const NumberFormat& alphaFormat)
      : inner_(inner), et_(et), merge_(merge), alphaFormat_(alphaFormat) {}
  bool operator()(std::uint32_t* codes, const glm::vec4& colorAlpha, float alpha, std::uint64_t key) const {
    const std::size_t pixel = std::size_t(key >> 32);
    const EtState::Decision decision = et_.check(pixel);
    if (decision == EtState::Decision::Kill) {
      et_.killed(pixel);
      return false;
    }
    const bool changed = inner_(codes, colorAlpha, alpha, key);
    et_.blended(pixel, merge_ ? merge_->blended(pixel, codes) : alphaFormat_.decode(codes[3]), decision);
    return changed;
  }

 private:
  const Blender& inner_;
  EtState& et_;
  MergeState* merge_;
  const NumberFormat& alphaFormat_;
};

}  // namespace psplat::hw

#include "hwmodel/early_termination.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "core/compute_shared.h"
#include "hwmodel/et_state.h"
#include "model/error.h"

namespace psplat::hw {

double EarlyTermination::thresholdFor(bool computePolicy) const {
  if (threshold) return *threshold;
  return computePolicy ? PSPLAT_UNDER_TERMINATION : 0.0;
}

bool EarlyTermination::isDefault() const {
  return !threshold && format == binary32Format() && granularity == EtGranularity::Pixel && latency == 0;
}

double parseEtThreshold(const std::string& text, const std::string& what) {
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !(x >= 0.0 && x <= 1.0))
    throw Error(what + " \"" + text + "\" is not a transmittance threshold: give a number from 0 (off) to 1, "
                "e.g. 0.0009765625 (2^-10, the compute backend's)");
  return x;
}

EtGranularity parseEtGranularity(const std::string& text, const std::string& what) {
  if (text == "pixel") return EtGranularity::Pixel;
  if (text == "quad") return EtGranularity::Quad;
  if (text == "bin") return EtGranularity::Bin;
  if (text == "tile") return EtGranularity::Tile;
  throw Error(what + " \"" + text + "\" is not a granularity; known: pixel, quad (2x2), bin (the compute backend's), "
              "tile (16x16)");
}

int parseEtLatency(const std::string& text, const std::string& what) {
  const bool digits = !text.empty() && text.size() <= 9 && std::all_of(text.begin(), text.end(), [](char c) {
    return c >= '0' && c <= '9';
  });
  if (!digits) throw Error(what + " \"" + text + "\" is not a latency: give a whole number of fragments, 0 or more");
  return std::atoi(text.c_str());
}

Merge parseMerge(const std::string& text, const std::string& what) {
  const std::size_t colon = text.find(':');
  const std::string k = text.substr(0, colon);
  const bool digits = !k.empty() && k.size() <= 9 && std::all_of(k.begin(), k.end(), [](char c) { return c >= '0' && c <= '9'; });
  if (colon == std::string::npos || !digits || std::atoi(k.c_str()) < 1)
    throw Error(what + " \"" + text + "\" is not K:FORMAT: give a batch of K >= 1 fragments and the merge's number "
                "format, e.g. 4:fp16");
  Merge m;
  m.batch = std::atoi(k.c_str());
  m.format = parseNumberFormat(text.substr(colon + 1), what + "'s FORMAT");
  return m;
}

const char* toString(EtGranularity g) {
  switch (g) {
    case EtGranularity::Pixel: return "pixel";
    case EtGranularity::Quad: return "quad";
    case EtGranularity::Bin: return "bin";
    case EtGranularity::Tile: return "tile";
  }
  return "?";
}

std::string toString(const Merge& m) { return m.enabled() ? std::to_string(m.batch) + ":" + m.format.name() : "none"; }

void checkEarlyTermination(const EarlyTermination& et, BlendOperator op, bool computePolicy, int tileSize) {
  if (et.isDefault()) return;
  if (op != BlendOperator::Under)
    throw Error(std::string("early termination applies to front-to-back compositing (under), not ") + toString(op) +
                (op == BlendOperator::Additive ? ", which has no transmittance"
                                               : ", which composites back to front, where no fragment knows what "
                                                 "will lie in front of it") +
                "; drop the early-termination settings or composite under");
  if (!computePolicy && !et.threshold)
    throw Error("the blend unit terminates early only when given a threshold (EarlyTermination::threshold); its "
                "format, granularity and latency alone do nothing");
  if (et.thresholdFor(computePolicy) > 0.0 && tileSize % kEtTilePixels != 0)
    throw Error("early termination counts its latency in 16x16 tiles, which SplatUnitConfig::tileSize " +
                std::to_string(tileSize) + " does not divide; give a multiple of 16");
}

// EtState

EtState::EtState(std::uint32_t width, std::uint32_t height, double threshold, const EarlyTermination& et,
                 std::uint32_t binWidth)
    : width_(width), height_(height), threshold_(threshold), format_(et.format),
      binary32_(et.format == binary32Format()), latency_(std::uint64_t(et.latency)) {
  switch (et.granularity) {
    case EtGranularity::Pixel: break;
    case EtGranularity::Quad: regionW_ = regionH_ = 2; break;
    case EtGranularity::Bin: regionW_ = binWidth, regionH_ = PSPLAT_BIN_PIXELS / binWidth; break;
    case EtGranularity::Tile: regionW_ = regionH_ = kEtTilePixels; break;
  }
  regionsX_ = (width + regionW_ - 1) / regionW_;
  const std::uint32_t regionsY = (height + regionH_ - 1) / regionH_;
  streamsX_ = (width + kEtTilePixels - 1) / kEtTilePixels;
  const std::size_t streams = std::size_t(streamsX_) * ((height + kEtTilePixels - 1) / kEtTilePixels);
  streamOf_.resize(std::size_t(width) * height);
  for (std::size_t p = 0; p < streamOf_.size(); ++p)
    streamOf_[p] = std::uint32_t((p / width / kEtTilePixels) * streamsX_ + p % width / kEtTilePixels);
  blendedIn_.assign(streams, 0);
  killed_.assign(streams, 0);
  inFlight_.assign(streams, 0);
  if (!terminates()) return;
  regionOf_.resize(streamOf_.size());
  for (std::size_t p = 0; p < regionOf_.size(); ++p)
    regionOf_[p] = std::uint32_t((p / width / regionH_) * regionsX_ + p % width / regionW_);
  done_.assign(std::size_t(width) * height, 0);
  doneIn_.assign(std::size_t(regionsX_) * regionsY, 0);
  stopAt_.assign(doneIn_.size(), kNever);
  size_.assign(doneIn_.size(), 0);
  for (std::size_t p = 0; p < done_.size(); ++p) ++size_[region(p)];
}

bool EtState::below(double alpha) const {
  // 1 - alpha in double is float32's 1.0f - alpha rounded once when alpha is a float32 (53 >=
  // 2 * 24 + 2 bits: the double rounding is innocuous), so binary32 reads what the shader does.
  const double transmittance = 1.0 - alpha;
  if (binary32_) return double(float(transmittance)) < threshold_;
  return format_.decode(format_.encode(transmittance, Rounding{})) < threshold_;
}

void EtState::blended(std::size_t pixel, double alpha, Decision decision) {
  const std::size_t s = stream(pixel);
  ++blendedIn_[s];
  if (decision == Decision::InFlight) ++inFlight_[s];
  if (!terminates() || done_[pixel] || !below(alpha)) return;
  done_[pixel] = 1;
  const std::size_t r = region(pixel);
  if (++doneIn_[r] == size_[r]) stopAt_[r] = blendedIn_[s];
}

EtCounts EtState::counts() const {
  EtCounts c;
  c.terminates = terminates();
  for (std::size_t s = 0; s < blendedIn_.size(); ++s) {
    c.fragmentsBlended += blendedIn_[s];
    c.fragmentsKilledEt += killed_[s];
    c.fragmentsInFlightAfterStop += inFlight_[s];
  }
  return c;
}

// MergeState

namespace {

BlendOperator mergeOperator(BlendOperator op) {
  // The batch's stored colour is premultiplied under every operator (over-straight's too).
  return op == BlendOperator::OverStraight ? BlendOperator::OverPremultiplied : op;
}

}  // namespace

MergeState::MergeState(std::uint32_t width, std::uint32_t height, const Merge& merge, BlendOperator op,
                       const ChannelFormats& accumulation, const Rounding& rounding)
    : width_(width), height_(height), merge_(merge), accumulation_(accumulation),
      unit_(mergeOperator(op), ArithmeticPolicy::Exact, {merge.format, merge.format, merge.format, merge.format},
            rounding),
      count_(std::size_t(width) * height, 0), total_(count_.size() * 4, 0), merges_(count_.size(), 0) {}

void MergeState::mergeBatch(std::size_t pixel, std::uint32_t* batch) {
  // The partial pair enters the merge unit as float32, like a fragment's output.
  std::array<float, 4> source;
  for (int c = 0; c < 4; ++c) source[c] = float(accumulation_[c].decode(batch[c]));
  std::array<std::uint32_t, 4> total;
  std::copy_n(&total_[pixel * 4], 4, total.begin());
  unit_.blend(source, total, (std::uint64_t(pixel) << 24) | merges_[pixel]);
  std::copy_n(total.begin(), 4, &total_[pixel * 4]);
  ++merges_[pixel];
  for (int c = 0; c < 4; ++c) batch[c] = accumulation_[c].encode(0.0, Rounding{});
  count_[pixel] = 0;
}

double MergeState::blended(std::size_t pixel, std::uint32_t* codes) {
  if (++count_[pixel] == std::uint32_t(merge_.batch)) mergeBatch(pixel, codes);
  return merge_.format.decode(total_[pixel * 4 + 3]);
}

std::vector<double> MergeState::finish(std::uint32_t* codes) {
  std::vector<double> values(total_.size());
  for (std::size_t p = 0; p < count_.size(); ++p) {
    if (count_[p]) mergeBatch(p, &codes[p * 4]);
    for (int c = 0; c < 4; ++c) {
      codes[p * 4 + c] = total_[p * 4 + c];
      values[p * 4 + c] = merge_.format.decode(total_[p * 4 + c]);
    }
  }
  return values;
}

std::uint64_t MergeState::merges() const {
  std::uint64_t n = 0;
  for (std::uint32_t m : merges_) n += m;
  return n;
}

}  // namespace psplat::hw

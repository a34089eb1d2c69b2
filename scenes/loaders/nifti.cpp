#include "scenes/loaders/nifti.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

#include "scenes/loaders/raw_data.h"
#include <psplat/scene.h>
#include "model/error.h"

namespace psplat {
namespace {

constexpr std::size_t kHeaderBytes = 348;

// Byte offsets of the NIfTI-1 header fields psplat uses (nifti1.h).
constexpr std::size_t kDim = 40, kDatatype = 70, kPixdim = 76, kVoxOffset = 108, kSclSlope = 112,
                      kSclInter = 116, kQformCode = 252, kSformCode = 254, kQuatern = 256, kQoffset = 268,
                      kSrow = 280, kMagic = 344;

struct HeaderReader {
  const std::uint8_t* bytes;
  bool swap;
  template <typename T>
  T get(std::size_t offset) const {
    std::uint8_t b[sizeof(T)];
    std::memcpy(b, bytes + offset, sizeof(T));
    if (swap)
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
    T v;
    std::memcpy(&v, b, sizeof(T));
    return v;
  }
};

SampleType datatype(std::int16_t code, const std::string& origin) {
  switch (code) {
    case 2: return SampleType::UInt8;
    case 4: return SampleType::Int16;
    case 8: return SampleType::Int32;
    case 16: return SampleType::Float32;
    case 64: return SampleType::Float64;
    case 256: return SampleType::Int8;
    case 512: return SampleType::UInt16;
    case 768: return SampleType::UInt32;
    default:
      throw Error(origin + ": NIfTI datatype " + std::to_string(code) +
                  " is not supported; psplat reads 8, 16 and 32-bit integers, float32 and float64 scalars");
  }
}

}  // namespace

Volume parseNifti(const std::uint8_t* data, std::size_t size, const std::string& origin) {
  Bytes inflated;
  if (isGzip(data, size)) {
    inflated = inflateBounded(data, size, memoryLimitBytes(), origin);
    data = inflated.data();
    size = inflated.size();
  }
  if (size < kHeaderBytes)
    throw Error(origin + ": is " + std::to_string(size) + " bytes, shorter than a NIfTI-1 header (348 bytes)");
  std::int32_t sizeofHdr;
  std::memcpy(&sizeofHdr, data, 4);
  HeaderReader h{data, false};
  if (sizeofHdr != 348) {
    h.swap = true;
    if (h.get<std::int32_t>(0) != 348) {
      if (sizeofHdr == 540 || h.get<std::int32_t>(0) == 540)
        throw Error(origin + ": is a NIfTI-2 file; psplat reads NIfTI-1");
      throw Error(origin + ": is not a NIfTI-1 file (sizeof_hdr is " + std::to_string(sizeofHdr) + ", not 348)");
    }
  }
  if (std::memcmp(data + kMagic, "n+1\0", 4) != 0) {
    if (std::memcmp(data + kMagic, "ni1\0", 4) == 0)
      throw Error(origin + ": is a NIfTI-1 header with a separate .img file; psplat reads single-file .nii");
    throw Error(origin + ": has no NIfTI-1 magic \"n+1\" at byte 344");
  }
  const std::int16_t rank = h.get<std::int16_t>(kDim);
  if (rank < 2 || rank > 7)
    throw Error(origin + ": NIfTI dim[0] is " + std::to_string(rank) + "; it must lie in [2, 7]");
  Volume volume;
  volume.origin = origin;
  std::size_t count = 1;
  for (int a = 1; a <= rank; ++a) {
    const std::int16_t n = h.get<std::int16_t>(kDim + 2 * a);
    if (n < 1) throw Error(origin + ": NIfTI dim[" + std::to_string(a) + "] is " + std::to_string(n) + "; it must be >= 1");
    if (a <= 3) {
      volume.size[a - 1] = std::size_t(n);
      count = checkedProduct(count, std::size_t(n), origin, "the sample count");
    }
  }
  const SampleType type = datatype(h.get<std::int16_t>(kDatatype), origin);
  const std::size_t rawBytes = checkedProduct(count, sampleBytes(type), origin, "the data size");
  requireMemory(checkedProduct(count, sizeof(float), origin, "the sample array"), origin, "the sample array");
  const float voxOffset = h.get<float>(kVoxOffset);
  if (!(voxOffset >= float(kHeaderBytes)) || !std::isfinite(voxOffset))
    throw Error(origin + ": NIfTI vox_offset is " + std::to_string(voxOffset) + "; it must be at least 348");
  if (!(double(voxOffset) <= double(size)))
    throw Error(origin + ": is shorter than its header says: vox_offset " + std::to_string(voxOffset) +
                " lies past the end of its " + std::to_string(size) + " bytes");
  const std::size_t offset = std::size_t(voxOffset);
  if (offset > size || rawBytes > size - offset)
    throw Error(origin + ": is shorter than its header says: " + std::to_string(size > offset ? size - offset : 0) +
                " bytes of data after vox_offset " + std::to_string(offset) + ", " + std::to_string(rawBytes) +
                " expected");
  for (int a = 0; a < 3; ++a) {
    const float p = std::fabs(h.get<float>(kPixdim + 4 * (a + 1)));
    if (a < rank && !(p > 0.0f && std::isfinite(p)))
      throw Error(origin + ": NIfTI pixdim[" + std::to_string(a + 1) + "] is " + std::to_string(p) +
                  "; voxel sizes must be positive and finite");
    volume.spacing[a] = a < rank ? double(p) : 1.0;
  }
  // Orientation: the sform's columns when present, else the qform's quaternion (nifti1.h, method 2
  // and 3); a file with neither stays axis-aligned.
  // With either transform, world space is NIfTI's right-anterior-superior (nifti1.h).
  volume.anatomical = h.get<std::int16_t>(kSformCode) > 0 || h.get<std::int16_t>(kQformCode) > 0;
  if (h.get<std::int16_t>(kSformCode) > 0) {
    glm::dvec3 column[3];
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) column[c][r] = h.get<float>(kSrow + 16 * r + 4 * c);
      volume.position[r] = h.get<float>(kSrow + 16 * r + 12);
    }
    for (int c = 0; c < 3; ++c) {
      const double length = glm::length(column[c]);
      if (!(length > 0.0) || !std::isfinite(length))
        throw Error(origin + ": NIfTI sform column " + std::to_string(c) + " is degenerate");
      volume.spacing[c] = length;
      volume.axes[c] = column[c] / length;
    }
  } else if (h.get<std::int16_t>(kQformCode) > 0) {
    const double b = h.get<float>(kQuatern), c = h.get<float>(kQuatern + 4), d = h.get<float>(kQuatern + 8);
    const double a = std::sqrt(std::max(0.0, 1.0 - (b * b + c * c + d * d)));
    const double qfac = h.get<float>(kPixdim) < 0.0f ? -1.0 : 1.0;
    volume.axes[0] = {a * a + b * b - c * c - d * d, 2 * (b * c + a * d), 2 * (b * d - a * c)};
    volume.axes[1] = {2 * (b * c - a * d), a * a + c * c - b * b - d * d, 2 * (c * d + a * b)};
    volume.axes[2] = glm::dvec3(2 * (b * d + a * c), 2 * (c * d - a * b), a * a + d * d - c * c - b * b) * qfac;
    for (int r = 0; r < 3; ++r) volume.position[r] = h.get<float>(kQoffset + 4 * r);
    if (!std::isfinite(glm::dot(volume.position, volume.position)) || !std::isfinite(a))
      throw Error(origin + ": NIfTI qform is not finite");
  }
  const bool fileBigEndian = (std::endian::native == std::endian::little) == h.swap;
  volume.samples = decodeSamples(data + offset, count, type, fileBigEndian, origin);
  // scl_slope == 0 means "no scaling" (nifti1.h).
  const float slope = h.get<float>(kSclSlope), inter = h.get<float>(kSclInter);
  if (slope != 0.0f && std::isfinite(slope) && std::isfinite(inter) && !(slope == 1.0f && inter == 0.0f))
    for (float& v : volume.samples) v = v * slope + inter;
  return volume;
}

Volume loadNifti(const std::string& path) {
  const Bytes bytes = readFileBytes(path);
  return parseNifti(bytes.data(), bytes.size(), path);
}

}  // namespace psplat

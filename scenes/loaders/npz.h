// numpy's .npz (a zip archive of .npy arrays, as numpy.savez and savez_compressed write it):
// the zip's central directory and local headers, entries stored or deflated, zip64 sizes; .npy
// format versions 1 to 3 with a little- or big-endian integer or float dtype in C order. A 2D
// array is a height field (x along its last axis, rows along its first).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "scenes/loaders/raw_data.h"
#include "scenes/loaders/volume.h"
#include "scenes/loaders/zip.h"

namespace psplat {

// One .npy array: its header and its samples as floats.
struct NpyArray {
  SampleType type = SampleType::Float64;
  std::vector<std::size_t> shape;  // numpy's order: the last axis varies fastest
  std::vector<float> samples;
};

// Parse a .npy held in memory; `origin` names it in messages ("x.npz: array elevation").
NpyArray parseNpy(const std::uint8_t* data, std::size_t size, const std::string& origin);

// The arrays of a .npz held in memory (the bytes must outlive it). Entries are found through
// the central directory; each one's local header is checked when it is read.
class NpzArchive {
 public:
  NpzArchive(const std::uint8_t* data, std::size_t size, std::string origin);

  // Array names: the entries' names without ".npy", in the archive's order.
  std::vector<std::string> names() const;
  bool has(const std::string& name) const;
  // The array `name`; Error naming the file and the arrays it holds when there is none.
  NpyArray array(const std::string& name) const;
  // Its .npy bytes, inflated and checked against the entry's CRC-32.
  Bytes npy(const std::string& name) const;

 private:
  Bytes contents(const loaders::detail::ZipEntry& entry) const;

  const std::uint8_t* data_;
  std::size_t size_;
  std::string origin_;
  std::vector<loaders::detail::ZipEntry> entries_;
};

// The height field in array `array` of a .npz in memory. Spacing: matplotlib's sample DEMs
// (jacksboro_fault_dem.npz) carry their cell size in degrees as scalar arrays `dx` and `dy`
// with the latitude `ymin`; when all three are there, x = 111200 dx cos(ymin) and
// y = 111200 dy metres (matplotlib's own conversion, in its hillshading example). Otherwise 1.
Volume parseNpzHeightField(const std::uint8_t* data, std::size_t size, const std::string& origin,
                           const std::string& array);

Volume loadNpz(const std::string& path, const std::string& array);

}  // namespace psplat

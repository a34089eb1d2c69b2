// zip archives as numpy's .npz holds them: the end of central directory record (and zip64's),
// the central directory's entries (with zip64 sizes and offsets), and each entry's local header
// before its data, stored or deflated, checked against its CRC-32. One disk only; no encryption.
// Internal to psplat's loaders.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "scenes/loaders/raw_data.h"

namespace psplat::loaders::detail {

// One entry of the central directory.
struct ZipEntry {
  std::string name;  // as stored, "elevation.npy"
  std::uint16_t flags = 0, method = 0;
  std::uint32_t crc = 0;
  std::uint64_t compressedSize = 0, size = 0, localHeader = 0;
};

// The entries of the zip archive at `data`, in the central directory's order. Errors name
// `origin`; nothing is read past `size`.
std::vector<ZipEntry> readZipDirectory(const std::uint8_t* data, std::size_t size, const std::string& origin);

// `entry`'s data, found through its local header, inflated when deflated (within
// memoryLimitBytes()) and checked against its CRC-32. Errors name `origin` and the entry.
Bytes readZipEntry(const std::uint8_t* data, std::size_t size, const ZipEntry& entry, const std::string& origin);

}  // namespace psplat::loaders::detail

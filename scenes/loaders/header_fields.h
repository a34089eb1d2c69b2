// Header fields of untrusted binary files, for the loaders that read them byte by byte (tar, zip,
// .npy, property lists): little-endian integers, the bounds check before each read, and the
// printable excerpt of a field that a refusal quotes. Internal to psplat's loaders.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace psplat::loaders::detail {

inline std::uint16_t le16(const std::uint8_t* p) { return std::uint16_t(p[0] | (p[1] << 8)); }
inline std::uint32_t le32(const std::uint8_t* p) {
  return std::uint32_t(le16(p)) | (std::uint32_t(le16(p + 2)) << 16);
}
inline std::uint64_t le64(const std::uint8_t* p) {
  return std::uint64_t(le32(p)) | (std::uint64_t(le32(p + 4)) << 32);
}

// Whether [offset, offset + length) lies within a buffer of `size` bytes.
inline bool within(std::uint64_t offset, std::uint64_t length, std::size_t size) {
  return offset <= size && length <= size - offset;
}

// Printable text of a field for messages: at most `most` characters, bytes outside ASCII (and
// control characters) shown as '?', "..." when it was cut.
inline std::string shown(const std::string& s, std::size_t most = 60) {
  std::string out;
  for (char c : s.substr(0, most)) out += (c >= 32 && c < 127) ? c : '?';
  if (s.size() > most) out += "...";
  return out;
}

}  // namespace psplat::loaders::detail

// Small data files written by the tests themselves (in the test's own folder, temp_folder.h),
// gzip streams and raw bytes for them, and the message of the psplat::Error a call throws
// (error_of.h).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <zlib.h>

#include <glm/glm.hpp>

#include <psplat/scene.h>
#include "tests/common/error_of.h"
#include "tests/common/temp_folder.h"
#include "model/error.h"

namespace psplat::test {

// `raw` deflated by zlib with `windowBits` (15 + 16: a gzip stream; -15: no wrapper).
inline std::string deflated(const std::string& raw, int windowBits) {
  z_stream z{};
  deflateInit2(&z, 6, Z_DEFLATED, windowBits, 8, Z_DEFAULT_STRATEGY);
  std::string out(deflateBound(&z, uLong(raw.size())) + 32, '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(raw.data()));
  z.avail_in = uInt(raw.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = uInt(out.size());
  deflate(&z, Z_FINISH);
  out.resize(z.total_out);
  deflateEnd(&z);
  return out;
}
// `raw` compressed as a gzip stream, as .nii.gz files and NRRD's gzip encoding hold it.
inline std::string gzip(const std::string& raw) { return deflated(raw, 15 + 16); }

// `raw` as a raw deflate stream (no wrapper), as a zip entry holds it.
inline std::string rawDeflate(const std::string& raw) { return deflated(raw, -15); }

inline std::string le16(std::uint32_t v) { return {char(v & 0xff), char((v >> 8) & 0xff)}; }
inline std::string le32(std::uint32_t v) { return le16(v & 0xffff) + le16(v >> 16); }

// One tar (ustar) entry: its 512-byte header and its data padded to 512 bytes.
inline std::string tarEntry(const std::string& name, const std::string& data, char type = '0') {
  std::string h(512, '\0');
  auto put = [&](std::size_t at, const std::string& text) { h.replace(at, text.size(), text); };
  auto octal = [](std::uint64_t v, int digits) {
    std::string s(std::size_t(digits), '0');
    for (int i = digits - 1; i >= 0; --i, v /= 8) s[std::size_t(i)] = char('0' + v % 8);
    return s;
  };
  put(0, name.substr(0, 100));
  put(100, "0000644");
  put(108, "0000000");
  put(116, "0000000");
  put(124, octal(data.size(), 11));
  put(136, octal(0, 11));
  h[156] = type;
  put(257, std::string("ustar\0", 6) + "00");
  put(148, "        ");
  unsigned sum = 0;
  for (unsigned char c : h) sum += c;
  put(148, octal(sum, 6) + std::string("\0 ", 2));
  return h + data + std::string((512 - data.size() % 512) % 512, '\0');
}

// A tar archive of `entries` (made by tarEntry) and the two zero blocks that end it.
inline std::string tarArchive(const std::vector<std::string>& entries) {
  std::string out;
  for (const auto& e : entries) out += e;
  return out + std::string(1024, '\0');
}

// A zip archive: each item stored or deflated, local headers, central directory, end record.
struct ZipItem {
  std::string name;
  std::string data;
  bool deflate = true;
};
inline std::string zipArchive(const std::vector<ZipItem>& items) {
  std::string body, directory;
  for (const ZipItem& item : items) {
    const std::string stored = item.deflate ? rawDeflate(item.data) : item.data;
    const std::uint32_t crc = std::uint32_t(crc32(0L, reinterpret_cast<const Bytef*>(item.data.data()), uInt(item.data.size())));
    const std::uint32_t offset = std::uint32_t(body.size());
    const std::string common = le16(20) + le16(0) + le16(item.deflate ? 8 : 0) + le16(0) + le16(0x21) + le32(crc) +
                               le32(std::uint32_t(stored.size())) + le32(std::uint32_t(item.data.size())) +
                               le16(std::uint32_t(item.name.size())) + le16(0);
    body += le32(0x04034b50) + common + item.name + stored;
    directory += le32(0x02014b50) + le16(20) + common + le16(0) + le16(0) + le16(0) + le32(0) + le32(offset) + item.name;
  }
  return body + directory + le32(0x06054b50) + le16(0) + le16(0) + le16(std::uint32_t(items.size())) +
         le16(std::uint32_t(items.size())) + le32(std::uint32_t(directory.size())) + le32(std::uint32_t(body.size())) +
         le16(0);
}

// A .npy file (format 1.0): the header numpy writes, padded to 64 bytes, then `data`.
inline std::string npyFile(const std::string& descr, const std::string& shape, const std::string& data,
                           const std::string& fortran = "False") {
  std::string header = "{'descr': '" + descr + "', 'fortran_order': " + fortran + ", 'shape': " + shape + ", }";
  const std::size_t total = 10 + header.size() + 1;
  header += std::string((64 - total % 64) % 64, ' ') + "\n";
  return std::string("\x93NUMPY\x01\x00", 8) + le16(std::uint32_t(header.size())) + header + data;
}

template <typename T>
std::string bytesOf(const std::vector<T>& values) {
  std::string s(values.size() * sizeof(T), '\0');
  if (!values.empty()) std::memcpy(s.data(), values.data(), s.size());
  return s;
}

inline std::string sharedData(const std::string& name) { return std::string(PSPLAT_SHARED_DIR) + "/data/" + name; }

// The largest absolute difference of two 3x3 matrices' entries (covariances of loaded shapes).
inline double largestDifference(const glm::dmat3& a, const glm::dmat3& b) {
  double worst = 0.0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) worst = std::max(worst, std::abs(a[c][r] - b[c][r]));
  return worst;
}

}  // namespace psplat::test

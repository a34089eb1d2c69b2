// The tar reader of tar.h: header checksums, numeric fields, long names and pax records, each
// entry's data bounded by the archive's size.
#include "scenes/loaders/tar.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include <psplat/scene.h>
#include "scenes/loaders/header_fields.h"
#include "model/error.h"

namespace psplat::loaders::detail {
namespace {

constexpr std::size_t kBlock = 512;

std::string cString(const std::uint8_t* p, std::size_t n) {
  std::size_t len = 0;
  while (len < n && p[len] != 0) ++len;
  return std::string(reinterpret_cast<const char*>(p), len);
}

// A numeric header field: octal digits between optional spaces and a NUL or space terminator,
// or GNU's base-256 (the first byte's top bit set, then big-endian bytes).
bool tarNumber(const std::uint8_t* p, std::size_t n, std::uint64_t& out) {
  out = 0;
  if (p[0] & 0x80) {
    if (p[0] & 0x40) return false;  // negative
    out = p[0] & 0x3f;
    for (std::size_t i = 1; i < n; ++i) {
      if (out >> 56) return false;
      out = (out << 8) | p[i];
    }
    return true;
  }
  std::size_t i = 0;
  while (i < n && p[i] == ' ') ++i;
  bool digits = false;
  for (; i < n && p[i] >= '0' && p[i] <= '7'; ++i) {
    if (out >> 61) return false;
    out = out * 8 + std::uint64_t(p[i] - '0');
    digits = true;
  }
  for (; i < n; ++i)
    if (p[i] != 0 && p[i] != ' ') return false;
  return digits;
}

bool headerChecksumMatches(const std::uint8_t* h) {
  std::uint64_t stored = 0;
  if (!tarNumber(h + 148, 8, stored)) return false;
  std::uint64_t unsignedSum = 0;
  std::int64_t signedSum = 0;
  for (std::size_t i = 0; i < kBlock; ++i) {
    const bool inField = i >= 148 && i < 156;
    unsignedSum += inField ? 32u : h[i];
    signedSum += inField ? 32 : std::int8_t(h[i]);
  }
  return stored == unsignedSum || std::int64_t(stored) == signedSum;
}

// The "path" and "size" records of a pax extended header: "LENGTH key=value\n" each.
void readPax(const std::uint8_t* p, std::size_t n, std::string& path, bool& havePath, std::uint64_t& size,
             bool& haveSize, const std::string& where) {
  std::size_t pos = 0;
  while (pos < n) {
    if (p[pos] == 0) break;  // padding
    std::size_t length = 0, i = pos;
    while (i < n && p[i] >= '0' && p[i] <= '9' && length < n) length = length * 10 + std::size_t(p[i++] - '0');
    if (i == pos || i >= n || p[i] != ' ' || length <= i - pos + 1 || length > n - pos || p[pos + length - 1] != '\n')
      throw Error(where + " is malformed at byte " + std::to_string(pos) + " of its records");
    const std::string record(reinterpret_cast<const char*>(p + i + 1), pos + length - 1 - (i + 1));
    const std::size_t eq = record.find('=');
    if (eq == std::string::npos) throw Error(where + " has a record without '=' at byte " + std::to_string(pos));
    const std::string key = record.substr(0, eq), value = record.substr(eq + 1);
    if (key == "path") {
      path = value;
      havePath = true;
    } else if (key == "size") {
      char* end = nullptr;
      errno = 0;
      const unsigned long long v = std::strtoull(value.c_str(), &end, 10);
      if (value.empty() || value[0] == '-' || *end != '\0' || errno == ERANGE)
        throw Error(where + " has size \"" + shown(value) + "\", not a whole number");
      size = v;
      haveSize = true;
    }
    pos += length;
  }
}

}  // namespace

std::string withoutDotSlash(std::string name) {
  while (name.size() >= 2 && name[0] == '.' && name[1] == '/') name.erase(0, 2);
  return name;
}

std::map<std::string, TarEntry> readTar(const std::uint8_t* data, std::size_t size, bool wasGzip,
                                        const std::string& origin) {
  std::map<std::string, TarEntry> entries;
  std::string longName, paxPath;
  bool haveLongName = false, havePaxPath = false, havePaxSize = false;
  std::uint64_t paxSize = 0;
  std::size_t pos = 0, headers = 0;
  const std::string notTar = wasGzip ? ": the gzip'd data is not a tar archive" : ": is neither gzip'd nor a tar archive";
  while (pos < size) {
    const std::string at = " at byte " + std::to_string(pos) + " of the tar archive";
    if (size - pos < kBlock) {
      if (headers == 0)
        throw Error(origin + notTar + " (" + std::to_string(size) + " bytes, less than one 512-byte tar header)");
      throw Error(origin + ": the tar archive is truncated: " + std::to_string(size - pos) +
                  " bytes follow its last entry, less than a 512-byte header");
    }
    const std::uint8_t* h = data + pos;
    bool zero = true;
    for (std::size_t i = 0; i < kBlock && zero; ++i) zero = h[i] == 0;
    if (zero) break;  // the end-of-archive blocks
    if (!headerChecksumMatches(h)) {
      if (headers == 0) throw Error(origin + notTar + " (the first 512-byte header's checksum does not match)");
      throw Error(origin + ": the tar header" + at + " has a checksum that does not match; the archive is corrupt");
    }
    std::string name;
    if (haveLongName) {
      name = longName;
    } else if (havePaxPath) {
      name = paxPath;
    } else {
      name = cString(h, 100);
      // POSIX ustar ("ustar\0") has a name prefix; GNU's "ustar  \0" keeps other fields there.
      const std::string prefix = cString(h + 345, 155);
      if (std::memcmp(h + 257, "ustar\0", 6) == 0 && !prefix.empty()) name = prefix + "/" + name;
    }
    name = withoutDotSlash(name);
    std::uint64_t entrySize = 0;
    if (!tarNumber(h + 124, 12, entrySize))
      throw Error(origin + ": the tar header of \"" + shown(name) + "\"" + at + " has size field \"" +
                  shown(cString(h + 124, 12)) + "\", not an octal number");
    if (havePaxSize) entrySize = paxSize;
    const std::size_t dataStart = pos + kBlock;
    if (entrySize > size - dataStart)
      throw Error(origin + ": the tar archive is truncated: entry \"" + shown(name) + "\" holds " +
                  std::to_string(entrySize) + " bytes, but only " + std::to_string(size - dataStart) +
                  " follow its header");
    const std::size_t n = std::size_t(entrySize);
    const char type = char(h[156]);
    if (type == 'L') {  // GNU: the next entry's long name
      longName = cString(data + dataStart, n);
      haveLongName = true;
    } else if (type == 'x') {  // pax: the next entry's path and size
      readPax(data + dataStart, n, paxPath, havePaxPath, paxSize, havePaxSize,
              origin + ": the pax header" + at);
    } else if (type == 'g' || type == 'K') {
      // a global pax header or a GNU long link name: nothing psplat needs
    } else {
      if (type == '0' || type == '\0' || type == '7') entries[name] = TarEntry{name, dataStart, n};
      haveLongName = havePaxPath = havePaxSize = false;
    }
    ++headers;
    const std::size_t padded = n + (kBlock - n % kBlock) % kBlock;
    pos = padded > size - dataStart ? size : dataStart + padded;  // the last entry's padding may be cut
  }
  return entries;
}

}  // namespace psplat::loaders::detail

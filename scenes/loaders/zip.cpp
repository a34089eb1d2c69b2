// The zip reader of zip.h: the records located and bounds-checked before each read, zip64's
// fields where the 32-bit ones say so, the data stored or inflated through raw_data.h.
#include "scenes/loaders/zip.h"

#include <algorithm>

#include <zlib.h>

#include <psplat/scene.h>
#include "scenes/loaders/header_fields.h"
#include "model/error.h"

namespace psplat::loaders::detail {
namespace {

std::string hex32(std::uint32_t v) {
  static const char* digits = "0123456789abcdef";
  std::string s = "0x";
  for (int shift = 28; shift >= 0; shift -= 4) s += digits[(v >> shift) & 0xf];
  return s;
}

}  // namespace

std::vector<ZipEntry> readZipDirectory(const std::uint8_t* data, std::size_t size, const std::string& origin) {
  std::vector<ZipEntry> entries;
  const std::string notZip = origin + ": is not a zip archive (.npz): ";
  // The end of central directory record: 22 bytes and a comment of up to 65535, at the end.
  if (size < 22) throw Error(notZip + "it is only " + std::to_string(size) + " bytes long");
  std::size_t eocd = size - 22;
  const std::size_t lowest = size - 22 > 65535 ? size - 22 - 65535 : 0;
  while (le32(data + eocd) != 0x06054b50) {
    if (eocd == lowest) throw Error(notZip + "it has no end of central directory record");
    --eocd;
  }
  const std::uint8_t* e = data + eocd;
  std::uint64_t count = le16(e + 10), cdSize = le32(e + 12), cdOffset = le32(e + 16);
  if (le16(e + 4) != 0 || le16(e + 6) != 0 || le16(e + 8) != le16(e + 10))
    throw Error(origin + ": is a zip archive split over several disks, which psplat does not read");
  if (count == 0xffff || cdSize == 0xffffffffu || cdOffset == 0xffffffffu) {
    // zip64: a locator just before the record points at the zip64 end of central directory.
    if (eocd < 20 || le32(data + eocd - 20) != 0x07064b50)
      throw Error(origin + ": the zip's end of central directory says zip64, but no zip64 locator precedes it");
    const std::uint64_t at = le64(data + eocd - 20 + 8);
    if (!within(at, 56, size) || le32(data + at) != 0x06064b50)
      throw Error(origin + ": the zip64 end of central directory record at byte " + std::to_string(at) +
                  " is missing or damaged");
    count = le64(data + at + 32);
    cdSize = le64(data + at + 40);
    cdOffset = le64(data + at + 48);
  }
  if (!within(cdOffset, cdSize, size))
    throw Error(origin + ": the zip's central directory (" + std::to_string(cdSize) + " bytes at byte " +
                std::to_string(cdOffset) + ") lies outside the file's " + std::to_string(size) + " bytes; it is truncated");
  if (count > cdSize / 46)
    throw Error(origin + ": the zip's central directory of " + std::to_string(cdSize) + " bytes cannot hold the " +
                std::to_string(count) + " entries it says");
  std::size_t pos = std::size_t(cdOffset);
  const std::size_t cdEnd = std::size_t(cdOffset + cdSize);
  for (std::uint64_t i = 0; i < count; ++i) {
    const std::string at = " (entry " + std::to_string(i) + ", at byte " + std::to_string(pos) + ")";
    if (!within(pos, 46, cdEnd) || le32(data + pos) != 0x02014b50)
      throw Error(origin + ": the zip's central directory is damaged" + at);
    const std::uint8_t* c = data + pos;
    const std::size_t nameLength = le16(c + 28), extraLength = le16(c + 30), commentLength = le16(c + 32);
    if (!within(pos + 46, std::uint64_t(nameLength) + extraLength + commentLength, cdEnd))
      throw Error(origin + ": the zip's central directory ends inside an entry" + at);
    ZipEntry entry;
    entry.flags = le16(c + 8);
    entry.method = le16(c + 10);
    entry.crc = le32(c + 16);
    entry.compressedSize = le32(c + 20);
    entry.size = le32(c + 24);
    entry.localHeader = le32(c + 42);
    entry.name.assign(reinterpret_cast<const char*>(c + 46), nameLength);
    // zip64 sizes and offset, in this order, for the fields that hold 0xffffffff.
    const bool needSize = entry.size == 0xffffffffu, needCompressed = entry.compressedSize == 0xffffffffu,
               needOffset = entry.localHeader == 0xffffffffu;
    bool found = false;
    for (std::size_t x = pos + 46 + nameLength, xEnd = x + extraLength; x + 4 <= xEnd;) {
      const std::size_t id = le16(data + x), length = le16(data + x + 2);
      if (length > xEnd - x - 4) break;
      if (id == 0x0001) {
        std::size_t f = x + 4;
        const std::size_t fEnd = f + length;
        auto next = [&](std::uint64_t& field) {
          if (f + 8 > fEnd)
            throw Error(origin + ": the zip64 field of entry \"" + shown(entry.name) + "\" is too short");
          field = le64(data + f);
          f += 8;
        };
        if (needSize) next(entry.size);
        if (needCompressed) next(entry.compressedSize);
        if (needOffset) next(entry.localHeader);
        found = true;
      }
      x += 4 + length;
    }
    if ((needSize || needCompressed || needOffset) && !found)
      throw Error(origin + ": entry \"" + shown(entry.name) + "\" says zip64 sizes but has no zip64 field");
    entries.push_back(entry);
    pos += 46 + nameLength + extraLength + commentLength;
  }
  return entries;
}

Bytes readZipEntry(const std::uint8_t* data, std::size_t size, const ZipEntry& e, const std::string& origin) {
  const std::string where = origin + ": entry \"" + shown(e.name) + "\"";
  if (e.flags & 1) throw Error(where + " is encrypted, which psplat does not read");
  if (e.method != 0 && e.method != 8)
    throw Error(where + " uses zip compression method " + std::to_string(e.method) +
                "; psplat reads stored (0) and deflated (8) entries");
  if (!within(e.localHeader, 30, size) || le32(data + e.localHeader) != 0x04034b50)
    throw Error(where + " has no zip local header at byte " + std::to_string(e.localHeader) +
                (within(e.localHeader, 4, size) ? " (the signature there is " + hex32(le32(data + e.localHeader)) +
                                                       ", not 0x04034b50)"
                                                 : ", past the end of the file"));
  const std::uint8_t* l = data + e.localHeader;
  const std::size_t nameLength = le16(l + 26), extraLength = le16(l + 28);
  const std::uint64_t nameAt = e.localHeader + 30;
  if (!within(nameAt, std::uint64_t(nameLength) + extraLength, size))
    throw Error(where + "'s local header at byte " + std::to_string(e.localHeader) + " runs past the end of the file");
  const std::string localName(reinterpret_cast<const char*>(data + nameAt), nameLength);
  if (localName != e.name)
    throw Error(where + "'s local header at byte " + std::to_string(e.localHeader) + " names \"" + shown(localName) +
                "\"; the zip is damaged");
  const std::uint64_t start = nameAt + nameLength + extraLength;
  if (!within(start, e.compressedSize, size))
    throw Error(where + " holds " + std::to_string(e.compressedSize) + " bytes from byte " + std::to_string(start) +
                ", past the end of the file's " + std::to_string(size) + " bytes; the archive is truncated");
  requireMemory(std::size_t(std::min<std::uint64_t>(e.size, ~std::size_t(0))), where, "the array");
  Bytes out;
  if (e.method == 0) {
    if (e.compressedSize != e.size)
      throw Error(where + " is stored, but its sizes differ (" + std::to_string(e.compressedSize) + " and " +
                  std::to_string(e.size) + " bytes)");
    out.assign(data + start, data + start + e.size);
  } else {
    out = inflateRawExact(data + start, std::size_t(e.compressedSize), std::size_t(e.size), where);
  }
  uLong crc = crc32(0L, Z_NULL, 0);
  for (std::size_t done = 0; done < out.size();) {
    const uInt chunk = uInt(std::min<std::size_t>(out.size() - done, 1u << 30));
    crc = crc32(crc, out.data() + done, chunk);
    done += chunk;
  }
  if (std::uint32_t(crc) != e.crc)
    throw Error(where + " is corrupt: its data's CRC-32 is " + hex32(std::uint32_t(crc)) + ", the zip says " +
                hex32(e.crc));
  return out;
}

}  // namespace psplat::loaders::detail

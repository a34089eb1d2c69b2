#include "scenes/loaders/npz.h"

#include <bit>
#include <cmath>
#include <cstring>
#include <map>

#include <zlib.h>

#include "model/scene.h"

namespace psplat {
namespace {

std::uint16_t le16(const std::uint8_t* p) { return std::uint16_t(p[0] | (p[1] << 8)); }
std::uint32_t le32(const std::uint8_t* p) { return std::uint32_t(le16(p)) | (std::uint32_t(le16(p + 2)) << 16); }
std::uint64_t le64(const std::uint8_t* p) { return std::uint64_t(le32(p)) | (std::uint64_t(le32(p + 4)) << 32); }

// Whether [offset, offset + length) lies within a buffer of `size` bytes.
bool within(std::uint64_t offset, std::uint64_t length, std::size_t size) {
  return offset <= size && length <= size - offset;
}

std::string hex32(std::uint32_t v) {
  static const char* digits = "0123456789abcdef";
  std::string s = "0x";
  for (int shift = 28; shift >= 0; shift -= 4) s += digits[(v >> shift) & 0xf];
  return s;
}

std::string shown(const std::string& s, std::size_t most = 60) {
  std::string out;
  for (char c : s.substr(0, most)) out += (c >= 32 && c < 127) ? c : '?';
  if (s.size() > most) out += "...";
  return out;
}

// ---------------------------------------------------------------------------------------------
// The .npy header: a Python dict literal such as
//   {'descr': '<i2', 'fortran_order': False, 'shape': (344, 403), }

struct NpyHeader {
  SampleType type = SampleType::Float64;
  bool bigEndian = false;
  std::string descr;
  std::vector<std::size_t> shape;
  std::size_t count = 1;
  std::size_t dataOffset = 0;
};

struct PyValue {
  enum class Kind { String, Bool, Tuple, Other } kind = Kind::Other;
  std::string text;
  bool flag = false;
  std::vector<std::size_t> ints;
};

class PyDictParser {
 public:
  PyDictParser(const std::string& text, std::string origin) : s_(text), origin_(std::move(origin)) {}

  std::map<std::string, PyValue> parse() {
    std::map<std::string, PyValue> out;
    space();
    expect('{');
    for (;;) {
      space();
      if (peek() == '}') break;
      if (peek() != '\'' && peek() != '"') fail("a quoted key was expected");
      const std::string key = string();
      space();
      expect(':');
      space();
      out[key] = value(0);
      space();
      if (peek() == ',') {
        ++pos_;
        continue;
      }
      if (peek() != '}') fail("',' or '}' was expected");
    }
    ++pos_;
    space();
    if (pos_ != s_.size()) fail("there is more after the closing '}'");
    return out;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw Error(origin_ + ": the .npy header \"" + shown(s_, 120) + "\" is not a dict numpy writes: " + what +
                " at character " + std::to_string(pos_));
  }
  char peek() const { return pos_ < s_.size() ? s_[pos_] : '\0'; }
  void space() {
    while (pos_ < s_.size() && (s_[pos_] == ' ' || s_[pos_] == '\t' || s_[pos_] == '\n' || s_[pos_] == '\r')) ++pos_;
  }
  void expect(char c) {
    if (peek() != c) fail(std::string("'") + c + "' was expected");
    ++pos_;
  }
  std::string string() {
    const char quote = s_[pos_++];
    std::string out;
    while (pos_ < s_.size() && s_[pos_] != quote) {
      if (s_[pos_] == '\\') fail("escapes in strings are not read");
      out += s_[pos_++];
    }
    if (pos_ >= s_.size()) fail("a string is not closed");
    ++pos_;
    return out;
  }
  bool word(const char* w) {
    const std::size_t n = std::strlen(w);
    if (s_.compare(pos_, n, w) != 0) return false;
    pos_ += n;
    return true;
  }
  PyValue value(int depth) {
    if (depth > 16) fail("values nest too deep");
    PyValue v;
    const char c = peek();
    if (c == '\'' || c == '"') {
      v.kind = PyValue::Kind::String;
      v.text = string();
    } else if (word("True")) {
      v.kind = PyValue::Kind::Bool;
      v.flag = true;
    } else if (word("False")) {
      v.kind = PyValue::Kind::Bool;
    } else if (c == '(') {
      // A tuple of whole numbers (Python 2's numpy wrote longs: "(344L, 403L)").
      ++pos_;
      v.kind = PyValue::Kind::Tuple;
      for (;;) {
        space();
        if (peek() == ')') break;
        if (!(peek() >= '0' && peek() <= '9')) fail("a tuple of whole numbers was expected");
        std::size_t n = 0;
        while (peek() >= '0' && peek() <= '9') {
          if (n > (std::size_t(1) << 48)) fail("a shape entry is beyond any array size");
          n = n * 10 + std::size_t(s_[pos_++] - '0');
        }
        if (peek() == 'L') ++pos_;
        v.ints.push_back(n);
        if (v.ints.size() > 32) fail("a shape has more than 32 axes");
        space();
        if (peek() == ',') {
          ++pos_;
        } else if (peek() != ')') {
          fail("',' or ')' was expected in a tuple");
        }
      }
      ++pos_;
    } else if (c == '[' || c == '{') {
      // A structured dtype's list of fields, or a nested dict: skipped, reported by the caller.
      const char open = c, close = c == '[' ? ']' : '}';
      ++pos_;
      int level = 1;
      while (level > 0) {
        if (pos_ >= s_.size()) fail(std::string("'") + open + "' is not closed");
        const char d = s_[pos_];
        if (d == '\'' || d == '"') {
          string();
          continue;
        }
        if (d == open) ++level;
        if (d == close) --level;
        ++pos_;
      }
    } else {
      // A number or another literal: up to the next ',' or '}'.
      const std::size_t start = pos_;
      while (pos_ < s_.size() && s_[pos_] != ',' && s_[pos_] != '}') ++pos_;
      if (pos_ == start) fail("a value was expected");
      v.text = s_.substr(start, pos_ - start);
    }
    return v;
  }

  const std::string& s_;
  std::string origin_;
  std::size_t pos_ = 0;
};

std::string describeShape(const std::vector<std::size_t>& shape) {
  std::string s = "(";
  for (std::size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
  return s + (shape.size() == 1 ? ",)" : ")");
}

SampleType parseDescr(const std::string& descr, bool& bigEndian, const std::string& origin) {
  const std::string unsupported = origin + ": dtype (descr) \"" + shown(descr) +
                                  "\" is not supported; psplat reads int8, uint8, int16, uint16, int32, uint32, "
                                  "float32 and float64 (\"<i2\", \">f4\", ...)";
  std::string code = descr;
  char order = '=';
  if (!code.empty() && (code[0] == '<' || code[0] == '>' || code[0] == '|' || code[0] == '=')) {
    order = code[0];
    code.erase(0, 1);
  }
  static const std::map<std::string, SampleType> codes = {
      {"i1", SampleType::Int8},   {"u1", SampleType::UInt8},  {"i2", SampleType::Int16},
      {"u2", SampleType::UInt16}, {"i4", SampleType::Int32},  {"u4", SampleType::UInt32},
      {"f4", SampleType::Float32}, {"f8", SampleType::Float64}};
  const auto it = codes.find(code);
  if (it == codes.end()) throw Error(unsupported);
  if (order == '|' && sampleBytes(it->second) != 1)
    throw Error(origin + ": dtype (descr) \"" + shown(descr) + "\" has no byte order ('|') for a multi-byte type");
  bigEndian = order == '>' || (order == '=' && std::endian::native == std::endian::big);
  return it->second;
}

NpyHeader parseNpyHeader(const std::uint8_t* data, std::size_t size, const std::string& origin) {
  static const std::uint8_t magic[6] = {0x93, 'N', 'U', 'M', 'P', 'Y'};
  if (size < 10 || std::memcmp(data, magic, 6) != 0)
    throw Error(origin + ": is not a .npy array (it must start with \\x93NUMPY and a format version)");
  const int major = data[6];
  std::size_t headerLength = 0, headerStart = 0;
  if (major == 1) {
    headerLength = le16(data + 8);
    headerStart = 10;
  } else if (major == 2 || major == 3) {
    if (size < 12) throw Error(origin + ": the .npy header is truncated (" + std::to_string(size) + " bytes)");
    headerLength = le32(data + 8);
    headerStart = 12;
  } else {
    throw Error(origin + ": .npy format version " + std::to_string(major) + "." + std::to_string(data[7]) +
                " is not supported; psplat reads versions 1 to 3");
  }
  if (!within(headerStart, headerLength, size))
    throw Error(origin + ": the .npy header says it is " + std::to_string(headerLength) + " bytes long, but only " +
                std::to_string(size - headerStart) + " follow; the array is truncated");
  const std::string text(reinterpret_cast<const char*>(data + headerStart), headerLength);
  const std::map<std::string, PyValue> dict = PyDictParser(text, origin).parse();
  auto field = [&](const char* key, PyValue::Kind kind, const char* kindName) -> const PyValue& {
    const auto it = dict.find(key);
    if (it == dict.end()) throw Error(origin + ": the .npy header has no '" + key + "'");
    if (it->second.kind != kind)
      throw Error(origin + ": the .npy header's '" + key + "' is " +
                  (it->second.kind == PyValue::Kind::Other && it->second.text.empty() ? std::string("a list or dict")
                                                                                         : "\"" + shown(it->second.text) + "\"") +
                  ", not " + kindName +
                  (std::string(key) == "descr" ? " (a structured dtype: psplat reads one number per sample)" : ""));
    return it->second;
  };
  NpyHeader h;
  h.descr = field("descr", PyValue::Kind::String, "a type string").text;
  h.type = parseDescr(h.descr, h.bigEndian, origin);
  if (field("fortran_order", PyValue::Kind::Bool, "True or False").flag)
    throw Error(origin + ": fortran_order is True; psplat reads arrays in C order (save it with "
                         "numpy.ascontiguousarray)");
  h.shape = field("shape", PyValue::Kind::Tuple, "a tuple").ints;
  for (std::size_t n : h.shape) h.count = checkedProduct(h.count, n, origin, "the sample count");
  h.dataOffset = headerStart + headerLength;
  const std::size_t bytes = checkedProduct(h.count, sampleBytes(h.type), origin, "the data size");
  if (size - h.dataOffset != bytes)
    throw Error(origin + ": holds " + std::to_string(size - h.dataOffset) + " bytes of samples, but shape " +
                describeShape(h.shape) + " of " + h.descr + " needs " + std::to_string(bytes) +
                (size - h.dataOffset < bytes ? "; the array is truncated" : ""));
  return h;
}

// A scalar array's value as a double (no float rounding, for the cell size).
double scalarValue(const Bytes& npy, const NpyHeader& h) {
  return decodeSample(npy.data() + h.dataOffset, h.type, h.bigEndian);
}

}  // namespace

NpyArray parseNpy(const std::uint8_t* data, std::size_t size, const std::string& origin) {
  const NpyHeader h = parseNpyHeader(data, size, origin);
  requireMemory(checkedProduct(h.count, sizeof(float), origin, "the sample array"), origin, "the sample array");
  NpyArray a;
  a.type = h.type;
  a.shape = h.shape;
  a.samples = decodeSamples(data + h.dataOffset, h.count, h.type, h.bigEndian, origin);
  return a;
}

// ---------------------------------------------------------------------------------------------
// zip: the end of central directory record (and zip64's), the central directory's entries
// (with zip64 sizes), and each entry's local header before its data.

NpzArchive::NpzArchive(const std::uint8_t* data, std::size_t size, std::string origin)
    : data_(data), size_(size), origin_(std::move(origin)) {
  const std::string notZip = origin_ + ": is not a zip archive (.npz): ";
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
    throw Error(origin_ + ": is a zip archive split over several disks, which psplat does not read");
  if (count == 0xffff || cdSize == 0xffffffffu || cdOffset == 0xffffffffu) {
    // zip64: a locator just before the record points at the zip64 end of central directory.
    if (eocd < 20 || le32(data + eocd - 20) != 0x07064b50)
      throw Error(origin_ + ": the zip's end of central directory says zip64, but no zip64 locator precedes it");
    const std::uint64_t at = le64(data + eocd - 20 + 8);
    if (!within(at, 56, size) || le32(data + at) != 0x06064b50)
      throw Error(origin_ + ": the zip64 end of central directory record at byte " + std::to_string(at) +
                  " is missing or damaged");
    count = le64(data + at + 32);
    cdSize = le64(data + at + 40);
    cdOffset = le64(data + at + 48);
  }
  if (!within(cdOffset, cdSize, size))
    throw Error(origin_ + ": the zip's central directory (" + std::to_string(cdSize) + " bytes at byte " +
                std::to_string(cdOffset) + ") lies outside the file's " + std::to_string(size) + " bytes; it is truncated");
  if (count > cdSize / 46)
    throw Error(origin_ + ": the zip's central directory of " + std::to_string(cdSize) + " bytes cannot hold the " +
                std::to_string(count) + " entries it says");
  std::size_t pos = std::size_t(cdOffset);
  const std::size_t cdEnd = std::size_t(cdOffset + cdSize);
  for (std::uint64_t i = 0; i < count; ++i) {
    const std::string at = " (entry " + std::to_string(i) + ", at byte " + std::to_string(pos) + ")";
    if (!within(pos, 46, cdEnd) || le32(data + pos) != 0x02014b50)
      throw Error(origin_ + ": the zip's central directory is damaged" + at);
    const std::uint8_t* c = data + pos;
    const std::size_t nameLength = le16(c + 28), extraLength = le16(c + 30), commentLength = le16(c + 32);
    if (!within(pos + 46, std::uint64_t(nameLength) + extraLength + commentLength, cdEnd))
      throw Error(origin_ + ": the zip's central directory ends inside an entry" + at);
    Entry entry;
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
            throw Error(origin_ + ": the zip64 field of entry \"" + shown(entry.name) + "\" is too short");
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
      throw Error(origin_ + ": entry \"" + shown(entry.name) + "\" says zip64 sizes but has no zip64 field");
    entries_.push_back(entry);
    pos += 46 + nameLength + extraLength + commentLength;
  }
}

std::vector<std::string> NpzArchive::names() const {
  std::vector<std::string> out;
  for (const Entry& e : entries_) {
    const bool npy = e.name.size() > 4 && e.name.compare(e.name.size() - 4, 4, ".npy") == 0;
    out.push_back(npy ? e.name.substr(0, e.name.size() - 4) : e.name);
  }
  return out;
}

bool NpzArchive::has(const std::string& name) const {
  for (const std::string& n : names())
    if (n == name) return true;
  return false;
}

Bytes NpzArchive::contents(const Entry& e) const {
  const std::string where = origin_ + ": entry \"" + shown(e.name) + "\"";
  if (e.flags & 1) throw Error(where + " is encrypted, which psplat does not read");
  if (e.method != 0 && e.method != 8)
    throw Error(where + " uses zip compression method " + std::to_string(e.method) +
                "; psplat reads stored (0) and deflated (8) entries");
  if (!within(e.localHeader, 30, size_) || le32(data_ + e.localHeader) != 0x04034b50)
    throw Error(where + " has no zip local header at byte " + std::to_string(e.localHeader) +
                (within(e.localHeader, 4, size_) ? " (the signature there is " + hex32(le32(data_ + e.localHeader)) +
                                                       ", not 0x04034b50)"
                                                 : ", past the end of the file"));
  const std::uint8_t* l = data_ + e.localHeader;
  const std::size_t nameLength = le16(l + 26), extraLength = le16(l + 28);
  const std::uint64_t nameAt = e.localHeader + 30;
  if (!within(nameAt, std::uint64_t(nameLength) + extraLength, size_))
    throw Error(where + "'s local header at byte " + std::to_string(e.localHeader) + " runs past the end of the file");
  const std::string localName(reinterpret_cast<const char*>(data_ + nameAt), nameLength);
  if (localName != e.name)
    throw Error(where + "'s local header at byte " + std::to_string(e.localHeader) + " names \"" + shown(localName) +
                "\"; the zip is damaged");
  const std::uint64_t start = nameAt + nameLength + extraLength;
  if (!within(start, e.compressedSize, size_))
    throw Error(where + " holds " + std::to_string(e.compressedSize) + " bytes from byte " + std::to_string(start) +
                ", past the end of the file's " + std::to_string(size_) + " bytes; the archive is truncated");
  requireMemory(std::size_t(std::min<std::uint64_t>(e.size, ~std::size_t(0))), where, "the array");
  Bytes out;
  if (e.method == 0) {
    if (e.compressedSize != e.size)
      throw Error(where + " is stored, but its sizes differ (" + std::to_string(e.compressedSize) + " and " +
                  std::to_string(e.size) + " bytes)");
    out.assign(data_ + start, data_ + start + e.size);
  } else {
    out = inflateRawExact(data_ + start, std::size_t(e.compressedSize), std::size_t(e.size), where);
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

NpyArray NpzArchive::array(const std::string& name) const {
  const Bytes bytes = npy(name);
  return parseNpy(bytes.data(), bytes.size(), origin_ + ": array " + shown(name));
}

Bytes NpzArchive::npy(const std::string& name) const {
  const std::vector<std::string> all = names();
  for (std::size_t i = 0; i < entries_.size(); ++i)
    if (all[i] == name) return contents(entries_[i]);
  std::string list;
  for (std::size_t i = 0; i < all.size() && i < 12; ++i) list += (i ? ", " : "") + shown(all[i]);
  if (all.size() > 12) list += ", ...";
  throw Error(origin_ + ": holds no array \"" + shown(name) + "\" (" +
              (all.empty() ? std::string("it holds none") : "it holds " + list) + ")");
}

Volume parseNpzHeightField(const std::uint8_t* data, std::size_t size, const std::string& origin,
                           const std::string& arrayName) {
  const NpzArchive zip(data, size, origin);
  NpyArray a = zip.array(arrayName);
  if (a.shape.size() != 2)
    throw Error(origin + ": array " + shown(arrayName) + " has shape " + describeShape(a.shape) +
                "; a height field is a 2D array (rows, columns)");
  if (a.samples.empty())
    throw Error(origin + ": array " + shown(arrayName) + " has shape " + describeShape(a.shape) + " and no samples");
  Volume v;
  v.origin = origin;
  v.size = {a.shape[1], a.shape[0], 1};
  v.samples = std::move(a.samples);

  // matplotlib's geographic cell size: dx, dy in degrees and the latitude ymin, all scalars.
  double dx = 0.0, dy = 0.0, ymin = 0.0;
  bool geographic = true;
  for (auto [name, value] : {std::pair{"dx", &dx}, std::pair{"dy", &dy}, std::pair{"ymin", &ymin}}) {
    if (!geographic || !zip.has(name)) {
      geographic = false;
      continue;
    }
    const std::string where = origin + ": array " + name;
    const Bytes npy = zip.npy(name);
    const NpyHeader h = parseNpyHeader(npy.data(), npy.size(), where);
    if (h.count != 1 || h.shape.size() > 1) {
      geographic = false;  // not a scalar: not matplotlib's cell size
      continue;
    }
    *value = scalarValue(npy, h);
  }
  if (geographic) {
    if (!(dx > 0.0 && dy > 0.0 && std::isfinite(dx) && std::isfinite(dy)))
      throw Error(origin + ": the cell size dx = " + std::to_string(dx) + ", dy = " + std::to_string(dy) +
                  " (degrees) is not positive; set the spacing in the scene file (terrain.spacing)");
    if (!(std::fabs(ymin) < 90.0))
      throw Error(origin + ": the latitude ymin = " + std::to_string(ymin) +
                  " is not within (-90, 90) degrees; set the spacing in the scene file (terrain.spacing)");
    constexpr double kMetresPerDegree = 111200.0;  // matplotlib's figure
    v.spacing.x = kMetresPerDegree * dx * std::cos(ymin * M_PI / 180.0);
    v.spacing.y = kMetresPerDegree * dy;
  }
  return v;
}

Volume loadNpz(const std::string& path, const std::string& array) {
  const Bytes bytes = readFileBytes(path);
  return parseNpzHeightField(bytes.data(), bytes.size(), path, array);
}

}  // namespace psplat

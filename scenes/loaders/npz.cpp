// numpy's .npz (npz.h): the .npy format (its magic, version and Python-dict header, the dtype and
// shape checked against the data), the arrays of the zip archive (zip.h) by name, and the height
// field with matplotlib's geographic cell size.
#include "scenes/loaders/npz.h"

#include <bit>
#include <cmath>
#include <cstring>
#include <map>

#include <psplat/scene.h>
#include "scenes/loaders/header_fields.h"
#include "scenes/loaders/zip.h"
#include "model/error.h"

namespace psplat {
namespace {

using loaders::detail::le16;
using loaders::detail::le32;
using loaders::detail::shown;
using loaders::detail::within;
using loaders::detail::ZipEntry;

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
// The archive: its zip entries (zip.h) as arrays.

NpzArchive::NpzArchive(const std::uint8_t* data, std::size_t size, std::string origin)
    : data_(data), size_(size), origin_(std::move(origin)) {
  entries_ = loaders::detail::readZipDirectory(data_, size_, origin_);
}

std::vector<std::string> NpzArchive::names() const {
  std::vector<std::string> out;
  for (const ZipEntry& e : entries_) {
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

Bytes NpzArchive::contents(const ZipEntry& e) const {
  return loaders::detail::readZipEntry(data_, size_, e, origin_);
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

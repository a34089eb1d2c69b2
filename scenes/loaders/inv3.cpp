#include "scenes/loaders/inv3.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>
#include <vector>

#include "scenes/loaders/raw_data.h"
#include "model/scene.h"

namespace psplat {
namespace {

// ---------------------------------------------------------------------------------------------
// tar: ustar and GNU headers (512-byte blocks, octal or base-256 numbers), GNU long names ('L')
// and pax extended headers ('x': path and size). Regular files are kept; directories, links and
// the rest are skipped.

struct TarEntry {
  std::string name;
  std::size_t offset = 0;  // of the data, in the archive
  std::size_t size = 0;
};

constexpr std::size_t kBlock = 512;

std::string cString(const std::uint8_t* p, std::size_t n) {
  std::size_t len = 0;
  while (len < n && p[len] != 0) ++len;
  return std::string(reinterpret_cast<const char*>(p), len);
}

// Printable text of a header field for messages: NULs stop it, other bytes outside ASCII show as '?'.
std::string shown(const std::string& s, std::size_t most = 60) {
  std::string out;
  for (char c : s.substr(0, most)) out += (c >= 32 && c < 127) ? c : '?';
  if (s.size() > most) out += "...";
  return out;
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

std::string withoutDotSlash(std::string name) {
  while (name.size() >= 2 && name[0] == '.' && name[1] == '/') name.erase(0, 2);
  return name;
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

// Regular files by name (a later entry of the same name replaces an earlier one, as extracting
// would); `wasGzip` only words the message for data that is no tar archive.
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

// ---------------------------------------------------------------------------------------------
// XML property lists (Apple's DTD, as Python's plistlib writes them): dict, array, key, string,
// integer, real, true, false, date, data. The XML declaration, DOCTYPE, comments, CDATA and the
// five predefined and numeric character references are understood; nothing else of XML.

struct PlistValue {
  enum class Kind { Dict, Array, String, Integer, Real, True, False, Date, Data };
  Kind kind = Kind::String;
  std::string text;               // string, integer, real, date, data
  std::vector<std::string> keys;  // dict: keys[i] names items[i]
  std::vector<PlistValue> items;  // dict values, array items

  const PlistValue* find(const std::string& key) const {
    for (std::size_t i = 0; i < keys.size(); ++i)
      if (keys[i] == key) return &items[i];
    return nullptr;
  }
};

std::string describe(const PlistValue& v) {
  switch (v.kind) {
    case PlistValue::Kind::Dict: return "a dict";
    case PlistValue::Kind::Array: {
      std::string s = "[";
      for (std::size_t i = 0; i < v.items.size() && i < 8; ++i) s += (i ? ", " : "") + describe(v.items[i]);
      return s + (v.items.size() > 8 ? ", ...]" : "]");
    }
    case PlistValue::Kind::String: return "\"" + shown(v.text) + "\"";
    case PlistValue::Kind::True: return "true";
    case PlistValue::Kind::False: return "false";
    case PlistValue::Kind::Date: return "the date " + shown(v.text);
    case PlistValue::Kind::Data: return "data";
    case PlistValue::Kind::Integer:
    case PlistValue::Kind::Real: return shown(v.text);
  }
  return "?";
}

class PlistParser {
 public:
  PlistParser(const std::uint8_t* data, std::size_t size, std::string where)
      : p_(reinterpret_cast<const char*>(data)), size_(size), where_(std::move(where)) {}

  PlistValue document() {
    if (size_ >= 3 && std::memcmp(p_, "\xEF\xBB\xBF", 3) == 0) pos_ = 3;
    skipMisc();
    const Tag root = openTag();
    if (root.name != "plist") fail("the root element is <" + shown(root.name) + ">, not <plist>");
    if (root.selfClosing) fail("<plist/> holds no value");
    skipMisc();
    PlistValue value = parseValue(0);
    skipMisc();
    closeTag("plist");
    skipMisc();
    if (pos_ != size_) fail("there is more after </plist>");
    return value;
  }

 private:
  struct Tag {
    std::string name;
    bool selfClosing = false;
  };

  [[noreturn]] void fail(const std::string& what) const {
    throw Error(where_ + " is not a property list psplat reads: " + what + " (at byte " + std::to_string(pos_) + ")");
  }

  bool startsWith(const char* s) const {
    const std::size_t n = std::strlen(s);
    return size_ - pos_ >= n && std::memcmp(p_ + pos_, s, n) == 0;
  }

  void skipPast(const char* terminator, const char* what) {
    const std::size_t n = std::strlen(terminator);
    for (std::size_t i = pos_; i + n <= size_; ++i)
      if (std::memcmp(p_ + i, terminator, n) == 0) {
        pos_ = i + n;
        return;
      }
    fail(std::string(what) + " is not closed");
  }

  void skipSpace() {
    while (pos_ < size_ && (p_[pos_] == ' ' || p_[pos_] == '\t' || p_[pos_] == '\n' || p_[pos_] == '\r')) ++pos_;
  }

  // Whitespace, the XML declaration and processing instructions, comments and the DOCTYPE.
  void skipMisc() {
    for (;;) {
      skipSpace();
      if (startsWith("<?")) {
        skipPast("?>", "a processing instruction");
      } else if (startsWith("<!--")) {
        skipPast("-->", "a comment");
      } else if (startsWith("<!DOCTYPE")) {
        // To the '>' that closes it, past an internal subset in [ ] and quoted strings.
        bool inSubset = false;
        char quote = 0;
        for (pos_ += 9;; ++pos_) {
          if (pos_ >= size_) fail("the DOCTYPE is not closed");
          const char c = p_[pos_];
          if (quote) {
            if (c == quote) quote = 0;
          } else if (c == '"' || c == '\'') {
            quote = c;
          } else if (c == '[') {
            inSubset = true;
          } else if (c == ']') {
            inSubset = false;
          } else if (c == '>' && !inSubset) {
            ++pos_;
            break;
          }
        }
      } else {
        return;
      }
    }
  }

  static bool nameChar(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
           c == ':' || c == '.';
  }

  Tag openTag() {
    if (pos_ >= size_ || p_[pos_] != '<') fail("an element was expected");
    ++pos_;
    Tag tag;
    while (pos_ < size_ && nameChar(p_[pos_])) tag.name += p_[pos_++];
    if (tag.name.empty()) fail("an element name was expected after '<'");
    // Attributes (plist version="1.0") are skipped.
    char quote = 0;
    for (;; ++pos_) {
      if (pos_ >= size_) fail("<" + shown(tag.name) + " is not closed by '>'");
      const char c = p_[pos_];
      if (quote) {
        if (c == quote) quote = 0;
      } else if (c == '"' || c == '\'') {
        quote = c;
      } else if (c == '>') {
        tag.selfClosing = pos_ > 0 && p_[pos_ - 1] == '/';
        ++pos_;
        return tag;
      } else if (c == '<') {
        fail("<" + shown(tag.name) + " is not closed by '>'");
      }
    }
  }

  void closeTag(const std::string& name) {
    const std::string expected = "</" + name;
    if (!startsWith(expected.c_str())) fail("</" + name + "> was expected");
    pos_ += expected.size();
    skipSpace();
    if (pos_ >= size_ || p_[pos_] != '>') fail("</" + name + "> was expected");
    ++pos_;
  }

  void appendUtf8(std::string& out, unsigned long cp) {
    if (cp == 0 || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff)) fail("a character reference names no character");
    if (cp < 0x80) {
      out += char(cp);
    } else if (cp < 0x800) {
      out += char(0xc0 | (cp >> 6));
      out += char(0x80 | (cp & 0x3f));
    } else if (cp < 0x10000) {
      out += char(0xe0 | (cp >> 12));
      out += char(0x80 | ((cp >> 6) & 0x3f));
      out += char(0x80 | (cp & 0x3f));
    } else {
      out += char(0xf0 | (cp >> 18));
      out += char(0x80 | ((cp >> 12) & 0x3f));
      out += char(0x80 | ((cp >> 6) & 0x3f));
      out += char(0x80 | (cp & 0x3f));
    }
  }

  // Character data up to the closing tag of `name`, references decoded.
  std::string text(const std::string& name) {
    std::string out;
    for (;;) {
      if (pos_ >= size_) fail("<" + name + "> is not closed");
      const char c = p_[pos_];
      if (c == '&') {
        const std::size_t semi = std::string(p_ + pos_, std::min<std::size_t>(size_ - pos_, 12)).find(';');
        if (semi == std::string::npos) fail("an '&' starts no character reference");
        const std::string ref(p_ + pos_ + 1, semi - 1);
        static const std::map<std::string, char> named = {
            {"lt", '<'}, {"gt", '>'}, {"amp", '&'}, {"quot", '"'}, {"apos", '\''}};
        if (const auto it = named.find(ref); it != named.end()) {
          out += it->second;
        } else if (ref.size() >= 2 && ref[0] == '#') {
          const bool hex = ref[1] == 'x';
          const std::string digits = ref.substr(hex ? 2 : 1);
          char* end = nullptr;
          const unsigned long cp = std::strtoul(digits.c_str(), &end, hex ? 16 : 10);
          if (digits.empty() || *end != '\0' || digits[0] == '-' || digits[0] == '+' || digits[0] == ' ')
            fail("\"&" + shown(ref) + ";\" is not a character reference");
          appendUtf8(out, cp);
        } else {
          fail("\"&" + shown(ref) + ";\" is not one of XML's predefined entities");
        }
        pos_ += semi + 1;
      } else if (c == '<') {
        if (startsWith("<![CDATA[")) {
          pos_ += 9;
          const std::size_t start = pos_;
          skipPast("]]>", "a CDATA section");
          out.append(p_ + start, pos_ - 3 - start);
        } else if (startsWith("<!--")) {
          skipPast("-->", "a comment");
        } else {
          closeTag(name);
          return out;
        }
      } else {
        out += c;
        ++pos_;
      }
    }
  }

  PlistValue parseValue(int depth) {
    if (depth > 64) fail("dicts and arrays nest more than 64 deep");
    const Tag tag = openTag();
    PlistValue v;
    using K = PlistValue::Kind;
    if (tag.name == "dict" || tag.name == "array") {
      const bool dict = tag.name == "dict";
      v.kind = dict ? K::Dict : K::Array;
      if (tag.selfClosing) return v;
      for (;;) {
        skipMisc();
        if (startsWith("</")) {
          closeTag(tag.name);
          return v;
        }
        if (dict) {
          const Tag key = openTag();
          if (key.name != "key") fail("a dict holds <" + shown(key.name) + "> where a <key> was expected");
          v.keys.push_back(key.selfClosing ? std::string() : text("key"));
          skipMisc();
        }
        v.items.push_back(parseValue(depth + 1));
      }
    }
    static const std::map<std::string, K> scalars = {{"string", K::String}, {"integer", K::Integer},
                                                      {"real", K::Real},     {"date", K::Date},
                                                      {"data", K::Data},     {"true", K::True},
                                                      {"false", K::False}};
    const auto it = scalars.find(tag.name);
    if (it == scalars.end()) fail("<" + shown(tag.name) + "> is not a property list element");
    v.kind = it->second;
    if (!tag.selfClosing) v.text = text(tag.name);
    if ((v.kind == K::True || v.kind == K::False) && !v.text.empty()) fail("<" + tag.name + "> holds text");
    return v;
  }

  const char* p_;
  std::size_t size_;
  std::size_t pos_ = 0;
  std::string where_;
};

// ---------------------------------------------------------------------------------------------
// main.plist's fields.

struct MainFields {
  const std::string& where;  // "x.inv3: dir/main.plist"

  [[noreturn]] void fail(const std::string& field, const std::string& problem) const {
    throw Error(where + " field " + field + " " + problem);
  }

  const PlistValue& require(const PlistValue& dict, const std::string& key, const std::string& field,
                            PlistValue::Kind kind, const char* kindName) const {
    const PlistValue* v = dict.find(key);
    if (!v) throw Error(where + " has no field " + field);
    if (v->kind != kind) fail(field, "is " + describe(*v) + "; it must be " + kindName);
    return *v;
  }

  // `count` numbers, positive; integers only when `whole`.
  std::vector<double> numbers(const PlistValue& list, const std::string& field, std::size_t count, bool whole,
                              const char* meaning) const {
    const std::string rule = std::string("; it must list ") + std::to_string(count) + " positive " +
                             (whole ? "whole numbers" : "numbers") + " (" + meaning + ")";
    if (list.items.size() != count) fail(field, "is " + describe(list) + rule);
    std::vector<double> out;
    for (const PlistValue& item : list.items) {
      const bool integer = item.kind == PlistValue::Kind::Integer;
      if (!integer && (whole || item.kind != PlistValue::Kind::Real)) fail(field, "is " + describe(list) + rule);
      const std::string t = item.text;
      char* end = nullptr;
      double v = 0.0;
      if (integer) {
        errno = 0;
        const unsigned long long n = std::strtoull(t.c_str(), &end, 10);
        if (t.empty() || t[0] == '-' || *end != '\0' || errno == ERANGE || n == 0) fail(field, "is " + describe(list) + rule);
        if (whole && n > (1ull << 40)) fail(field, "is " + describe(list) + "; " + t + " is beyond any image size");
        v = double(n);
      } else {
        v = std::strtod(t.c_str(), &end);
        if (t.empty() || *end != '\0' || !std::isfinite(v) || !(v > 0.0)) fail(field, "is " + describe(list) + rule);
      }
      out.push_back(v);
    }
    return out;
  }
};

SampleType parseDtype(const std::string& dtype, const MainFields& f) {
  static const std::map<std::string, SampleType> names = {
      {"int8", SampleType::Int8},     {"uint8", SampleType::UInt8},   {"int16", SampleType::Int16},
      {"uint16", SampleType::UInt16}, {"int32", SampleType::Int32},   {"uint32", SampleType::UInt32},
      {"float32", SampleType::Float32}, {"float64", SampleType::Float64}};
  const auto it = names.find(dtype);
  if (it == names.end())
    f.fail("matrix.dtype", "is \"" + shown(dtype) +
                               "\"; psplat reads int8, uint8, int16, uint16, int32, uint32, float32 and float64");
  return it->second;
}

}  // namespace

Volume parseInv3(const std::uint8_t* data, std::size_t size, const std::string& origin) {
  Bytes inflated;
  const bool gzipped = isGzip(data, size);
  if (gzipped) {
    inflated = inflateBounded(data, size, memoryLimitBytes(), origin);
    data = inflated.data();
    size = inflated.size();
  }
  const std::map<std::string, TarEntry> entries = readTar(data, size, gzipped, origin);

  // main.plist: the shortest such path (InVesalius writes one folder holding every file).
  const TarEntry* mainEntry = nullptr;
  for (const auto& [name, entry] : entries) {
    const std::size_t slash = name.rfind('/');
    const std::string base = slash == std::string::npos ? name : name.substr(slash + 1);
    if (base == "main.plist" && (!mainEntry || name.size() < mainEntry->name.size())) mainEntry = &entry;
  }
  if (!mainEntry)
    throw Error(origin + ": holds no main.plist (" + std::to_string(entries.size()) +
                " files); an InVesalius project (format 1 or later) keeps its fields there");
  const std::string folder = mainEntry->name.substr(0, mainEntry->name.rfind('/') + 1);
  const std::string where = origin + ": " + shown(mainEntry->name, 200);
  const PlistValue main = PlistParser(data + mainEntry->offset, mainEntry->size, where).document();
  if (main.kind != PlistValue::Kind::Dict) throw Error(where + " holds " + describe(main) + ", not a dict");

  const MainFields f{where};
  using K = PlistValue::Kind;
  const PlistValue& matrix = f.require(main, "matrix", "matrix", K::Dict, "a dict of filename, shape and dtype");
  const std::string filename = f.require(matrix, "filename", "matrix.filename", K::String, "a file name").text;
  const std::vector<double> shape =
      f.numbers(f.require(matrix, "shape", "matrix.shape", K::Array, "an array"), "matrix.shape", 3, true,
                "slices, rows, columns");
  const SampleType type = parseDtype(f.require(matrix, "dtype", "matrix.dtype", K::String, "a numpy type name").text, f);
  const std::vector<double> spacing =
      f.numbers(f.require(main, "spacing", "spacing", K::Array, "an array"), "spacing", 3, false, "x, y, z");

  if (filename.empty() || filename[0] == '/') f.fail("matrix.filename", "is \"" + shown(filename) + "\"; it must name a file in the project");
  const std::string matrixName = folder + withoutDotSlash(filename);
  const auto found = entries.find(matrixName);
  if (found == entries.end())
    throw Error(origin + ": holds no " + shown(matrixName, 200) + ", the image that " + shown(mainEntry->name, 200) +
                " field matrix.filename names");
  const TarEntry& image = found->second;

  Volume volume;
  volume.origin = origin;
  volume.size = {std::size_t(shape[2]), std::size_t(shape[1]), std::size_t(shape[0])};
  std::size_t count = 1;
  for (std::size_t a = 0; a < 3; ++a) count = checkedProduct(count, volume.size[a], origin, "the sample count");
  const std::size_t bytes = checkedProduct(count, sampleBytes(type), origin, "the image size");
  if (image.size != bytes)
    throw Error(origin + ": " + shown(matrixName, 200) + " holds " + std::to_string(image.size) + " bytes, but " +
                shown(mainEntry->name, 200) + " field matrix.shape " + describe(*matrix.find("shape")) + " of " +
                toString(type) + " needs " + std::to_string(bytes));
  requireMemory(checkedProduct(count, sizeof(float), origin, "the sample array"), origin, "the sample array");
  volume.spacing = glm::dvec3(spacing[0], spacing[1], spacing[2]);
  // numpy's memmap of InVesalius's matrix: the machine's byte order, little-endian on every
  // platform InVesalius ships for.
  volume.samples = decodeSamples(data + image.offset, count, type, false, origin + ": " + shown(matrixName, 200));
  return volume;
}

Volume loadInv3(const std::string& path) {
  const Bytes bytes = readFileBytes(path);
  return parseInv3(bytes.data(), bytes.size(), path);
}

}  // namespace psplat

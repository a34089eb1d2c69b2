#include "scenes/loaders/nrrd.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>
#include <vector>

#include "scenes/loaders/raw_data.h"
#include <psplat/scene.h>
#include "model/error.h"

namespace psplat {
namespace {

std::string trim(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace((unsigned char)s[a])) ++a;
  while (b > a && std::isspace((unsigned char)s[b - 1])) --b;
  return s.substr(a, b - a);
}

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower((unsigned char)c));
  return s;
}

std::vector<std::string> words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

SampleType parseType(const std::string& value, const std::string& origin) {
  // teem's names for each type, in lower case.
  static const std::pair<SampleType, std::vector<const char*>> names[] = {
      {SampleType::Int8, {"signed char", "int8", "int8_t"}},
      {SampleType::UInt8, {"uchar", "unsigned char", "uint8", "uint8_t"}},
      {SampleType::Int16, {"short", "short int", "signed short", "signed short int", "int16", "int16_t"}},
      {SampleType::UInt16, {"ushort", "unsigned short", "unsigned short int", "uint16", "uint16_t"}},
      {SampleType::Int32, {"int", "signed int", "int32", "int32_t"}},
      {SampleType::UInt32, {"uint", "unsigned int", "uint32", "uint32_t"}},
      {SampleType::Float32, {"float"}},
      {SampleType::Float64, {"double"}}};
  const std::string name = lower(value);
  for (const auto& [type, spellings] : names)
    for (const char* spelling : spellings)
      if (name == spelling) return type;
  throw Error(origin + ": NRRD type \"" + value +
              "\" is not supported; psplat reads 8, 16 and 32-bit integers, float and double");
}

std::size_t parseSize(const std::string& word, const std::string& origin) {
  char* end = nullptr;
  errno = 0;
  const unsigned long long v = std::strtoull(word.c_str(), &end, 10);
  if (word.empty() || word[0] == '-' || *end != '\0' || errno == ERANGE || v == 0)
    throw Error(origin + ": NRRD sizes entry \"" + word + "\" is not a positive whole number");
  return std::size_t(v);
}

double parseNumber(const std::string& word, const std::string& origin, const std::string& field) {
  char* end = nullptr;
  const double v = std::strtod(word.c_str(), &end);
  if (word.empty() || *end != '\0') throw Error(origin + ": NRRD " + field + " entry \"" + word + "\" is not a number");
  return v;
}

// "(x,y,z)" -> components; "none" -> empty.
std::vector<double> parseVector(const std::string& text, const std::string& origin, const std::string& field) {
  if (lower(text) == "none") return {};
  if (text.size() < 2 || text.front() != '(' || text.back() != ')')
    throw Error(origin + ": NRRD " + field + " entry \"" + text + "\" must look like (x,y,z) or none");
  std::vector<double> out;
  std::stringstream in(text.substr(1, text.size() - 2));
  for (std::string part; std::getline(in, part, ',');) {
    const double v = parseNumber(trim(part), origin, field);
    if (!std::isfinite(v)) throw Error(origin + ": NRRD " + field + " entry \"" + text + "\" is not finite");
    out.push_back(v);
  }
  if (out.empty() || out.size() > 3)
    throw Error(origin + ": NRRD " + field + " entry \"" + text + "\" must have 1 to 3 components");
  return out;
}

// Space-separated vectors such as "(1,0,0) (0,1,0) none".
std::vector<std::string> vectorWords(const std::string& value) {
  std::vector<std::string> out;
  std::string current;
  int depth = 0;
  for (char c : value) {
    if (c == '(') ++depth;
    if (c == ')') --depth;
    if (std::isspace((unsigned char)c) && depth == 0) {
      if (!current.empty()) out.push_back(current);
      current.clear();
    } else if (!std::isspace((unsigned char)c)) {
      current += c;
    }
  }
  if (!current.empty()) out.push_back(current);
  return out;
}

std::string canonicalField(std::string key) {
  key = lower(trim(key));
  if (key == "datafile") return "data file";
  if (key == "lineskip") return "line skip";
  if (key == "byteskip") return "byte skip";
  if (key == "centerings") return "centers";
  return key;
}

bool isComponentKind(const std::string& kind) {
  const std::string k = lower(kind);
  return k == "rgb-color" || k == "3-color" || k == "3-vector" || k == "vector" || k == "list";
}

// The header's fields, up to the first empty line (or the end, for a detached header), by their
// canonical names; `sawBlank` says whether an empty line ended it.
class Fields {
 public:
  Fields(HeaderLines& lines, const std::string& origin) : origin_(origin) {
    std::string line;
    if (!lines.next(line) || line.size() != 8 || line.compare(0, 7, "NRRD000") != 0 || line[7] < '1' || line[7] > '5')
      throw Error(origin + ": is not a NRRD file (it must start with NRRD0001 to NRRD0005)");
    while (lines.next(line)) {
      if (line.empty()) {
        sawBlank = true;
        break;
      }
      if (line[0] == '#') continue;
      if (line.find(":=") != std::string::npos) continue;  // key/value pairs carry no layout
      const std::size_t colon = line.find(": ");
      if (colon == std::string::npos)
        throw Error(origin + ": NRRD header line \"" + line.substr(0, 60) + "\" is not \"field: value\"");
      fields_[canonicalField(line.substr(0, colon))] = trim(line.substr(colon + 2));
    }
  }
  const std::string* find(const char* name) const {
    const auto it = fields_.find(name);
    return it == fields_.end() ? nullptr : &it->second;
  }
  const std::string& required(const char* name) const {
    const std::string* v = find(name);
    if (!v) throw Error(origin_ + ": NRRD header has no \"" + name + "\" field");
    return *v;
  }
  bool sawBlank = false;

 private:
  const std::string& origin_;
  std::map<std::string, std::string> fields_;
};

// The samples' type and the axes: `dimension` axes, a first axis of three components when its
// kind says so, then two or three spatial ones.
struct Layout {
  SampleType type = SampleType::UInt8;
  std::size_t dimension = 0, firstSpatial = 0, spatial = 0;
  std::size_t count = 0, rawBytes = 0;  // samples, and the bytes they take raw
};

Layout readLayout(const Fields& fields, const std::string& origin, Volume& volume) {
  Layout l;
  l.type = parseType(fields.required("type"), origin);
  const std::string& dimText = fields.required("dimension");
  l.dimension = parseSize(dimText, origin);
  const std::vector<std::string> sizeWords = words(fields.required("sizes"));
  if (sizeWords.size() != l.dimension)
    throw Error(origin + ": NRRD dimension is " + dimText + " but sizes lists " + std::to_string(sizeWords.size()) +
                " axes");
  std::vector<std::size_t> sizes;
  for (const auto& w : sizeWords) sizes.push_back(parseSize(w, origin));
  std::vector<std::string> kinds;
  if (const std::string* k = fields.find("kinds")) kinds = words(*k);
  if (l.dimension >= 2 && sizes[0] == 3 && !kinds.empty() && isComponentKind(kinds[0])) {
    volume.components = 3;
    l.firstSpatial = 1;
  }
  l.spatial = l.dimension - l.firstSpatial;
  if (l.spatial < 2 || l.spatial > 3)
    throw Error(origin + ": NRRD has " + std::to_string(l.spatial) +
                " spatial axes; psplat reads 2D height fields and 3D volumes");
  for (std::size_t a = 0; a < l.spatial; ++a) volume.size[a] = sizes[l.firstSpatial + a];
  l.count = volume.components;
  for (std::size_t a = 0; a < 3; ++a) l.count = checkedProduct(l.count, volume.size[a], origin, "the sample count");
  l.rawBytes = checkedProduct(l.count, sampleBytes(l.type), origin, "the data size");
  requireMemory(l.rawBytes, origin, "the data");
  requireMemory(checkedProduct(l.count, sizeof(float), origin, "the sample array"), origin, "the sample array");
  return l;
}

// Orientation: a patient space names the anatomical direction of each world axis.
void readOrientation(const Fields& fields, Volume& volume) {
  const std::string* space = fields.find("space");
  if (!space) return;
  static const std::map<std::string, std::pair<glm::dvec3, glm::dvec3>> patientSpaces = {
      // name -> (superior, anterior) in world coordinates
      {"right-anterior-superior", {{0, 0, 1}, {0, 1, 0}}},
      {"left-anterior-superior", {{0, 0, 1}, {0, 1, 0}}},
      {"left-posterior-superior", {{0, 0, 1}, {0, -1, 0}}}};
  static const std::map<std::string, std::string> shortNames = {
      {"ras", "right-anterior-superior"}, {"las", "left-anterior-superior"}, {"lps", "left-posterior-superior"},
      {"rast", "right-anterior-superior"}, {"last", "left-anterior-superior"}, {"lpst", "left-posterior-superior"}};
  std::string name = lower(*space);
  if (const auto it = shortNames.find(name); it != shortNames.end()) name = it->second;
  if (name.size() > 5 && name.compare(name.size() - 5, 5, "-time") == 0) name.resize(name.size() - 5);
  if (const auto it = patientSpaces.find(name); it != patientSpaces.end()) {
    volume.anatomical = true;
    volume.superior = it->second.first;
    volume.anterior = it->second.second;
  }
}

// Geometry: space directions (with space origin) or spacings.
void readGeometry(const Fields& fields, const Layout& l, const std::string& origin, Volume& volume) {
  if (const std::string* dirs = fields.find("space directions")) {
    const std::vector<std::string> entries = vectorWords(*dirs);
    if (entries.size() != l.dimension)
      throw Error(origin + ": NRRD space directions lists " + std::to_string(entries.size()) + " entries for " +
                  std::to_string(l.dimension) + " axes");
    for (std::size_t a = 0; a < l.spatial; ++a) {
      const std::vector<double> v = parseVector(entries[l.firstSpatial + a], origin, "space directions");
      glm::dvec3 d(0.0);
      for (std::size_t c = 0; c < v.size(); ++c) d[int(c)] = v[c];
      const double length = glm::length(d);
      if (!(length > 0.0)) throw Error(origin + ": NRRD space direction of axis " + std::to_string(a) + " is zero");
      volume.spacing[int(a)] = length;
      volume.axes[a] = d / length;
    }
    if (l.spatial == 2) volume.axes[2] = glm::normalize(glm::cross(volume.axes[0], volume.axes[1]));
    if (const std::string* o = fields.find("space origin")) {
      const std::vector<double> v = parseVector(*o, origin, "space origin");
      for (std::size_t c = 0; c < v.size(); ++c) volume.position[int(c)] = v[c];
    }
  } else if (const std::string* sp = fields.find("spacings")) {
    const std::vector<std::string> entries = words(*sp);
    if (entries.size() != l.dimension)
      throw Error(origin + ": NRRD spacings lists " + std::to_string(entries.size()) + " entries for " +
                  std::to_string(l.dimension) + " axes");
    for (std::size_t a = 0; a < l.spatial; ++a) {
      const double s = parseNumber(entries[l.firstSpatial + a], origin, "spacings");
      if (std::isnan(s)) continue;  // NRRD writes nan for an axis without spacing: keep 1
      if (!(s > 0.0) || !std::isfinite(s))
        throw Error(origin + ": NRRD spacing of axis " + std::to_string(a) + " is " + entries[l.firstSpatial + a] +
                    "; it must be positive and finite");
      volume.spacing[int(a)] = s;
    }
  }
}

// Where the samples are: after the header, or in the data file a detached header names, past
// `line skip` lines.
struct Source {
  Bytes detached;  // a detached header's data file
  const std::uint8_t* base = nullptr;
  std::size_t size = 0, start = 0;
  std::string name;  // the file the samples are in, for messages
};

void findData(const Fields& fields, const std::uint8_t* data, std::size_t size, std::size_t headerEnd,
              const std::string& origin, const std::string& baseDir, Source& source) {
  source.base = data;
  source.size = size;
  source.start = headerEnd;
  source.name = origin;
  if (const std::string* file = fields.find("data file")) {
    const std::vector<std::string> parts = words(*file);
    if (parts.size() != 1 || parts[0] == "LIST")
      throw Error(origin + ": NRRD data file \"" + *file + "\" lists several files; psplat reads one data file");
    std::filesystem::path p(parts[0]);
    if (p.is_relative()) p = std::filesystem::path(baseDir) / p;
    source.name = p.string();
    source.detached = readFileBytes(source.name);
    source.base = source.detached.data();
    source.size = source.detached.size();
    source.start = 0;
  } else if (!fields.sawBlank) {
    throw Error(origin + ": NRRD header has neither a data file field nor a blank line before attached data");
  }
  if (const std::string* ls = fields.find("line skip")) {
    const double skip = parseNumber(*ls, origin, "line skip");
    if (!(skip >= 0.0 && skip <= double(source.size)))
      throw Error(origin + ": NRRD line skip " + *ls + " is negative or past the end of the data");
    std::size_t lines = std::size_t(skip);
    while (lines > 0 && source.start < source.size)
      if (source.base[source.start++] == '\n') --lines;
  }
}

// `count` ascii samples, separated by white space or commas.
std::vector<float> decodeAscii(const Source& source, std::size_t count) {
  const std::size_t available = source.size - source.start;
  // Each value takes at least one character and a separator.
  if (count - 1 > available / 2)
    throw Error(source.name + ": is shorter than its header says: " + std::to_string(available) +
                " bytes of ascii data cannot hold " + std::to_string(count) + " samples");
  std::vector<float> samples(count);
  const char* p = reinterpret_cast<const char*>(source.base + source.start);
  const char* end = reinterpret_cast<const char*>(source.base + source.size);
  for (std::size_t i = 0; i < count; ++i) {
    while (p < end && (std::isspace((unsigned char)*p) || *p == ',')) ++p;
    std::size_t n = 0;
    char text[64];
    while (p < end && n < sizeof(text) - 1 && !std::isspace((unsigned char)*p) && *p != ',') text[n++] = *p++;
    text[n] = '\0';
    char* stop = nullptr;
    const double v = std::strtod(text, &stop);
    if (n == 0 || *stop != '\0')
      throw Error(source.name + ": ascii data ends or breaks at sample " + std::to_string(i) + " of " +
                  std::to_string(count));
    if (!std::isfinite(v) || std::fabs(v) > 3.4e38)
      throw Error(source.name + ": sample " + std::to_string(i) + " is not finite; every sample must be finite");
    samples[i] = float(v);
  }
  return samples;
}

// The samples in their encoding (raw, gzip or ascii), byte order and byte skip.
std::vector<float> decodeData(const Fields& fields, const Layout& l, const std::string& origin, Source& source) {
  const std::string encoding = lower(fields.required("encoding"));
  const bool ascii = encoding == "ascii" || encoding == "text" || encoding == "txt";
  const std::string* endianText = fields.find("endian");
  if (sampleBytes(l.type) > 1 && !ascii && !endianText)
    throw Error(origin + ": NRRD header has no \"endian\" field, which " + toString(l.type) + " samples need");
  const bool bigEndian = endianText && lower(*endianText) == "big";
  if (endianText && !bigEndian && lower(*endianText) != "little")
    throw Error(origin + ": NRRD endian is \"" + *endianText + "\"; it must be little or big");
  long long byteSkip = 0;
  if (const std::string* bs = fields.find("byte skip")) {
    const double skip = parseNumber(*bs, origin, "byte skip");
    if (!(skip >= -1.0 && skip <= double(source.size)) || skip != std::floor(skip))
      throw Error(origin + ": NRRD byte skip " + *bs + " is not -1 or a whole number within the data");
    byteSkip = (long long)skip;
  }
  if (encoding == "raw") {
    if (byteSkip == -1) {
      if (l.rawBytes > source.size - source.start)
        throw Error(source.name + ": holds " + std::to_string(source.size - source.start) +
                    " bytes of data, but the header says " + std::to_string(l.rawBytes));
      source.start = source.size - l.rawBytes;
    } else if (byteSkip < 0 || std::size_t(byteSkip) > source.size - source.start) {
      throw Error(origin + ": NRRD byte skip " + std::to_string(byteSkip) + " is past the end of the data");
    } else {
      source.start += std::size_t(byteSkip);
    }
    if (l.rawBytes > source.size - source.start)
      throw Error(source.name + ": is shorter than its header says: " + std::to_string(source.size - source.start) +
                  " bytes of data, " + std::to_string(l.rawBytes) + " expected (" + std::to_string(l.count) + " " +
                  toString(l.type) + " samples)");
    return decodeSamples(source.base + source.start, l.count, l.type, bigEndian, source.name);
  }
  if (encoding == "gzip" || encoding == "gz") {
    if (byteSkip != 0) throw Error(origin + ": NRRD byte skip with gzip encoding is not supported");
    const Bytes raw = inflateExact(source.base + source.start, source.size - source.start, l.rawBytes, source.name);
    return decodeSamples(raw.data(), l.count, l.type, bigEndian, source.name);
  }
  if (ascii) return decodeAscii(source, l.count);
  throw Error(origin + ": NRRD encoding \"" + encoding + "\" is not supported; psplat reads raw, gzip and ascii");
}

}  // namespace

Volume parseNrrd(const std::uint8_t* data, std::size_t size, const std::string& origin, const std::string& baseDir) {
  HeaderLines lines(data, size);
  const Fields fields(lines, origin);
  Volume volume;
  volume.origin = origin;
  const Layout layout = readLayout(fields, origin, volume);
  readOrientation(fields, volume);
  readGeometry(fields, layout, origin, volume);
  Source source;
  findData(fields, data, size, lines.position(), origin, baseDir, source);
  volume.samples = decodeData(fields, layout, origin, source);
  return volume;
}

Volume loadNrrd(const std::string& path) {
  const Bytes bytes = readFileBytes(path);
  return parseNrrd(bytes.data(), bytes.size(), path, std::filesystem::path(path).parent_path().string());
}

}  // namespace psplat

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
#include "model/scene.h"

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
  static const std::map<std::string, SampleType> names = {
      {"signed char", SampleType::Int8},         {"int8", SampleType::Int8},
      {"int8_t", SampleType::Int8},              {"uchar", SampleType::UInt8},
      {"unsigned char", SampleType::UInt8},      {"uint8", SampleType::UInt8},
      {"uint8_t", SampleType::UInt8},            {"short", SampleType::Int16},
      {"short int", SampleType::Int16},          {"signed short", SampleType::Int16},
      {"signed short int", SampleType::Int16},   {"int16", SampleType::Int16},
      {"int16_t", SampleType::Int16},            {"ushort", SampleType::UInt16},
      {"unsigned short", SampleType::UInt16},    {"unsigned short int", SampleType::UInt16},
      {"uint16", SampleType::UInt16},            {"uint16_t", SampleType::UInt16},
      {"int", SampleType::Int32},                {"signed int", SampleType::Int32},
      {"int32", SampleType::Int32},              {"int32_t", SampleType::Int32},
      {"uint", SampleType::UInt32},              {"unsigned int", SampleType::UInt32},
      {"uint32", SampleType::UInt32},            {"uint32_t", SampleType::UInt32},
      {"float", SampleType::Float32},            {"double", SampleType::Float64}};
  const auto it = names.find(lower(value));
  if (it == names.end())
    throw Error(origin + ": NRRD type \"" + value +
                "\" is not supported; psplat reads 8, 16 and 32-bit integers, float and double");
  return it->second;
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

}  // namespace

Volume parseNrrd(const std::uint8_t* data, std::size_t size, const std::string& origin, const std::string& baseDir) {
  // Header: lines up to the first empty line (or the end, for a detached header).
  HeaderLines lines(data, size);
  std::string line;
  if (!lines.next(line) || line.size() != 8 || line.compare(0, 7, "NRRD000") != 0 || line[7] < '1' || line[7] > '5')
    throw Error(origin + ": is not a NRRD file (it must start with NRRD0001 to NRRD0005)");
  std::map<std::string, std::string> fields;
  bool sawBlank = false;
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
    fields[canonicalField(line.substr(0, colon))] = trim(line.substr(colon + 2));
  }
  auto field = [&](const char* name) -> const std::string* {
    const auto it = fields.find(name);
    return it == fields.end() ? nullptr : &it->second;
  };
  auto required = [&](const char* name) -> const std::string& {
    const std::string* v = field(name);
    if (!v) throw Error(origin + ": NRRD header has no \"" + name + "\" field");
    return *v;
  };

  const SampleType type = parseType(required("type"), origin);
  const std::string& dimText = required("dimension");
  const std::size_t dimension = parseSize(dimText, origin);
  const std::vector<std::string> sizeWords = words(required("sizes"));
  if (sizeWords.size() != dimension)
    throw Error(origin + ": NRRD dimension is " + dimText + " but sizes lists " + std::to_string(sizeWords.size()) +
                " axes");
  std::vector<std::size_t> sizes;
  for (const auto& w : sizeWords) sizes.push_back(parseSize(w, origin));
  std::vector<std::string> kinds;
  if (const std::string* k = field("kinds")) kinds = words(*k);

  Volume volume;
  volume.origin = origin;
  std::size_t firstSpatial = 0;
  if (dimension >= 2 && sizes[0] == 3 && !kinds.empty() && isComponentKind(kinds[0])) {
    volume.components = 3;
    firstSpatial = 1;
  }
  const std::size_t spatial = dimension - firstSpatial;
  if (spatial < 2 || spatial > 3)
    throw Error(origin + ": NRRD has " + std::to_string(spatial) +
                " spatial axes; psplat reads 2D height fields and 3D volumes");
  for (std::size_t a = 0; a < spatial; ++a) volume.size[a] = sizes[firstSpatial + a];

  std::size_t count = volume.components;
  for (std::size_t a = 0; a < 3; ++a) count = checkedProduct(count, volume.size[a], origin, "the sample count");
  const std::size_t rawBytes = checkedProduct(count, sampleBytes(type), origin, "the data size");
  requireMemory(rawBytes, origin, "the data");
  requireMemory(checkedProduct(count, sizeof(float), origin, "the sample array"), origin, "the sample array");

  // Orientation: a patient space names the anatomical direction of each world axis.
  if (const std::string* space = field("space")) {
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
  if (const std::string* dirs = field("space directions")) {
    const std::vector<std::string> entries = vectorWords(*dirs);
    if (entries.size() != dimension)
      throw Error(origin + ": NRRD space directions lists " + std::to_string(entries.size()) + " entries for " +
                  std::to_string(dimension) + " axes");
    for (std::size_t a = 0; a < spatial; ++a) {
      const std::vector<double> v = parseVector(entries[firstSpatial + a], origin, "space directions");
      glm::dvec3 d(0.0);
      for (std::size_t c = 0; c < v.size(); ++c) d[int(c)] = v[c];
      const double length = glm::length(d);
      if (!(length > 0.0)) throw Error(origin + ": NRRD space direction of axis " + std::to_string(a) + " is zero");
      volume.spacing[int(a)] = length;
      volume.axes[a] = d / length;
    }
    if (spatial == 2) volume.axes[2] = glm::normalize(glm::cross(volume.axes[0], volume.axes[1]));
    if (const std::string* o = field("space origin")) {
      const std::vector<double> v = parseVector(*o, origin, "space origin");
      for (std::size_t c = 0; c < v.size(); ++c) volume.position[int(c)] = v[c];
    }
  } else if (const std::string* sp = field("spacings")) {
    const std::vector<std::string> entries = words(*sp);
    if (entries.size() != dimension)
      throw Error(origin + ": NRRD spacings lists " + std::to_string(entries.size()) + " entries for " +
                  std::to_string(dimension) + " axes");
    for (std::size_t a = 0; a < spatial; ++a) {
      const double s = parseNumber(entries[firstSpatial + a], origin, "spacings");
      if (std::isnan(s)) continue;  // NRRD writes nan for an axis without spacing: keep 1
      if (!(s > 0.0) || !std::isfinite(s))
        throw Error(origin + ": NRRD spacing of axis " + std::to_string(a) + " is " + entries[firstSpatial + a] +
                    "; it must be positive and finite");
      volume.spacing[int(a)] = s;
    }
  }

  // Where the samples are.
  const Bytes* source = nullptr;
  Bytes detached;
  std::size_t dataStart = lines.position();
  std::string dataName = origin;
  if (const std::string* file = field("data file")) {
    const std::vector<std::string> parts = words(*file);
    if (parts.size() != 1 || parts[0] == "LIST")
      throw Error(origin + ": NRRD data file \"" + *file + "\" lists several files; psplat reads one data file");
    std::filesystem::path p(parts[0]);
    if (p.is_relative()) p = std::filesystem::path(baseDir) / p;
    dataName = p.string();
    detached = readFileBytes(dataName);
    source = &detached;
    dataStart = 0;
  } else if (!sawBlank) {
    throw Error(origin + ": NRRD header has neither a data file field nor a blank line before attached data");
  }
  const std::uint8_t* base = source ? source->data() : data;
  const std::size_t baseSize = source ? source->size() : size;
  if (const std::string* ls = field("line skip")) {
    const double skip = parseNumber(*ls, origin, "line skip");
    if (!(skip >= 0.0 && skip <= double(baseSize)))
      throw Error(origin + ": NRRD line skip " + *ls + " is negative or past the end of the data");
    std::size_t lines = std::size_t(skip);
    while (lines > 0 && dataStart < baseSize)
      if (base[dataStart++] == '\n') --lines;
  }

  const std::string encoding = lower(required("encoding"));
  const std::string* endianText = field("endian");
  if (sampleBytes(type) > 1 && encoding != "ascii" && encoding != "text" && encoding != "txt" && !endianText)
    throw Error(origin + ": NRRD header has no \"endian\" field, which " + toString(type) + " samples need");
  const bool bigEndian = endianText && lower(*endianText) == "big";
  if (endianText && !bigEndian && lower(*endianText) != "little")
    throw Error(origin + ": NRRD endian is \"" + *endianText + "\"; it must be little or big");
  long long byteSkip = 0;
  if (const std::string* bs = field("byte skip")) {
    const double skip = parseNumber(*bs, origin, "byte skip");
    if (!(skip >= -1.0 && skip <= double(baseSize)) || skip != std::floor(skip))
      throw Error(origin + ": NRRD byte skip " + *bs + " is not -1 or a whole number within the data");
    byteSkip = (long long)skip;
  }

  if (encoding == "raw") {
    if (byteSkip == -1) {
      if (rawBytes > baseSize - dataStart)
        throw Error(dataName + ": holds " + std::to_string(baseSize - dataStart) + " bytes of data, but the header says " +
                    std::to_string(rawBytes));
      dataStart = baseSize - rawBytes;
    } else if (byteSkip < 0 || std::size_t(byteSkip) > baseSize - dataStart) {
      throw Error(origin + ": NRRD byte skip " + std::to_string(byteSkip) + " is past the end of the data");
    } else {
      dataStart += std::size_t(byteSkip);
    }
    if (rawBytes > baseSize - dataStart)
      throw Error(dataName + ": is shorter than its header says: " + std::to_string(baseSize - dataStart) +
                  " bytes of data, " + std::to_string(rawBytes) + " expected (" + std::to_string(count) + " " +
                  toString(type) + " samples)");
    volume.samples = decodeSamples(base + dataStart, count, type, bigEndian, dataName);
  } else if (encoding == "gzip" || encoding == "gz") {
    if (byteSkip != 0) throw Error(origin + ": NRRD byte skip with gzip encoding is not supported");
    const Bytes raw = inflateExact(base + dataStart, baseSize - dataStart, rawBytes, dataName);
    volume.samples = decodeSamples(raw.data(), count, type, bigEndian, dataName);
  } else if (encoding == "ascii" || encoding == "text" || encoding == "txt") {
    // Each value takes at least one character and a separator.
    if (count - 1 > (baseSize - dataStart) / 2)
      throw Error(dataName + ": is shorter than its header says: " + std::to_string(baseSize - dataStart) +
                  " bytes of ascii data cannot hold " + std::to_string(count) + " samples");
    volume.samples.resize(count);
    const char* p = reinterpret_cast<const char*>(base + dataStart);
    const char* end = reinterpret_cast<const char*>(base + baseSize);
    for (std::size_t i = 0; i < count; ++i) {
      while (p < end && (std::isspace((unsigned char)*p) || *p == ',')) ++p;
      std::size_t n = 0;
      char text[64];
      while (p < end && n < sizeof(text) - 1 && !std::isspace((unsigned char)*p) && *p != ',') text[n++] = *p++;
      text[n] = '\0';
      char* stop = nullptr;
      const double v = std::strtod(text, &stop);
      if (n == 0 || *stop != '\0')
        throw Error(dataName + ": ascii data ends or breaks at sample " + std::to_string(i) + " of " +
                    std::to_string(count));
      if (!std::isfinite(v) || std::fabs(v) > 3.4e38)
        throw Error(dataName + ": sample " + std::to_string(i) + " is not finite; every sample must be finite");
      volume.samples[i] = float(v);
    }
  } else {
    throw Error(origin + ": NRRD encoding \"" + encoding + "\" is not supported; psplat reads raw, gzip and ascii");
  }
  return volume;
}

Volume loadNrrd(const std::string& path) {
  const Bytes bytes = readFileBytes(path);
  return parseNrrd(bytes.data(), bytes.size(), path, std::filesystem::path(path).parent_path().string());
}

}  // namespace psplat

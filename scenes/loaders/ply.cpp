#include "scenes/loaders/ply.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <sstream>
#include <vector>

#include "model/ellipsoid.h"
#include "model/view_colour.h"
#include "scenes/loaders/raw_data.h"
#include "scenes/robust_extent.h"
#include "model/error.h"

namespace psplat {

namespace {

enum class Format { Ascii, BinaryLittle, BinaryBig };

struct Property {
  std::string name;
  SampleType type = SampleType::Float32;
  bool isList = false;
  SampleType countType = SampleType::UInt8;
};

struct Element {
  std::string name;
  std::size_t count = 0;
  std::vector<Property> properties;
};

bool parseType(const std::string& name, SampleType& out) {
  static const std::pair<const char*, SampleType> names[] = {
      {"char", SampleType::Int8},     {"int8", SampleType::Int8},       {"uchar", SampleType::UInt8},
      {"uint8", SampleType::UInt8},   {"short", SampleType::Int16},     {"int16", SampleType::Int16},
      {"ushort", SampleType::UInt16}, {"uint16", SampleType::UInt16},   {"int", SampleType::Int32},
      {"int32", SampleType::Int32},   {"uint", SampleType::UInt32},     {"uint32", SampleType::UInt32},
      {"float", SampleType::Float32}, {"float32", SampleType::Float32}, {"double", SampleType::Float64},
      {"float64", SampleType::Float64}};
  for (const auto& [n, t] : names)
    if (name == n) {
      out = t;
      return true;
    }
  return false;
}

// Reads records from the body, bounded by its end.
class Body {
 public:
  Body(const std::uint8_t* data, std::size_t size, Format format, const std::string& origin)
      : p_(data), end_(data + size), format_(format), origin_(origin) {}

  double value(SampleType type, const std::string& what) {
    if (format_ == Format::Ascii) return asciiValue(what);
    const std::size_t n = sampleBytes(type);
    if (std::size_t(end_ - p_) < n) throw Error(origin_ + ": is shorter than its header says: the data end inside " + what);
    const double v = decodeSample(p_, type, format_ == Format::BinaryBig);
    p_ += n;
    return v;
  }

  std::size_t remaining() const { return std::size_t(end_ - p_); }

 private:
  double asciiValue(const std::string& what) {
    while (p_ < end_ && std::isspace(*p_)) ++p_;
    char text[64];
    std::size_t n = 0;
    while (p_ < end_ && n < sizeof(text) - 1 && !std::isspace(*p_)) text[n++] = char(*p_++);
    text[n] = '\0';
    char* stop = nullptr;
    const double v = std::strtod(text, &stop);
    if (n == 0) throw Error(origin_ + ": is shorter than its header says: the data end inside " + what);
    if (*stop != '\0') throw Error(origin_ + ": \"" + text + "\" in " + what + " is not a number");
    return v;
  }

  const std::uint8_t* p_;
  const std::uint8_t* end_;
  Format format_;
  const std::string& origin_;
};

// A header line whose first word is no PLY keyword (old Blender exports write "Created by
// Blender3D 247 ..." without "comment") is read as a comment, as other readers do; one warning
// names the first such line and counts them.
std::vector<Element> parseHeader(const std::uint8_t* data, std::size_t size, const std::string& origin, Format& format,
                                 std::size_t& bodyStart, std::vector<std::string>& warnings) {
  HeaderLines lines(data, size);
  std::string line;
  if (!lines.next(line) || line != "ply") throw Error(origin + ": is not a PLY file (it must start with \"ply\")");
  std::vector<Element> elements;
  bool haveFormat = false;
  std::size_t lineNumber = 1, strayLines = 0;
  std::string firstStray;
  for (;;) {
    if (!lines.next(line)) throw Error(origin + ": PLY header has no end_header line");
    ++lineNumber;
    std::istringstream in(line);
    std::string keyword;
    in >> keyword;
    if (keyword == "end_header") break;
    if (keyword == "comment" || keyword == "obj_info" || keyword.empty()) continue;
    if (keyword == "format") {
      std::string name, version;
      in >> name >> version;
      if (name == "ascii") format = Format::Ascii;
      else if (name == "binary_little_endian") format = Format::BinaryLittle;
      else if (name == "binary_big_endian") format = Format::BinaryBig;
      else throw Error(origin + ": PLY format \"" + name + "\" is not ascii, binary_little_endian or binary_big_endian");
      haveFormat = true;
    } else if (keyword == "element") {
      Element e;
      std::string count;
      in >> e.name >> count;
      char* stop = nullptr;
      const unsigned long long n = std::strtoull(count.c_str(), &stop, 10);
      if (count.empty() || count[0] == '-' || *stop != '\0')
        throw Error(origin + ": PLY element \"" + e.name + "\" has count \"" + count + "\", not a whole number");
      e.count = std::size_t(n);
      elements.push_back(e);
    } else if (keyword == "property") {
      if (elements.empty()) throw Error(origin + ": PLY property before any element");
      Property p;
      std::string type;
      in >> type;
      if (type == "list") {
        std::string countType, itemType;
        in >> countType >> itemType >> p.name;
        if (!parseType(countType, p.countType) || !parseType(itemType, p.type) || isFloat(p.countType))
          throw Error(origin + ": PLY list property \"" + p.name + "\" has unknown types " + countType + " " + itemType);
        p.isList = true;
      } else {
        in >> p.name;
        if (!parseType(type, p.type)) throw Error(origin + ": PLY property \"" + p.name + "\" has unknown type " + type);
      }
      elements.back().properties.push_back(p);
    } else {
      if (strayLines++ == 0) firstStray = "line " + std::to_string(lineNumber) + ", \"" + line.substr(0, 60) + "\"";
    }
  }
  if (!haveFormat) throw Error(origin + ": PLY header has no format line");
  if (strayLines > 0)
    warnings.push_back(origin + ": PLY header " + firstStray + ", starts with no PLY keyword; it was read as a comment" +
                       (strayLines > 1 ? " (and " + std::to_string(strayLines - 1) + " more such lines)" : ""));
  bodyStart = lines.position();
  return elements;
}

double unitScale(SampleType t) {
  switch (t) {
    case SampleType::UInt8: return 1.0 / 255.0;
    case SampleType::UInt16: return 1.0 / 65535.0;
    default: return 1.0;
  }
}

// The fewest bytes a record of `e` can take (a list may be empty; an ascii value is at least one
// character and a separator): a count the data cannot hold is refused before allocating.
void checkElementFits(const Element& e, Format format, const Body& body, const std::string& origin) {
  std::size_t minRecordBytes = 0;
  for (const Property& p : e.properties)
    minRecordBytes += format == Format::Ascii ? 2 : sampleBytes(p.isList ? p.countType : p.type);
  const std::size_t needed = checkedProduct(e.count, minRecordBytes, origin, "the " + e.name + " data");
  if (needed > body.remaining() + (format == Format::Ascii ? 1 : 0))
    throw Error(origin + ": is shorter than its header says: " + std::to_string(e.count) + " " + e.name +
                " records need at least " + std::to_string(needed) + " bytes, " + std::to_string(body.remaining()) +
                " remain");
}

// Read past a list property's items.
void skipList(const Property& p, Body& body, const std::string& origin, const std::string& what) {
  const double n = body.value(p.countType, what);
  if (!(n >= 0.0) || n > double(body.remaining()) + 1.0)
    throw Error(origin + ": " + what + " has a list of " + std::to_string(n) + " items, more than the file holds");
  for (std::size_t k = 0; k < std::size_t(n); ++k) body.value(p.type, what);
}

// Read past an element psplat does not use, record by record (lists make the records' sizes vary).
void skipElement(const Element& e, Body& body, const std::string& origin) {
  for (std::size_t r = 0; r < e.count; ++r)
    for (const Property& p : e.properties) {
      const std::string what = e.name + " " + std::to_string(r);
      if (p.isList) skipList(p, body, origin, what);
      else body.value(p.type, what);
    }
}

// One record's values, one per property (a list's items are read past, its value left as it was).
void readRecord(const Element& e, Body& body, const std::string& origin, const std::string& what,
                std::vector<double>& v) {
  for (std::size_t i = 0; i < e.properties.size(); ++i) {
    const Property& p = e.properties[i];
    if (p.isList) skipList(p, body, origin, what);
    else v[i] = body.value(p.type, what);
  }
}

// Where the vertex element keeps what psplat reads: each property's index in the record, -1
// where it has none, and which of the layouts (Gaussian splatting, colours, normals) it carries.
struct VertexLayout {
  int x, y, z, red, green, blue, alpha, nx, ny, nz;
  int size;  // `radius`, else `psz`, a point size taken as a diameter (as OpenGL's point size is)
  double sizeToRadius;
  const char* sizeName;
  int dc0, dc1, dc2, opacity, s0, s1, s2, q0, q1, q2, q3;
  bool gaussian, rotated, rgb, normals;
  // 3DGS's view-dependent colour: f_rest_0.. (all of red's coefficients, then green's, then
  // blue's), the degree from their count; a degree above psplat's 3 is read up to 3.
  std::vector<int> rest;
  std::uint32_t shDegree = 0, shKept = 0;
};

VertexLayout vertexLayout(const Element& e, const std::string& origin) {
  auto find = [&](const char* name) -> int {
    for (std::size_t i = 0; i < e.properties.size(); ++i)
      if (e.properties[i].name == name && !e.properties[i].isList) return int(i);
    return -1;
  };
  VertexLayout l;
  l.x = find("x"), l.y = find("y"), l.z = find("z");
  if (l.x < 0 || l.y < 0 || l.z < 0) throw Error(origin + ": PLY vertex element has no x, y and z properties");
  l.red = find("red"), l.green = find("green"), l.blue = find("blue"), l.alpha = find("alpha");
  l.nx = find("nx"), l.ny = find("ny"), l.nz = find("nz");
  const int radius = find("radius");
  l.size = radius >= 0 ? radius : find("psz");
  l.sizeToRadius = radius >= 0 ? 1.0 : 0.5;
  l.sizeName = radius >= 0 ? "radius" : "psz";
  l.dc0 = find("f_dc_0"), l.dc1 = find("f_dc_1"), l.dc2 = find("f_dc_2"), l.opacity = find("opacity");
  l.s0 = find("scale_0"), l.s1 = find("scale_1"), l.s2 = find("scale_2");
  l.q0 = find("rot_0"), l.q1 = find("rot_1"), l.q2 = find("rot_2"), l.q3 = find("rot_3");
  l.gaussian = l.dc0 >= 0 && l.dc1 >= 0 && l.dc2 >= 0 && l.opacity >= 0 && l.s0 >= 0 && l.s1 >= 0 && l.s2 >= 0;
  l.rotated = l.q0 >= 0 && l.q1 >= 0 && l.q2 >= 0 && l.q3 >= 0;
  if (l.gaussian && !l.rotated && (l.q0 >= 0 || l.q1 >= 0 || l.q2 >= 0 || l.q3 >= 0))
    throw Error(origin + ": PLY vertex element has some of rot_0..rot_3 but not all four");
  l.rgb = l.red >= 0 && l.green >= 0 && l.blue >= 0;
  l.normals = l.nx >= 0 && l.ny >= 0 && l.nz >= 0;
  for (int i = find("f_rest_0"); i >= 0; i = find(("f_rest_" + std::to_string(l.rest.size())).c_str()))
    l.rest.push_back(i);
  if (l.gaussian && !l.rest.empty()) {
    const std::size_t n = l.rest.size();
    l.shDegree = n == 9 ? 1 : n == 24 ? 2 : n == 45 ? 3 : n == 72 ? 4 : 0;
    if (l.shDegree == 0)
      throw Error(origin + ": PLY vertex element has " + std::to_string(n) + " f_rest_* properties; 3D Gaussian "
                  "splatting stores 9, 24, 45 or 72 (spherical harmonics of degree 1 to 4)");
    l.shKept = std::min(l.shDegree, kMaxShDegree);
  }
  return l;
}

// A Gaussian record's view-dependent colour (f_rest_*, channel by channel in the file) appended
// coefficient by coefficient (Scene::sh's order); false when a coefficient is not finite.
bool readSh(const std::vector<double>& v, const VertexLayout& l, std::vector<float>& sh) {
  const std::size_t perChannel = l.rest.size() / 3, kept = shFloatsPerSplat(l.shKept) / 3;
  for (std::size_t k = 0; k < kept; ++k)
    for (std::size_t c = 0; c < 3; ++c) {
      const double value = v[std::size_t(l.rest[c * perChannel + k])];
      if (!std::isfinite(value)) return false;
      sh.push_back(float(value));
    }
  return true;
}

// A Gaussian splatting record's ellipsoid, colour and opacity into `s` and `shape`; what makes
// it no Gaussian ("" when it is one): a scale or rotation that makes no ellipsoid, or a colour
// or opacity that is not a number.
std::string readGaussian(const std::vector<double>& v, const VertexLayout& l, Splat& s, std::optional<SplatShape>& shape) {
  std::string bad;
  const int scales[3] = {l.s0, l.s1, l.s2};
  for (int a = 0; a < 3 && bad.empty(); ++a)
    if (!std::isfinite(v[scales[a]]))
      bad = "scale_" + std::to_string(a) + " = " + std::to_string(v[scales[a]]) + " (log sigma; it must be finite)";
  glm::dquat rotation(1.0, 0.0, 0.0, 0.0);
  if (l.rotated) {
    rotation = glm::dquat(v[l.q0], v[l.q1], v[l.q2], v[l.q3]);  // rot_0..rot_3 are w, x, y, z
    if (bad.empty() && !(std::isfinite(v[l.q0]) && std::isfinite(v[l.q1]) && std::isfinite(v[l.q2]) && std::isfinite(v[l.q3])))
      bad = "a rotation quaternion (rot_0..rot_3) that is not finite";
  }
  if (bad.empty()) {
    std::string why;
    shape = shapeFromScaleRotation(glm::dvec3(std::exp(v[l.s0]), std::exp(v[l.s1]), std::exp(v[l.s2])), rotation, &why);
    if (!shape) {
      const bool zeroRotation = why.find("rotation quaternion is zero") != std::string::npos;
      bad = zeroRotation ? "a zero rotation quaternion (rot_0..rot_3)"
                         : "scales (scale_0..scale_2, log sigma) out of range: " + why;
    }
  }
  if (bad.empty()) {
    const glm::dvec3 dc(v[l.dc0], v[l.dc1], v[l.dc2]);
    if (!std::isfinite(dc.x + dc.y + dc.z)) bad = "a colour (f_dc_0..f_dc_2) that is not finite";
    else if (std::isnan(v[l.opacity])) bad = "an opacity that is not a number";
    // With view-dependent colour the base is kept as it is: the harmonics may bring it into range.
    s.color = l.shDegree > 0 ? glm::vec3(0.5 + kShC0 * dc) : glm::vec3(glm::clamp(0.5 + kShC0 * dc, 0.0, 1.0));
    s.alpha = float(1.0 / (1.0 + std::exp(-v[l.opacity])));
  }
  return bad;
}

// A plain point's colour, alpha and size into `s`. A size that is not a positive number gives
// radius 0, the scene kernel's (setPointSpacing sets it from the other sizes); it returns false.
bool readPoint(const std::vector<double>& v, const VertexLayout& l, const Element& e, Splat& s) {
  if (l.rgb) {
    s.color = glm::vec3(float(v[l.red] * unitScale(e.properties[l.red].type)),
                        float(v[l.green] * unitScale(e.properties[l.green].type)),
                        float(v[l.blue] * unitScale(e.properties[l.blue].type)));
    s.color = glm::clamp(s.color, 0.0f, 1.0f);
  }
  if (l.alpha >= 0) s.alpha = std::clamp(float(v[l.alpha] * unitScale(e.properties[l.alpha].type)), 0.0f, 1.0f);
  if (l.size < 0) return true;
  const double radiusValue = v[l.size] * l.sizeToRadius;
  const bool usable = radiusValue > 0.0 && radiusValue <= 3.4e38;
  s.radius = usable ? float(radiusValue) : 0.0f;
  return usable;
}

// What reading the vertex records set aside, for the warnings: the Gaussian records skipped
// and the sizes that make no radius, each counted with its first, and each splat's record.
struct SetAside {
  std::size_t skipped = 0, badSizes = 0;
  std::string firstSkipped, firstBadSize;  // "vertex 7, has ...", "vertex 7 (psz = -1)"
  std::vector<std::size_t> recordOf;       // each splat's record (Gaussians may be skipped)
};

// The scene's spacing from the new splats, and one warning for what was set aside: far-out
// records and sizes that make no radius.
void setSpacingAndWarn(const VertexLayout& l, const std::string& origin, std::size_t first, const SetAside& aside,
                       Scene& scene) {
  const std::vector<bool> far = setPointSpacing(scene, first, l.gaussian || l.size >= 0);
  std::size_t farCount = 0, firstFar = 0;
  for (std::size_t i = far.size(); i-- > 0;)
    if (far[i]) ++farCount, firstFar = i;
  std::string message;
  if (farCount > 0)
    message = std::to_string(farCount) + " of " + std::to_string(far.size()) +
              " vertices lie far outside the others (more than " + std::to_string(int(kFarOutIqrs)) +
              " inter-quartile ranges beyond the quartiles); the first, vertex " +
              std::to_string(aside.recordOf[firstFar]) + ", is at " +
              describePosition(scene.splats[first + firstFar].position) +
              ". They are kept, but the spacing and the default camera come from the others";
  if (aside.badSizes > 0)
    message += std::string(message.empty() ? "" : "; ") + std::to_string(aside.badSizes) + " of " +
               std::to_string(far.size()) + " vertices have a " + l.sizeName +
               " that is not a positive number and take the scene's kernel radius (" +
               shortNumber(scene.kernel.radius) + "); the first, " + aside.firstBadSize;
  if (!message.empty()) scene.warnings.push_back(origin + ": " + message);
}

// The vertex element's records as splats (and, for Gaussian splatting, their ellipsoids)
// appended to the scene, then the scene's kernel, spacing and shapes, and the warnings.
void readVertices(const Element& e, Body& body, const std::string& origin, Scene& scene) {
  const VertexLayout l = vertexLayout(e, origin);
  requireMemory(checkedProduct(e.count, sizeof(Splat) + (l.gaussian ? sizeof(SplatShape) : 0), origin, "the splat list"),
                origin, "the splat list");
  std::vector<double> v(e.properties.size());
  const std::size_t first = scene.splats.size();
  scene.splats.reserve(first + e.count);
  std::vector<SplatShape> shapes;  // the Gaussians' ellipsoids, one per splat from `first` on
  std::vector<float> sh;           // their view-dependent colour, Scene::sh's order
  if (l.gaussian) shapes.reserve(e.count);
  SetAside aside;
  aside.recordOf.reserve(e.count);
  for (std::size_t r = 0; r < e.count; ++r) {
    const std::string what = "vertex " + std::to_string(r);
    readRecord(e, body, origin, what, v);
    Splat s;
    s.position = {v[l.x], v[l.y], v[l.z]};
    if (!std::isfinite(s.position.x) || !std::isfinite(s.position.y) || !std::isfinite(s.position.z))
      throw Error(origin + ": " + what + " has a position that is not finite");
    if (l.gaussian) {
      std::optional<SplatShape> shape;
      std::string bad = readGaussian(v, l, s, shape);
      const std::size_t shBefore = sh.size();
      if (bad.empty() && l.shKept > 0 && !readSh(v, l, sh)) {
        sh.resize(shBefore);
        bad = "a spherical-harmonic coefficient (f_rest_*) that is not finite";
      }
      if (!bad.empty()) {  // skipped; one warning after the loop counts them
        if (aside.skipped++ == 0) aside.firstSkipped = what + ", has " + bad;
        continue;
      }
      s.radius = float(largestRadius(*shape));
      shapes.push_back(*shape);
    } else if (!readPoint(v, l, e, s) && aside.badSizes++ == 0) {
      aside.firstBadSize = what + " (" + l.sizeName + " = " + shortNumber(v[l.size]) + ")";
    }
    if (!std::isfinite(s.color.x + s.color.y + s.color.z) || !std::isfinite(s.alpha))
      throw Error(origin + ": " + what + " has a colour or opacity that is not finite");
    if (l.normals) {
      const glm::vec3 n = glm::vec3(glm::dvec3(v[l.nx], v[l.ny], v[l.nz]));
      const float length = glm::length(n);
      if (std::isfinite(length) && length > 0.0f) s.normal = n / length;
    }
    scene.splats.push_back(s);
    aside.recordOf.push_back(r);
  }
  if (l.gaussian && aside.skipped > 0) {
    if (aside.skipped == e.count)
      throw Error(origin + ": none of its " + std::to_string(e.count) +
                  " Gaussian records makes a usable Gaussian; the first, " + aside.firstSkipped);
    scene.warnings.push_back(origin + ": " + std::to_string(aside.skipped) + " of " + std::to_string(e.count) +
                             " Gaussian records were skipped; the first, " + aside.firstSkipped);
  }
  if (l.gaussian) scene.kernel.type = KernelType::Gaussian;
  if (l.shKept > 0 && scene.splats.size() > first) setSh(scene, first, l.shKept, sh);
  if (l.shDegree > kMaxShDegree)
    scene.warnings.push_back(origin + ": its Gaussians carry spherical harmonics of degree " +
                             std::to_string(l.shDegree) + "; psplat draws degrees 0 to 3 and leaves degree 4 out");
  completeSh(scene);
  if (scene.splats.size() > first) setSpacingAndWarn(l, origin, first, aside, scene);
  if (l.gaussian && !shapes.empty()) {
    addSphereShapes(scene, first);  // splats already in the scene become spheres
    scene.shapes.insert(scene.shapes.end(), shapes.begin(), shapes.end());
  } else {
    completeShapes(scene);
  }
}

}  // namespace

void parsePly(const std::uint8_t* data, std::size_t size, const std::string& origin, Scene& scene) {
  Format format = Format::Ascii;
  std::size_t bodyStart = 0;
  const std::vector<Element> elements = parseHeader(data, size, origin, format, bodyStart, scene.warnings);
  Body body(data + bodyStart, size - bodyStart, format, origin);
  bool sawVertex = false;
  for (const Element& e : elements) {
    if (e.properties.empty()) continue;
    checkElementFits(e, format, body, origin);
    if (e.name != "vertex" || sawVertex) {
      skipElement(e, body, origin);
      continue;
    }
    sawVertex = true;
    readVertices(e, body, origin, scene);
  }
  if (!sawVertex) throw Error(origin + ": PLY file has no vertex element");
}

void loadPly(const std::string& path, Scene& scene) {
  const Bytes bytes = readFileBytes(path);
  parsePly(bytes.data(), bytes.size(), path, scene);
}

}  // namespace psplat

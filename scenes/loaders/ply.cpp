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
#include "scenes/loaders/raw_data.h"
#include "scenes/robust_extent.h"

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
    std::uint8_t b[8];
    std::memcpy(b, p_, n);
    p_ += n;
    const bool big = format_ == Format::BinaryBig;
    if (big != (std::endian::native == std::endian::big))
      for (std::size_t i = 0; i < n / 2; ++i) std::swap(b[i], b[n - 1 - i]);
    switch (type) {
      case SampleType::Int8: return double(std::int8_t(b[0]));
      case SampleType::UInt8: return double(b[0]);
      case SampleType::Int16: { std::int16_t v; std::memcpy(&v, b, 2); return v; }
      case SampleType::UInt16: { std::uint16_t v; std::memcpy(&v, b, 2); return v; }
      case SampleType::Int32: { std::int32_t v; std::memcpy(&v, b, 4); return v; }
      case SampleType::UInt32: { std::uint32_t v; std::memcpy(&v, b, 4); return v; }
      case SampleType::Float32: { float v; std::memcpy(&v, b, 4); return v; }
      case SampleType::Float64: { double v; std::memcpy(&v, b, 8); return v; }
    }
    return 0.0;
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

}  // namespace

std::vector<bool> setPointSpacing(Scene& scene, std::size_t first, bool perSplatRadii) {
  const std::vector<bool> far = farOutFlags(scene, first, scene.splats.size());
  std::vector<float> radii;
  if (perSplatRadii)
    for (std::size_t i = first; i < scene.splats.size(); ++i)
      if (!far[i - first] && scene.splats[i].radius > 0.0f) radii.push_back(scene.splats[i].radius);
  if (!radii.empty()) {
    const std::size_t n = radii.size();
    std::nth_element(radii.begin(), radii.begin() + std::ptrdiff_t(n / 2), radii.end());
    scene.spacing = 0.5 * radii[n / 2];
  } else {
    glm::dvec3 lo(INFINITY), hi(-INFINITY);
    std::size_t n = 0;
    for (std::size_t i = first; i < scene.splats.size(); ++i) {
      if (far[i - first]) continue;
      lo = glm::min(lo, scene.splats[i].position);
      hi = glm::max(hi, scene.splats[i].position);
      ++n;
    }
    const double diagonal = glm::length(hi - lo);
    if (n > 0 && diagonal > 0.0 && std::isfinite(diagonal)) scene.spacing = diagonal / std::sqrt(double(n));
  }
  scene.kernel.radius = 2.0 * scene.spacing;
  return far;
}

void parsePly(const std::uint8_t* data, std::size_t size, const std::string& origin, Scene& scene) {
  Format format = Format::Ascii;
  std::size_t bodyStart = 0;
  const std::vector<Element> elements = parseHeader(data, size, origin, format, bodyStart, scene.warnings);
  Body body(data + bodyStart, size - bodyStart, format, origin);
  bool sawVertex = false;
  for (const Element& e : elements) {
    // The fewest bytes a record can take (a list may be empty; an ascii value is at least one
    // character and a separator): a count the data cannot hold is refused before allocating.
    std::size_t minRecordBytes = 0;
    for (const Property& p : e.properties)
      minRecordBytes += format == Format::Ascii ? 2 : sampleBytes(p.isList ? p.countType : p.type);
    if (e.properties.empty()) continue;
    const std::size_t needed = checkedProduct(e.count, minRecordBytes, origin, "the " + e.name + " data");
    if (needed > body.remaining() + (format == Format::Ascii ? 1 : 0))
      throw Error(origin + ": is shorter than its header says: " + std::to_string(e.count) + " " + e.name +
                  " records need at least " + std::to_string(needed) + " bytes, " + std::to_string(body.remaining()) +
                  " remain");
    if (e.name != "vertex" || sawVertex) {
      // Skip this element, record by record (lists make the records' sizes vary).
      for (std::size_t r = 0; r < e.count; ++r)
        for (const Property& p : e.properties) {
          const std::string what = e.name + " " + std::to_string(r);
          const double n = p.isList ? body.value(p.countType, what) : 1.0;
          if (!(n >= 0.0) || n > double(body.remaining()) + 1.0)
            throw Error(origin + ": " + what + " has a list of " + std::to_string(n) + " items, more than the file holds");
          for (std::size_t k = 0; k < std::size_t(n); ++k) body.value(p.type, what);
        }
      continue;
    }
    sawVertex = true;
    auto find = [&](const char* name) -> int {
      for (std::size_t i = 0; i < e.properties.size(); ++i)
        if (e.properties[i].name == name && !e.properties[i].isList) return int(i);
      return -1;
    };
    const int x = find("x"), y = find("y"), z = find("z");
    if (x < 0 || y < 0 || z < 0) throw Error(origin + ": PLY vertex element has no x, y and z properties");
    const int red = find("red"), green = find("green"), blue = find("blue"), alpha = find("alpha");
    const int nx = find("nx"), ny = find("ny"), nz = find("nz");
    // A per-point size: `radius`, else `psz`, a point size, taken as a diameter (as OpenGL's
    // point size is): radius psz / 2.
    const int radiusProperty = find("radius"), pszProperty = find("psz");
    const int sizeProperty = radiusProperty >= 0 ? radiusProperty : pszProperty;
    const double sizeToRadius = radiusProperty >= 0 ? 1.0 : 0.5;
    const char* sizeName = radiusProperty >= 0 ? "radius" : "psz";
    const int dc0 = find("f_dc_0"), dc1 = find("f_dc_1"), dc2 = find("f_dc_2"), opacity = find("opacity");
    const int s0 = find("scale_0"), s1 = find("scale_1"), s2 = find("scale_2");
    const int q0 = find("rot_0"), q1 = find("rot_1"), q2 = find("rot_2"), q3 = find("rot_3");
    const bool gaussian = dc0 >= 0 && dc1 >= 0 && dc2 >= 0 && opacity >= 0 && s0 >= 0 && s1 >= 0 && s2 >= 0;
    const bool rotated = q0 >= 0 && q1 >= 0 && q2 >= 0 && q3 >= 0;
    if (gaussian && !rotated && (q0 >= 0 || q1 >= 0 || q2 >= 0 || q3 >= 0))
      throw Error(origin + ": PLY vertex element has some of rot_0..rot_3 but not all four");
    const bool rgb = red >= 0 && green >= 0 && blue >= 0;
    const bool normals = nx >= 0 && ny >= 0 && nz >= 0;
    requireMemory(checkedProduct(e.count, sizeof(Splat) + (gaussian ? sizeof(SplatShape) : 0), origin, "the splat list"),
                  origin, "the splat list");
    std::vector<double> v(e.properties.size());
    const std::size_t first = scene.splats.size();
    scene.splats.reserve(first + e.count);
    std::vector<SplatShape> shapes;  // the Gaussians' ellipsoids, one per splat from `first` on
    if (gaussian) shapes.reserve(e.count);
    std::size_t skipped = 0;
    std::string firstSkipped;  // "vertex 7, has ...": the first record skipped and why
    std::vector<std::size_t> recordOf;  // each splat's record, from `first` on (Gaussians may be skipped)
    recordOf.reserve(e.count);
    std::size_t badSizes = 0;  // sizes that are not positive (or not finite): the scene's radius instead
    std::string firstBadSize;
    for (std::size_t r = 0; r < e.count; ++r) {
      const std::string what = "vertex " + std::to_string(r);
      for (std::size_t i = 0; i < e.properties.size(); ++i) {
        const Property& p = e.properties[i];
        if (!p.isList) {
          v[i] = body.value(p.type, what);
          continue;
        }
        const double n = body.value(p.countType, what);
        if (!(n >= 0.0) || n > double(body.remaining()) + 1.0)
          throw Error(origin + ": " + what + " has a list of " + std::to_string(n) + " items, more than the file holds");
        for (std::size_t k = 0; k < std::size_t(n); ++k) body.value(p.type, what);
      }
      Splat s;
      s.position = {v[x], v[y], v[z]};
      if (!std::isfinite(s.position.x) || !std::isfinite(s.position.y) || !std::isfinite(s.position.z))
        throw Error(origin + ": " + what + " has a position that is not finite");
      if (gaussian) {
        // A record that is no Gaussian (a scale or rotation that makes no ellipsoid, a colour or
        // opacity that is not a number) is skipped; one warning after the loop counts them.
        std::string bad;
        const int scales[3] = {s0, s1, s2};
        for (int a = 0; a < 3 && bad.empty(); ++a)
          if (!std::isfinite(v[scales[a]]))
            bad = "scale_" + std::to_string(a) + " = " + std::to_string(v[scales[a]]) + " (log sigma; it must be finite)";
        glm::dquat rotation(1.0, 0.0, 0.0, 0.0);
        if (rotated) {
          rotation = glm::dquat(v[q0], v[q1], v[q2], v[q3]);  // rot_0..rot_3 are w, x, y, z
          if (bad.empty() && !(std::isfinite(v[q0]) && std::isfinite(v[q1]) && std::isfinite(v[q2]) && std::isfinite(v[q3])))
            bad = "a rotation quaternion (rot_0..rot_3) that is not finite";
        }
        std::optional<SplatShape> shape;
        if (bad.empty()) {
          std::string why;
          shape = shapeFromScaleRotation(glm::dvec3(std::exp(v[s0]), std::exp(v[s1]), std::exp(v[s2])), rotation, &why);
          if (!shape) {
            const bool zeroRotation = why.find("rotation quaternion is zero") != std::string::npos;
            bad = zeroRotation ? "a zero rotation quaternion (rot_0..rot_3)"
                               : "scales (scale_0..scale_2, log sigma) out of range: " + why;
          }
        }
        if (bad.empty()) {
          const glm::dvec3 dc(v[dc0], v[dc1], v[dc2]);
          if (!std::isfinite(dc.x + dc.y + dc.z)) bad = "a colour (f_dc_0..f_dc_2) that is not finite";
          else if (std::isnan(v[opacity])) bad = "an opacity that is not a number";
          s.color = glm::vec3(glm::clamp(0.5 + kShC0 * dc, 0.0, 1.0));
          s.alpha = float(1.0 / (1.0 + std::exp(-v[opacity])));
        }
        if (!bad.empty()) {
          if (skipped++ == 0) firstSkipped = what + ", has " + bad;
          continue;
        }
        s.radius = float(largestRadius(*shape));
        shapes.push_back(*shape);
      } else {
        if (rgb) {
          s.color = glm::vec3(float(v[red] * unitScale(e.properties[red].type)),
                              float(v[green] * unitScale(e.properties[green].type)),
                              float(v[blue] * unitScale(e.properties[blue].type)));
          s.color = glm::clamp(s.color, 0.0f, 1.0f);
        }
        if (alpha >= 0) s.alpha = std::clamp(float(v[alpha] * unitScale(e.properties[alpha].type)), 0.0f, 1.0f);
        if (sizeProperty >= 0) {
          const double radiusValue = v[sizeProperty] * sizeToRadius;
          if (radiusValue > 0.0 && radiusValue <= 3.4e38) {
            s.radius = float(radiusValue);
          } else {
            // Radius 0 is the scene kernel's, which setPointSpacing sets from the other sizes.
            if (badSizes++ == 0) firstBadSize = what + " (" + sizeName + " = " + shortNumber(v[sizeProperty]) + ")";
            s.radius = 0.0f;
          }
        }
      }
      if (!std::isfinite(s.color.x + s.color.y + s.color.z) || !std::isfinite(s.alpha))
        throw Error(origin + ": " + what + " has a colour or opacity that is not finite");
      if (normals) {
        const glm::vec3 n = glm::vec3(glm::dvec3(v[nx], v[ny], v[nz]));
        const float length = glm::length(n);
        if (std::isfinite(length) && length > 0.0f) s.normal = n / length;
      }
      scene.splats.push_back(s);
      recordOf.push_back(r);
    }
    if (gaussian && skipped > 0) {
      if (skipped == e.count)
        throw Error(origin + ": none of its " + std::to_string(e.count) +
                    " Gaussian records makes a usable Gaussian; the first, " + firstSkipped);
      scene.warnings.push_back(origin + ": " + std::to_string(skipped) + " of " + std::to_string(e.count) +
                               " Gaussian records were skipped; the first, " + firstSkipped);
    }
    if (gaussian) scene.kernel.type = KernelType::Gaussian;
    if (scene.splats.size() > first) {
      const std::vector<bool> far = setPointSpacing(scene, first, gaussian || sizeProperty >= 0);
      std::size_t farCount = 0, firstFar = 0;
      for (std::size_t i = far.size(); i-- > 0;)
        if (far[i]) ++farCount, firstFar = i;
      // One warning for what was set aside: far-out records and sizes that make no radius.
      std::string message;
      if (farCount > 0)
        message = std::to_string(farCount) + " of " + std::to_string(far.size()) +
                  " vertices lie far outside the others (more than " + std::to_string(int(kFarOutIqrs)) +
                  " inter-quartile ranges beyond the quartiles); the first, vertex " +
                  std::to_string(recordOf[firstFar]) + ", is at " + describePosition(scene.splats[first + firstFar].position) +
                  ". They are kept, but the spacing and the default camera come from the others";
      if (badSizes > 0)
        message += std::string(message.empty() ? "" : "; ") + std::to_string(badSizes) + " of " +
                   std::to_string(far.size()) + " vertices have a " + sizeName +
                   " that is not a positive number and take the scene's kernel radius (" +
                   shortNumber(scene.kernel.radius) + "); the first, " + firstBadSize;
      if (!message.empty()) scene.warnings.push_back(origin + ": " + message);
    }
    if (gaussian && !shapes.empty()) {
      addSphereShapes(scene, first);  // splats already in the scene become spheres
      scene.shapes.insert(scene.shapes.end(), shapes.begin(), shapes.end());
    } else {
      completeShapes(scene);
    }
  }
  if (!sawVertex) throw Error(origin + ": PLY file has no vertex element");
}

void loadPly(const std::string& path, Scene& scene) {
  const Bytes bytes = readFileBytes(path);
  parsePly(bytes.data(), bytes.size(), path, scene);
}

}  // namespace psplat

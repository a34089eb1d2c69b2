// InVesalius .inv3 projects (inv3.h): the tar archive (tar.h) found in the gzip'd or plain file,
// main.plist (plist.h) read for the image's file name, shape, numpy dtype and spacing, and the
// image's samples checked against them.
#include "scenes/loaders/inv3.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>
#include <vector>

#include "scenes/loaders/header_fields.h"
#include "scenes/loaders/plist.h"
#include "scenes/loaders/raw_data.h"
#include "scenes/loaders/tar.h"
#include <psplat/scene.h>
#include "model/error.h"

namespace psplat {
namespace {

using loaders::detail::describe;
using loaders::detail::parsePlist;
using loaders::detail::PlistValue;
using loaders::detail::readTar;
using loaders::detail::shown;
using loaders::detail::TarEntry;
using loaders::detail::withoutDotSlash;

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
  const PlistValue main = parsePlist(data + mainEntry->offset, mainEntry->size, where);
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

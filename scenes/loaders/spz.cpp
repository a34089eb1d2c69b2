#include "scenes/loaders/spz.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>
#include <vector>

#include <zstd.h>

#include "model/error.h"
#include "scenes/loaders/gaussian_records.h"
#include "scenes/loaders/header_fields.h"
#include "scenes/loaders/ply.h"
#include "scenes/loaders/raw_data.h"
#include "model/view_colour.h"

namespace psplat {

namespace {

using loaders::detail::le32;
using loaders::detail::le64;

constexpr std::uint32_t kMagic = 0x5053474e;  // "NGSP"
constexpr std::size_t kLegacyHeaderBytes = 16, kHeaderBytes = 32;
constexpr double kColorScale = 0.15;  // the format's scale of the degree-0 SH coefficient
constexpr std::uint8_t kFlagAntialiased = 0x1, kFlagExtensions = 0x2;

struct Header {
  std::uint32_t version = 0, points = 0;
  int shDegree = 0, fractionalBits = 0;
  std::uint8_t flags = 0;
};

// SH coefficients per colour channel beyond degree 0.
int shCoefficients(int degree) { return (degree + 1) * (degree + 1) - 1; }

// The six attribute arrays, in the order the format stores them.
struct Streams {
  const std::uint8_t *positions, *alphas, *colors, *scales, *rotations, *sh;
};
std::size_t streamBytes(const Header& h, int attribute) {
  const std::size_t n = h.points;
  switch (attribute) {
    case 0: return n * 9;
    case 1: return n;
    case 2: case 3: return n * 3;
    case 4: return n * (h.version >= 3 ? 4 : 3);
    default: return n * std::size_t(shCoefficients(h.shDegree)) * 3;
  }
}
const char* const kStreamNames[6] = {"positions", "alphas", "colours", "scales", "rotations", "spherical harmonics"};

void checkFields(const Header& h, const std::string& origin) {
  if (h.points == 0) throw Error(origin + ": the SPZ header's point count is 0: the file holds no Gaussians");
  if (h.shDegree > 4)
    throw Error(origin + ": the SPZ header's SH degree is " + std::to_string(h.shDegree) + "; the format defines 0 to 4");
  if (h.fractionalBits > 24)
    throw Error(origin + ": the SPZ header's fractional bits are " + std::to_string(h.fractionalBits) +
                "; positions are 24-bit fixed point, so at most 24");
}

// Quaternion w, x, y, z from version 2's three bytes (x, y, z; w >= 0).
glm::dquat firstThree(const std::uint8_t* r) {
  const glm::dvec3 v = glm::dvec3(r[0], r[1], r[2]) / 127.5 - 1.0;
  return glm::dquat(std::sqrt(std::max(0.0, 1.0 - glm::dot(v, v))), v.x, v.y, v.z);
}

// From version 3's smallest three: the largest component's index (x, y, z, w = 0..3) in the top
// two bits, below it each other component, from w down to x, as a 9-bit magnitude over
// (2^9 - 1) / sqrt(1/2) and a sign bit.
glm::dquat smallestThree(const std::uint8_t* r) {
  std::uint32_t word = le32(r);
  const int largest = int(word >> 30);
  double q[4] = {0, 0, 0, 0};  // x, y, z, w
  double sum = 0.0;
  for (int i = 3; i >= 0; --i) {
    if (i == largest) continue;
    const double magnitude = double(word & 511u) / 511.0 * std::sqrt(0.5);
    q[i] = (word >> 9) & 1u ? -magnitude : magnitude;
    sum += q[i] * q[i];
    word >>= 10;
  }
  q[largest] = std::sqrt(std::max(0.0, 1.0 - sum));
  return glm::dquat(q[3], q[0], q[1], q[2]);
}

// The points into the scene, then the header's notes and `notes` as warnings (nothing is added
// when it throws).
void decode(const Header& h, const Streams& s, const std::string& origin, std::vector<std::string> notes,
            Scene& scene) {
  requireMemory(checkedProduct(h.points, sizeof(Splat) + sizeof(SplatShape), origin, "the splat list"), origin,
                "the splat list");
  const double unit = std::ldexp(1.0, -h.fractionalBits);
  // View-dependent colour: int8 around 128 over 128, coefficient by coefficient, channel by
  // channel (Scene::sh's order); degree 4's last 9 coefficients are left out.
  const std::uint32_t kept = std::min<std::uint32_t>(std::uint32_t(h.shDegree), kMaxShDegree);
  const std::size_t stored = std::size_t(shCoefficients(h.shDegree)) * 3, keptFloats = shFloatsPerSplat(kept);
  std::vector<float> sh(keptFloats);
  GaussianSink sink(origin, "point", h.points, kept);
  for (std::size_t i = 0; i < h.points; ++i) {
    GaussianRecord r;
    for (int a = 0; a < 3; ++a) {
      const std::uint8_t* p = s.positions + 9 * i + 3 * a;
      std::int32_t fixed = std::int32_t(std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16);
      if (fixed & 0x800000) fixed -= 0x1000000;  // sign extension of 24 bits
      r.position[a] = fixed * unit;
      r.sigma[a] = std::exp(s.scales[3 * i + a] / 16.0 - 10.0);
      const double dc = (s.colors[3 * i + a] / 255.0 - 0.5) / kColorScale;
      r.color[a] = 0.5 + kShC0 * dc;
    }
    r.alpha = s.alphas[i] / 255.0;
    r.rotation = h.version >= 3 ? smallestThree(s.rotations + 4 * i) : firstThree(s.rotations + 3 * i);
    if (kept == 0) {
      r.color = glm::clamp(r.color, 0.0, 1.0);
    }
    for (std::size_t k = 0; k < keptFloats; ++k) sh[k] = (float(s.sh[stored * i + k]) - 128.0f) / 128.0f;
    sink.add(i, r, sh.data());
  }
  sink.finish(scene);
  scene.warnings.insert(scene.warnings.end(), notes.begin(), notes.end());
  if (h.shDegree > int(kMaxShDegree))
    scene.warnings.push_back(origin + ": its Gaussians carry spherical harmonics of degree " +
                             std::to_string(h.shDegree) + "; psplat draws degrees 0 to 3 and leaves degree 4 out");
  if (h.flags & kFlagAntialiased) {
    scene.aa = AAMode::Mip;
    scene.warnings.push_back(origin + ": the SPZ header says the splats were trained with anti-aliasing "
                             "(Mip-Splatting), so it is drawn with --aa mip unless you choose a scheme");
  }
}

// Versions 1 to 3: a gzip stream of the 16-byte header and the attributes.
void parseLegacy(const std::uint8_t* data, std::size_t size, const std::string& origin, Scene& scene) {
  const Bytes raw = inflateBounded(data, size, memoryLimitBytes(), origin);
  if (raw.size() < kLegacyHeaderBytes)
    throw Error(origin + ": the SPZ gzip stream holds " + std::to_string(raw.size()) +
                " bytes, fewer than its 16-byte header");
  if (le32(raw.data()) != kMagic)
    throw Error(origin + ": the SPZ header's magic is not \"NGSP\" (0x5053474e): this gzip file is not SPZ");
  Header h;
  h.version = le32(raw.data() + 4);
  h.points = le32(raw.data() + 8);
  h.shDegree = raw[12], h.fractionalBits = raw[13], h.flags = raw[14];
  if (h.version == 1)
    throw Error(origin + ": SPZ version 1 (float16 positions, never released) is not read; versions 2 to 4 are");
  if (h.version < 2 || h.version > 3)
    throw Error(origin + ": the SPZ header's version is " + std::to_string(h.version) +
                "; a gzip SPZ file is version 2 or 3 (version 4 files start with \"NGSP\")");
  checkFields(h, origin);
  std::size_t need = 0;
  for (int a = 0; a < 6; ++a) need += streamBytes(h, a);
  const std::size_t have = raw.size() - kLegacyHeaderBytes;
  const bool extensions = h.flags & kFlagExtensions;
  if (have < need || (have > need && !extensions))
    throw Error(origin + ": the SPZ stream holds " + std::to_string(have) + " bytes after its header, but " +
                std::to_string(h.points) + " points of SH degree " + std::to_string(h.shDegree) + " in version " +
                std::to_string(h.version) + " take " + std::to_string(need) +
                (have < need ? ": the file is truncated or its point count is wrong"
                             : ": the point count does not match the stream"));
  std::vector<std::string> notes;
  if (have > need)
    notes.push_back(origin + ": its " + std::to_string(have - need) +
                             " bytes of vendor extensions are skipped");
  const std::uint8_t* at = raw.data() + kLegacyHeaderBytes;
  const std::uint8_t* p[6];
  for (int a = 0; a < 6; ++a) p[a] = at, at += streamBytes(h, a);
  decode(h, {p[0], p[1], p[2], p[3], p[4], p[5]}, origin, std::move(notes), scene);
}

// Version 4: a plain 32-byte header, extension records, a table of contents and one zstd stream
// per attribute.
void parseVersion4(const std::uint8_t* data, std::size_t size, const std::string& origin, Scene& scene) {
  if (size < kHeaderBytes)
    throw Error(origin + ": the SPZ file holds " + std::to_string(size) + " bytes, fewer than its 32-byte header");
  Header h;
  h.version = le32(data + 4);
  h.points = le32(data + 8);
  h.shDegree = data[12], h.fractionalBits = data[13], h.flags = data[14];
  const unsigned streams = data[15];
  const std::uint32_t toc = le32(data + 16);
  if (h.version != 4)
    throw Error(origin + ": the SPZ header's version is " + std::to_string(h.version) +
                "; a file that starts with \"NGSP\" is version 4 (versions 2 and 3 are gzip streams)");
  checkFields(h, origin);
  const unsigned expected = h.shDegree > 0 ? 6 : 5;
  if (streams != 6 && streams != expected)
    throw Error(origin + ": the SPZ header's stream count is " + std::to_string(streams) + "; SH degree " +
                std::to_string(h.shDegree) + " needs 6 (or 5 without spherical harmonics)");
  if (toc < kHeaderBytes || !loaders::detail::within(toc, std::uint64_t(streams) * 16, size))
    throw Error(origin + ": the SPZ header's table of contents offset " + std::to_string(toc) +
                " lies outside the file's " + std::to_string(size) + " bytes (or before the header's end)");
  std::vector<std::string> notes;
  if (toc > kHeaderBytes)
    notes.push_back(origin + ": its " + std::to_string(toc - kHeaderBytes) +
                             " bytes of vendor extensions are skipped");
  // Every stream's sizes checked before anything is decompressed.
  std::uint64_t at = toc + std::uint64_t(streams) * 16;
  std::uint64_t offsets[6], compressed[6];
  std::size_t total = 0;
  for (unsigned a = 0; a < streams; ++a) {
    compressed[a] = le64(data + toc + 16 * a);
    const std::uint64_t uncompressed = le64(data + toc + 16 * a + 8);
    if (uncompressed != streamBytes(h, int(a)))
      throw Error(origin + ": the SPZ table of contents gives the " + kStreamNames[a] + " stream " +
                  std::to_string(uncompressed) + " bytes, but " + std::to_string(h.points) + " points take " +
                  std::to_string(streamBytes(h, int(a))) + ": the point count does not match the streams");
    if (!loaders::detail::within(at, compressed[a], size))
      throw Error(origin + ": the SPZ " + kStreamNames[a] + " stream (" + std::to_string(compressed[a]) +
                  " compressed bytes at byte " + std::to_string(at) + ") runs past the file's end: it is truncated");
    offsets[a] = at;
    at += compressed[a];
    total += std::size_t(uncompressed);
  }
  if (at != size)
    throw Error(origin + ": the SPZ file has " + std::to_string(size - at) +
                " bytes after its last stream; its table of contents does not describe it");
  requireMemory(total, origin, "the decompressed streams");
  std::vector<Bytes> out(6);
  for (unsigned a = 0; a < streams; ++a) {
    out[a].resize(streamBytes(h, int(a)));
    const std::size_t got = ZSTD_decompress(out[a].data(), out[a].size(), data + offsets[a], compressed[a]);
    if (ZSTD_isError(got))
      throw Error(origin + ": the SPZ " + kStreamNames[a] + " stream is not valid zstd data (" +
                  ZSTD_getErrorName(got) + ")");
    if (got != out[a].size())
      throw Error(origin + ": the SPZ " + kStreamNames[a] + " stream holds " + std::to_string(got) +
                  " bytes, but its table of contents says " + std::to_string(out[a].size()));
  }
  decode(h, {out[0].data(), out[1].data(), out[2].data(), out[3].data(), out[4].data(), out[5].data()}, origin, std::move(notes), scene);
}

}  // namespace

void parseSpz(const std::uint8_t* data, std::size_t size, const std::string& origin, Scene& scene) {
  if (size >= 4 && le32(data) == kMagic) return parseVersion4(data, size, origin, scene);
  if (isGzip(data, size)) return parseLegacy(data, size, origin, scene);
  throw Error(origin + ": not an SPZ file: it starts with neither \"NGSP\" (version 4) nor a gzip stream "
              "(versions 2 and 3)");
}

void loadSpz(const std::string& path, Scene& scene) {
  const Bytes bytes = readFileBytes(path);
  parseSpz(bytes.data(), bytes.size(), path, scene);
}

}  // namespace psplat

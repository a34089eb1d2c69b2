// 3D Gaussian splatting files written by the tests from a few Gaussians: the 3DGS PLY layout,
// SPZ (versions 2 and 3 as one gzip stream, version 4 with zstd streams) and .splat, each encoded
// as the format's public description says (the SPZ quantisation of positions, scales, rotations,
// colours and alphas; .splat's bytes), so that a loader test can check a file in each format
// against the PLY it came from. Test code: not a writer psplat ships.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <zstd.h>

#include "tests/common/test_files.h"

namespace psplat::test {

// One 3DGS record: position, f_dc, opacity logit, log scales, rot_0..3 (w x y z).
struct GaussianPoint {
  glm::vec3 position{0.0f};
  glm::vec3 dc{0.0f};
  float opacity = 0.0f;
  glm::vec3 logScale{0.0f};
  glm::vec4 rotation{1, 0, 0, 0};  // rot_0..rot_3 in that order: the quaternion's w, x, y, z
  // f_rest_0.. as a 3DGS PLY stores them: red's coefficients, then green's, then blue's (9, 24
  // or 45 for degree 1, 2, 3); empty for none.
  std::vector<float> rest;
};

// A binary little-endian 3DGS file of `points`; without rot_* properties when `rotations` is false.
inline std::string gaussianPly(const std::vector<GaussianPoint>& points, bool rotations = true) {
  std::string header = "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(points.size()) + "\n";
  for (const char* name : {"x", "y", "z", "nx", "ny", "nz", "f_dc_0", "f_dc_1", "f_dc_2", "opacity", "scale_0", "scale_1",
                           "scale_2"})
    header += std::string("property float ") + name + "\n";
  if (rotations) header += "property float rot_0\nproperty float rot_1\nproperty float rot_2\nproperty float rot_3\n";
  const std::size_t rest = points.empty() ? 0 : points[0].rest.size();
  for (std::size_t i = 0; i < rest; ++i) header += "property float f_rest_" + std::to_string(i) + "\n";
  header += "end_header\n";
  std::vector<float> body;
  for (const GaussianPoint& r : points) {
    body.insert(body.end(), {r.position.x, r.position.y, r.position.z, 0, 0, 0, r.dc.x, r.dc.y, r.dc.z, r.opacity,
                             r.logScale.x, r.logScale.y, r.logScale.z});
    if (rotations) body.insert(body.end(), {r.rotation.x, r.rotation.y, r.rotation.z, r.rotation.w});
    body.insert(body.end(), r.rest.begin(), r.rest.end());
  }
  return header + bytesOf(body);
}

inline std::uint8_t quantised(double v) { return std::uint8_t(std::clamp(std::lround(v), 0l, 255l)); }
inline void putLe(std::string& out, std::uint64_t v, int bytes) {
  for (int b = 0; b < bytes; ++b) out += char((v >> (8 * b)) & 0xff);
}

// The quaternion of rot_0..3 normalised, as x, y, z, w.
inline glm::dvec4 unitXyzw(const glm::vec4& wxyz) {
  const glm::dvec4 q = glm::normalize(glm::dvec4(wxyz.y, wxyz.z, wxyz.w, wxyz.x));
  return q;
}

struct SpzOptions {
  int version = 3;
  int fractionalBits = 12;
  bool antialiased = false;
  // SH degree of the file: each point's `rest` quantised (int8 around 128, times 128, coefficient
  // by coefficient, channel by channel), zeros (byte 128) where a point has none.
  int shDegree = 0;
};

// The six attribute streams of an SPZ file.
inline std::vector<std::string> spzStreams(const std::vector<GaussianPoint>& points, const SpzOptions& o) {
  std::vector<std::string> s(6);
  for (const GaussianPoint& p : points) {
    for (int a = 0; a < 3; ++a) putLe(s[0], std::uint32_t(std::lround(p.position[a] * std::ldexp(1.0, o.fractionalBits))), 3);
    s[1] += char(quantised(255.0 / (1.0 + std::exp(-double(p.opacity)))));
    for (int a = 0; a < 3; ++a) s[2] += char(quantised(p.dc[a] * 0.15 * 255.0 + 127.5));
    for (int a = 0; a < 3; ++a) s[3] += char(quantised((p.logScale[a] + 10.0) * 16.0));
    glm::dvec4 q = unitXyzw(p.rotation);
    if (o.version == 2) {
      if (q.w < 0) q = -q;
      for (int a = 0; a < 3; ++a) s[4] += char(quantised(q[a] * 127.5 + 127.5));
    } else {
      int largest = 0;
      for (int i = 1; i < 4; ++i)
        if (std::abs(q[i]) > std::abs(q[largest])) largest = i;
      if (q[largest] < 0) q = -q;
      std::uint32_t word = std::uint32_t(largest);
      for (int i = 0; i < 4; ++i) {
        if (i == largest) continue;
        const std::uint32_t magnitude = std::uint32_t(std::lround(511.0 * std::abs(q[i]) / std::sqrt(0.5)));
        word = (word << 10) | (q[i] < 0 ? 1u << 9 : 0u) | std::min(magnitude, 511u);
      }
      putLe(s[4], word, 4);
    }
    const std::size_t perChannel = std::size_t((o.shDegree + 1) * (o.shDegree + 1) - 1);
    for (std::size_t k = 0; k < perChannel; ++k)
      for (std::size_t c = 0; c < 3; ++c) {
        const std::size_t have = p.rest.size() / 3;
        const double v = k < have ? p.rest[c * have + k] : 0.0;
        s[5] += char(quantised(std::round(v * 128.0) + 128.0));
      }
  }
  return s;
}

// The 16-byte header and the streams of a version 2 or 3 file before gzip (to break a field).
inline std::string spzLegacyRaw(const std::vector<GaussianPoint>& points, const SpzOptions& o = {});

// An SPZ file of `points`: version 2 or 3 a gzip stream, version 4 zstd streams.
inline std::string spzFile(const std::vector<GaussianPoint>& points, const SpzOptions& o = {}) {
  if (o.version < 4) return gzip(spzLegacyRaw(points, o));
  const std::vector<std::string> streams = spzStreams(points, o);
  std::string header;
  putLe(header, 0x5053474e, 4);
  putLe(header, std::uint32_t(o.version), 4);
  putLe(header, points.size(), 4);
  header += char(o.shDegree);
  header += char(o.fractionalBits);
  header += char(o.antialiased ? 1 : 0);
  header += char(6);
  putLe(header, 32, 4);
  header += std::string(12, '\0');
  std::string toc, body;
  for (const std::string& s : streams) {
    std::string packed(ZSTD_compressBound(s.size()), '\0');
    packed.resize(ZSTD_compress(packed.data(), packed.size(), s.data(), s.size(), 3));
    putLe(toc, packed.size(), 8);
    putLe(toc, s.size(), 8);
    body += packed;
  }
  return header + toc + body;
}

inline std::string spzLegacyRaw(const std::vector<GaussianPoint>& points, const SpzOptions& o) {
  std::string raw;
  putLe(raw, 0x5053474e, 4);
  putLe(raw, std::uint32_t(o.version), 4);
  putLe(raw, points.size(), 4);
  raw += char(o.shDegree);
  raw += char(o.fractionalBits);
  raw += char(o.antialiased ? 1 : 0);
  raw += char(0);
  for (const std::string& s : spzStreams(points, o)) raw += s;
  return raw;
}

// A .splat file of `points`: 32 bytes each, position, linear scales, RGBA bytes, rotation bytes.
inline std::string splatFile(const std::vector<GaussianPoint>& points) {
  std::string out;
  constexpr double kC0 = 0.28209479177387814;
  for (const GaussianPoint& p : points) {
    std::vector<float> f = {p.position.x, p.position.y, p.position.z, std::exp(p.logScale.x), std::exp(p.logScale.y),
                            std::exp(p.logScale.z)};
    out += bytesOf(f);
    for (int a = 0; a < 3; ++a) out += char(quantised(std::clamp(0.5 + kC0 * p.dc[a], 0.0, 1.0) * 255.0));
    out += char(quantised(255.0 / (1.0 + std::exp(-double(p.opacity)))));
    const glm::dvec4 q = unitXyzw(p.rotation);
    for (double c : {q.w, q.x, q.y, q.z}) out += char(quantised(c * 128.0 + 128.0));
  }
  return out;
}

}  // namespace psplat::test

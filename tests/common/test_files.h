// Small data files written by the tests themselves (in the test's own folder, temp_folder.h),
// gzip streams and raw bytes for them, and the message of the psplat::Error a call throws
// (error_of.h).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <zlib.h>

#include <glm/glm.hpp>

#include "model/scene.h"
#include "tests/common/error_of.h"
#include "tests/common/temp_folder.h"

namespace psplat::test {

// `raw` compressed as a gzip stream, as .nii.gz files and NRRD's gzip encoding hold it.
inline std::string gzip(const std::string& raw) {
  z_stream z{};
  deflateInit2(&z, 6, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY);
  std::string out(deflateBound(&z, uLong(raw.size())) + 32, '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(raw.data()));
  z.avail_in = uInt(raw.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = uInt(out.size());
  deflate(&z, Z_FINISH);
  out.resize(z.total_out);
  deflateEnd(&z);
  return out;
}

template <typename T>
std::string bytesOf(const std::vector<T>& values) {
  std::string s(values.size() * sizeof(T), '\0');
  if (!values.empty()) std::memcpy(s.data(), values.data(), s.size());
  return s;
}

inline std::string sharedData(const std::string& name) { return std::string(PSPLAT_SHARED_DIR) + "/data/" + name; }

// The largest absolute difference of two 3x3 matrices' entries (covariances of loaded shapes).
inline double largestDifference(const glm::dmat3& a, const glm::dmat3& b) {
  double worst = 0.0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) worst = std::max(worst, std::abs(a[c][r] - b[c][r]));
  return worst;
}

}  // namespace psplat::test

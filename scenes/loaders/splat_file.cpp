#include "scenes/loaders/splat_file.h"

#include <cstring>

#include "model/error.h"
#include "scenes/loaders/gaussian_records.h"
#include "scenes/loaders/raw_data.h"

namespace psplat {

namespace {
float floatAt(const std::uint8_t* p) {
  std::uint32_t u = std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 | std::uint32_t(p[3]) << 24;
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}
}  // namespace

void parseSplatFile(const std::uint8_t* data, std::size_t size, const std::string& origin, Scene& scene) {
  if (size == 0) throw Error(origin + ": the .splat file is empty (it holds one 32-byte record per Gaussian)");
  if (size % kSplatRecordBytes != 0)
    throw Error(origin + ": the .splat file holds " + std::to_string(size) + " bytes, not a whole number of 32-byte " +
                "records (" + std::to_string(size / kSplatRecordBytes) + " records and " +
                std::to_string(size % kSplatRecordBytes) + " bytes more): it is truncated or not a .splat file");
  const std::size_t count = size / kSplatRecordBytes;
  requireMemory(checkedProduct(count, sizeof(Splat) + sizeof(SplatShape), origin, "the splat list"), origin,
                "the splat list");
  GaussianSink sink(origin, "record", count);
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint8_t* p = data + i * kSplatRecordBytes;
    GaussianRecord r;
    r.position = {floatAt(p), floatAt(p + 4), floatAt(p + 8)};
    r.sigma = {floatAt(p + 12), floatAt(p + 16), floatAt(p + 20)};
    r.color = glm::dvec3(p[24], p[25], p[26]) / 255.0;
    r.alpha = p[27] / 255.0;
    auto unit = [&](int k) { return (double(p[28 + k]) - 128.0) / 128.0; };
    r.rotation = glm::dquat(unit(0), unit(1), unit(2), unit(3));
    sink.add(i, r);
  }
  sink.finish(scene);
}

void loadSplatFile(const std::string& path, Scene& scene) {
  const Bytes bytes = readFileBytes(path);
  parseSplatFile(bytes.data(), bytes.size(), path, scene);
}

}  // namespace psplat

#include "core/draw_order_cache.h"

#include <bit>
#include <cstddef>
#include <cstring>

namespace psplat {

namespace {

// A new field in one of these changes what a frame draws: add it to FrameKey.
static_assert(sizeof(Camera) == 120, "Camera changed: key FrameKey on the new field");
static_assert(sizeof(ImageSize) == 8, "ImageSize changed: key FrameKey on the new field");
static_assert(sizeof(Kernel) == 16, "Kernel changed: key FrameKey on the new field");
static_assert(sizeof(PrimitiveSettings) == 32, "PrimitiveSettings changed: key FrameKey on the new field");
static_assert(offsetof(PrimitiveSettings, shDegree) == 28, "PrimitiveSettings changed: key FrameKey on the new field");
// The arrays are hashed as bytes: a new field is hashed with the rest, and there is no padding
// whose indeterminate bytes could make one frame two.
static_assert(sizeof(Splat) == 3 * 8 + 3 * 4 + 4 + 4 + 3 * 4, "Splat changed: check it has no padding");
static_assert(sizeof(SplatShape) == 4 * 3 * 4, "SplatShape changed: check it has no padding");

void put(std::vector<std::uint64_t>& key, double v) { key.push_back(std::bit_cast<std::uint64_t>(v)); }
void put(std::vector<std::uint64_t>& key, std::uint64_t v) { key.push_back(v); }
template <int N, class T>
void put(std::vector<std::uint64_t>& key, const glm::vec<N, T>& v) {
  for (int i = 0; i < N; ++i) put(key, v[i]);
}

constexpr std::uint64_t kPrime1 = 0x9E3779B185EBCA87ull, kPrime2 = 0xC2B2AE3D27D4EB4Full,
                        kPrime3 = 0x165667B19E3779F9ull, kPrime4 = 0x85EBCA77C2B2AE63ull,
                        kPrime5 = 0x27D4EB2F165667C5ull;

std::uint64_t load(const unsigned char* p) {
  std::uint64_t v;
  std::memcpy(&v, p, 8);
  return v;
}

std::uint64_t mix(std::uint64_t acc, std::uint64_t input) { return std::rotl(acc + input * kPrime2, 31) * kPrime1; }

}  // namespace

std::uint64_t hashBytes(const void* data, std::size_t bytes) {
  const auto* p = static_cast<const unsigned char*>(data);
  std::size_t i = 0;
  std::uint64_t h = kPrime5;
  if (bytes >= 32) {
    // Four independent lanes of 8 bytes: the loop runs at memory speed.
    std::uint64_t v[4] = {kPrime1 + kPrime2, kPrime2, 0, 0 - kPrime1};
    for (; i + 32 <= bytes; i += 32)
      for (int lane = 0; lane < 4; ++lane) v[lane] = mix(v[lane], load(p + i + 8 * lane));
    h = std::rotl(v[0], 1) + std::rotl(v[1], 7) + std::rotl(v[2], 12) + std::rotl(v[3], 18);
    for (int lane = 0; lane < 4; ++lane) h = (h ^ mix(0, v[lane])) * kPrime1 + kPrime4;
  }
  h += bytes;
  for (; i + 8 <= bytes; i += 8) h = std::rotl(h ^ mix(0, load(p + i)), 27) * kPrime1 + kPrime4;
  for (; i < bytes; ++i) h = std::rotl(h ^ (p[i] * kPrime5), 11) * kPrime1;
  h ^= h >> 33;
  h *= kPrime2;
  h ^= h >> 29;
  h *= kPrime3;
  return h ^ (h >> 32);
}

FrameKey::FrameKey(const Scene& scene, const PrimitiveSettings& settings, Composite composite, bool showK,
                   double maxPointSize, std::span<const std::uint64_t> extra, std::optional<std::uint64_t> revision,
                   const FrameCamera* camera) {
  std::vector<std::uint64_t>& k = words_;
  k.reserve(32 + extra.size());
  const Camera& c = camera ? camera->camera : scene.camera;
  const ImageSize& image = camera ? camera->image : scene.image;
  put(k, c.eye);
  put(k, c.target);
  put(k, c.up);
  put(k, c.fovYDeg);
  put(k, std::uint64_t(c.projection));
  put(k, c.orthoHeight);
  put(k, c.nearDepth);
  put(k, c.principalOffset);
  put(k, std::uint64_t(image.width) << 32 | image.height);
  put(k, scene.spacing);
  put(k, std::uint64_t(scene.kernel.type));
  put(k, scene.kernel.radius);
  put(k, std::uint64_t(scene.splats.size()));
  put(k, revision ? *revision : hashBytes(scene.splats.data(), scene.splats.size() * sizeof(Splat)));
  put(k, std::uint64_t(scene.shapes.size()));
  put(k, revision ? *revision : hashBytes(scene.shapes.data(), scene.shapes.size() * sizeof(SplatShape)));
  put(k, std::uint64_t(settings.aa));
  put(k, std::uint64_t(settings.footprint));
  put(k, std::uint64_t(settings.kernel));
  put(k, settings.filterScale);
  put(k, std::uint64_t(settings.spheres));
  put(k, std::uint64_t(settings.shDegree));
  put(k, std::uint64_t(scene.shDegree));
  put(k, revision ? *revision : hashBytes(scene.sh.data(), scene.sh.size() * sizeof(float)));
  put(k, std::uint64_t(composite));
  put(k, std::uint64_t(showK));
  put(k, maxPointSize);
  k.insert(k.end(), extra.begin(), extra.end());
}

const DrawOrder& DrawOrderCache::get(const Scene& scene, const PrimitiveSettings& settings, Composite composite,
                                     bool showK, double maxPointSize, std::span<const std::uint64_t> extra,
                                     std::optional<std::uint64_t> revision, const FrameCamera* camera) {
  FrameKey key(scene, settings, composite, showK, maxPointSize, extra, revision, camera);
  lastWasHit_ = key == key_;
  if (!lastWasHit_) {
    ++generation_;
    // Invalid until prepared: an Error from a degenerate camera leaves nothing stale behind.
    key_ = FrameKey{};
    prepareDrawOrder(scene, settings, composite, showK, maxPointSize, order_, scratch_, camera);
    key_ = std::move(key);
  }
  return order_;
}

}  // namespace psplat

#include "core/draw_order_cache.h"

#include <bit>
#include <cstring>

namespace psplat {

namespace {

// A new field in one of these changes what a frame draws: add it to the key below.
static_assert(sizeof(Camera) == 88, "Camera changed: key DrawOrderCache on the new field");
static_assert(sizeof(ImageSize) == 8, "ImageSize changed: key DrawOrderCache on the new field");
static_assert(sizeof(Kernel) == 16, "Kernel changed: key DrawOrderCache on the new field");
static_assert(sizeof(PrimitiveSettings) == 32, "PrimitiveSettings changed: key DrawOrderCache on the new field");

constexpr std::size_t kSampledSplats = 64;

void put(std::vector<std::uint64_t>& key, double v) { key.push_back(std::bit_cast<std::uint64_t>(v)); }
void put(std::vector<std::uint64_t>& key, float v) { key.push_back(std::bit_cast<std::uint32_t>(v)); }
void put(std::vector<std::uint64_t>& key, std::uint64_t v) { key.push_back(v); }
void put(std::vector<std::uint64_t>& key, const void* p) { key.push_back(std::uint64_t(std::uintptr_t(p))); }
template <int N, class T>
void put(std::vector<std::uint64_t>& key, const glm::vec<N, T>& v) {
  for (int i = 0; i < N; ++i) put(key, v[i]);
}

}  // namespace

const DrawOrder& DrawOrderCache::get(const Scene& scene, const PrimitiveSettings& settings, Composite composite,
                                     bool showK, double maxPointSize) {
  std::vector<std::uint64_t>& k = probe_;
  k.clear();
  put(k, &scene);
  put(k, scene.splats.data());
  put(k, std::uint64_t(scene.splats.size()));
  put(k, scene.shapes.data());
  put(k, std::uint64_t(scene.shapes.size()));
  const Camera& c = scene.camera;
  put(k, c.eye);
  put(k, c.target);
  put(k, c.up);
  put(k, c.fovYDeg);
  put(k, c.nearDepth);
  put(k, std::uint64_t(scene.image.width) << 32 | scene.image.height);
  put(k, scene.spacing);
  put(k, std::uint64_t(scene.kernel.type));
  put(k, scene.kernel.radius);
  put(k, std::uint64_t(settings.aa));
  put(k, std::uint64_t(settings.footprint));
  put(k, std::uint64_t(settings.kernel));
  put(k, settings.filterScale);
  put(k, std::uint64_t(settings.spheres));
  put(k, std::uint64_t(composite));
  put(k, std::uint64_t(showK));
  put(k, maxPointSize);
  const std::size_t n = scene.splats.size();
  const std::size_t samples = std::min(n, kSampledSplats);
  for (std::size_t j = 0; j < samples; ++j) {
    const std::size_t i = samples > 1 ? j * (n - 1) / (samples - 1) : 0;
    put(k, scene.splats[i].position);
    put(k, scene.splats[i].radius);
    if (i < scene.shapes.size()) {
      for (const glm::vec3& axis : scene.shapes[i].axes) put(k, axis);
      put(k, scene.shapes[i].radii);
    }
  }

  lastWasHit_ = valid_ && key_ == probe_;
  if (!lastWasHit_) {
    // Invalid until prepared: an Error from a degenerate camera leaves nothing stale behind.
    valid_ = false;
    prepareDrawOrder(scene, settings, composite, showK, maxPointSize, order_, scratch_);
    std::swap(key_, probe_);
    valid_ = true;
  }
  return order_;
}

}  // namespace psplat

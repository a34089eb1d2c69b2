// SplatRenderer's scene on the device (splat_renderer.h): the splats and shapes written once at
// setScene, again where update() says they were edited, and the buffers they replace retired
// by frame slot.
#include "engine/splat_renderer.h"
#include "engine/renderer_parts.h"

#include <algorithm>
#include <cstring>

#include "core/primitive.h"
#include "model/error.h"

namespace psplat {
namespace {

template <class F>
auto guarded(const char* call, F&& body) -> decltype(body()) {
  return guardedCall("SplatRenderer", call, std::forward<F>(body));
}

}  // namespace

void SplatRenderer::retire(Buffer&& buffer) {
  if (!buffer.buffer) return;
  // Every slot whose submission may still read it: those prepared since they last began, but for
  // the slot being prepared, whose last submission has completed (beginFrame).
  Retired old;
  for (std::uint32_t i = 0; i < slots_.size(); ++i)
    if (slots_[i].pending && !(frameBegun_ && i == frame_)) old.waits.push_back({i, slots_[i].epoch});
  old.buffer = std::move(buffer);
  if (!old.waits.empty()) retired_.push_back(std::move(old));
}

void SplatRenderer::setScene(const Scene& scene) {
  guarded("setScene", [&] {
    adoptedHash_.reset();
    // A failure half-way leaves no scene rather than half of one.
    scene_ = nullptr;
    sceneSplats_ = sceneShapes_ = 0;
    const std::size_t count = std::max<std::size_t>(scene.splats.size(), 1);
    const bool shapes = !scene.shapes.empty();
    if (shapes && scene.shapes.size() != scene.splats.size())
      throw Error("the scene has " + std::to_string(scene.shapes.size()) + " shapes for " +
                  std::to_string(scene.splats.size()) + " splats; it needs one per splat, or none");
    // The old buffers may be read by pending slots: retired, never overwritten in place.
    const std::size_t shapeCount = shapes ? count : 1;  // spheres: one record stands in (every binding is written)
    if (splats_.device.size < count * sizeof(gpu::GpuSplat)) {
      retire(std::move(splats_.device));
      retire(std::move(splats_.staging));
      splats_ = {};
      splats_ = createUploadBuffer(ctx_, count * sizeof(gpu::GpuSplat), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                   "splat buffer", options_.forceStaging);
    } else if (splats_.device.mapped) {
      // Host-written in place: pending slots may read it, so it is replaced.
      Buffer fresh = createBuffer(ctx_, splats_.device.size, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT |
                                  VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Upload, "splat buffer");
      retire(std::exchange(splats_.device, std::move(fresh)));
    }
    if (shapes_.device.size < shapeCount * sizeof(gpu::GpuShape)) {
      retire(std::move(shapes_.device));
      retire(std::move(shapes_.staging));
      shapes_ = {};
      shapes_ = createUploadBuffer(ctx_, shapeCount * sizeof(gpu::GpuShape), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                   "shape buffer", options_.forceStaging);
    } else if (shapes_.device.mapped && shapes) {
      Buffer fresh = createBuffer(ctx_, shapes_.device.size, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT |
                                  VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Upload, "shape buffer");
      retire(std::exchange(shapes_.device, std::move(fresh)));
    }
    for (FrameSlot& slot : slots_) slot.descriptorsDirty = true;
    origin_ = sceneOrigin(scene);
    scene_ = &scene;
    sceneSplats_ = scene.splats.size();
    sceneShapes_ = scene.shapes.size();
    writeSplats(0, scene.splats.size());
    if (!shapes) {
      std::memset(shapes_.target(), 0, sizeof(gpu::GpuShape));
      shapes_.wrote(0, sizeof(gpu::GpuShape));
    }
    ++revision_;
  });
}

void SplatRenderer::update(std::size_t first, std::size_t count) {
  guarded("update", [&] {
    if (!scene_) throw Error("SplatRenderer::update was called with no scene; call setScene(scene) first");
    if (scene_->splats.size() != sceneSplats_ || scene_->shapes.size() != sceneShapes_)
      throw Error("the scene now has " + std::to_string(scene_->splats.size()) + " splats and " +
                  std::to_string(scene_->shapes.size()) + " shapes, setScene saw " + std::to_string(sceneSplats_) +
                  " and " + std::to_string(sceneShapes_) + "; a scene that grows or shrinks is set again (setScene)");
    if (first > sceneSplats_ || count > sceneSplats_ - first)
      throw Error("the update range [" + std::to_string(first) + ", " + std::to_string(first + count) +
                  ") lies outside the scene's " + std::to_string(sceneSplats_) + " splats");
    if (count == 0) return;
    if (splats_.device.mapped) {
      // Written in place by the host, which pending slots may be reading: a fresh copy of the
      // whole buffer instead (the staged path copies in the command buffer, after their reads).
      setScene(*scene_);
      return;
    }
    writeSplats(first, count);
    ++revision_;
    adoptedHash_.reset();
  });
}

void SplatRenderer::writeSplats(std::size_t first, std::size_t count) {
  const Scene& scene = *scene_;
  auto* out = static_cast<gpu::GpuSplat*>(splats_.target());
  for (std::size_t i = first; i < first + count; ++i) out[i] = storedSplat(scene, i, origin_);
  splats_.wrote(0, splats_.device.size);  // a staged copy takes the whole buffer
  if (!scene.shapes.empty()) {
    auto* shapes = static_cast<gpu::GpuShape*>(shapes_.target());
    for (std::size_t i = first; i < first + count; ++i) shapes[i] = gpuShape(scene, i);
    shapes_.wrote(0, shapes_.device.size);
  }
}

std::uint64_t SplatRenderer::deviceBytes(bool deviceLocalOnly) const {
  std::uint64_t bytes = 0;
  auto add = [&](const Buffer& b) {
    if (b.buffer && (!deviceLocalOnly || b.deviceLocal())) bytes += b.size;
  };
  add(splats_.device);
  add(shapes_.device);
  add(footprint_);
  for (const FrameSlot& slot : slots_) add(slot.order);
  return bytes;
}

void SplatRenderer::adopt(const Scene& scene) {
  // The older forms see another scene, or an edit in place of this one, by its contents.
  const std::uint64_t hash = sceneContentHash(scene);
  if (adoptedHash_ && *adoptedHash_ == hash) {  // the same contents (another copy of them too): the same splats
    scene_ = &scene;
    return;
  }
  setScene(scene);
  adoptedHash_ = hash;
}

}  // namespace psplat

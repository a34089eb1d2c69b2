// SplatRenderer's scene on the device (splat_renderer.h): the splats, shapes and view-dependent
// colour coefficients written once at setScene, again where update() says they were edited, and
// the buffers they replace retired by frame slot.
#include "engine/splat_renderer.h"
#include "engine/renderer_parts.h"

#include <algorithm>
#include <cstring>

#include "core/primitive.h"
#include "engine/device_memory.h"
#include "model/view_colour.h"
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

bool SplatRenderer::readersPending() const {
  for (std::uint32_t i = 0; i < slots_.size(); ++i)
    if (slots_[i].pending && !(frameBegun_ && i == frame_)) return true;
  return false;
}

void SplatRenderer::prepareWrite(UploadBuffer& buffer, const char* purpose) {
  if (!readersPending()) return;  // nothing on the device reads it now: written in place
  if (buffer.device.mapped) {
    // The device reads the host's writes where they are: a fresh buffer, the old one retired.
    Buffer fresh = createBuffer(ctx_, buffer.device.size,
                                VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                MemoryUse::Upload, purpose);
    retire(std::exchange(buffer.device, std::move(fresh)));
    for (FrameSlot& slot : slots_) slot.descriptorsDirty = true;
  } else if (!buffer.pending) {
    // A recorded copy may still read the staging buffer: a fresh one (nothing in the old one is
    // still to copy).
    Buffer fresh = createBuffer(ctx_, buffer.staging.size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUse::Staging, purpose);
    retire(std::exchange(buffer.staging, std::move(fresh)));
  }
}

void SplatRenderer::requireSceneMemory(std::size_t count, std::size_t shapeCount, std::size_t shFloats) const {
  // What the renderer will hold for the scene: its buffers (reused where large enough) with their
  // staging copies where the device's memory is not host-written, each frame slot's draw order
  // (made at prepare), and, while pending frames read them, the buffers these replace.
  std::vector<BufferNeed> needs;
  std::uint64_t replaced = 0;
  auto upload = [&](const UploadBuffer& held, std::size_t bytes, const char* purpose, const char* staging) {
    const bool grows = held.device.size < bytes;
    const std::uint64_t size = grows ? bytes : held.device.size;
    needs.push_back({purpose, size, MemoryUse::Upload});
    if (grows ? uploadIsStaged(ctx_, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, options_.forceStaging)
              : !held.device.mapped)
      needs.push_back({staging, size, MemoryUse::Staging});
    if (readersPending()) replaced += held.device.size + held.staging.size;
  };
  upload(splats_, count * sizeof(gpu::GpuSplat), "splat buffer", "its staging copy");
  upload(shapes_, shapeCount * sizeof(gpu::GpuShape), "shape buffer", "the shapes' staging copy");
  upload(sh_, shFloats * sizeof(float), "view-dependent colour buffer", "its coefficients' staging copy");
  if (replaced) needs.push_back({"the buffers pending frames still read", replaced, MemoryUse::Upload});
  std::uint64_t order = 0;
  for (const FrameSlot& slot : slots_) order += std::max(slot.orderCapacity, count) * sizeof(std::uint32_t);
  needs.push_back({"draw order", order, MemoryUse::HostWrite});  // 4 bytes a splat per frame slot
  MemoryRefusal refusal;
  refusal.what = "the raster backend's scene";
  refusal.splats = count;
  refusal.advice = shapeCount > 1 ? "draw fewer splats, spheres instead of ellipsoids (a scene without shapes: " +
                                        std::to_string(sizeof(gpu::GpuShape)) + " bytes a splat less), or on a device "
                                        "with more memory"
                                  : "draw fewer splats, or on a device with more memory";
  requireDeviceMemory(ctx_, needs, refusal);
}

void SplatRenderer::setScene(const Scene& scene) {
  guarded("setScene", [&] {
    const std::size_t count = std::max<std::size_t>(scene.splats.size(), 1);
    const bool shapes = !scene.shapes.empty();
    if (shapes && scene.shapes.size() != scene.splats.size())
      throw Error("the scene has " + std::to_string(scene.shapes.size()) + " shapes for " +
                  std::to_string(scene.splats.size()) + " splats; it needs one per splat, or none");
    const std::size_t shapeCount = shapes ? count : 1;  // spheres: one record stands in (every binding is written)
    // A scene the device cannot hold is refused before anything is allocated or written: the
    // renderer keeps its scene and its frames.
    // View-dependent colour: the coefficients as the scene holds them (one stand-in float without).
    if (scene.sh.size() != scene.splats.size() * shFloatsPerSplat(scene.shDegree))
      throw Error("the scene has " + std::to_string(scene.sh.size()) + " spherical-harmonic coefficients for " +
                  std::to_string(scene.splats.size()) + " splats of degree " + std::to_string(scene.shDegree) +
                  "; it needs " + std::to_string(shFloatsPerSplat(scene.shDegree)) + " a splat");
    const std::size_t shFloats = std::max<std::size_t>(scene.sh.size(), 1);
    requireSceneMemory(count, shapeCount, shFloats);
    adoptedHash_.reset();
    // A failure half-way leaves no scene rather than half of one.
    scene_ = nullptr;
    sceneSplats_ = sceneShapes_ = sceneSh_ = 0;
    // The old buffers may be read by pending slots: retired, never overwritten in place.
    if (splats_.device.size < count * sizeof(gpu::GpuSplat)) {
      retire(std::move(splats_.device));
      retire(std::move(splats_.staging));
      splats_ = {};
      splats_ = createUploadBuffer(ctx_, count * sizeof(gpu::GpuSplat), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                   "splat buffer", options_.forceStaging);
    } else {
      prepareWrite(splats_, "splat buffer");
    }
    bool freshShapes = false;
    if (shapes_.device.size < shapeCount * sizeof(gpu::GpuShape)) {
      freshShapes = true;
      retire(std::move(shapes_.device));
      retire(std::move(shapes_.staging));
      shapes_ = {};
      shapes_ = createUploadBuffer(ctx_, shapeCount * sizeof(gpu::GpuShape), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                   "shape buffer", options_.forceStaging);
    } else if (shapes) {
      prepareWrite(shapes_, "shape buffer");
    }
    bool freshSh = false;
    if (sh_.device.size < shFloats * sizeof(float)) {
      freshSh = true;
      retire(std::move(sh_.device));
      retire(std::move(sh_.staging));
      sh_ = {};
      sh_ = createUploadBuffer(ctx_, shFloats * sizeof(float), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                               "view-dependent colour buffer", options_.forceStaging);
    } else if (!scene.sh.empty()) {
      prepareWrite(sh_, "view-dependent colour buffer");
    }
    for (FrameSlot& slot : slots_) slot.descriptorsDirty = true;
    origin_ = sceneOrigin(scene);
    scene_ = &scene;
    sceneSplats_ = scene.splats.size();
    sceneShapes_ = scene.shapes.size();
    sceneSh_ = scene.sh.size();
    writeSplats(0, scene.splats.size());
    if (scene.sh.empty() && freshSh) {  // never read without coefficients: the stand-in alone
      std::memset(sh_.target(), 0, sizeof(float));
      sh_.wrote(0, sizeof(float));
    }
    if (!shapes && freshShapes) {  // spheres never read it: a new buffer's stand-in record alone
      std::memset(shapes_.target(), 0, sizeof(gpu::GpuShape));
      shapes_.wrote(0, sizeof(gpu::GpuShape));
    }
    ++revision_;
  });
}

void SplatRenderer::update(std::size_t first, std::size_t count) {
  guarded("update", [&] {
    if (!scene_) throw Error("SplatRenderer::update was called with no scene; call setScene(scene) first");
    if (scene_->splats.size() != sceneSplats_ || scene_->shapes.size() != sceneShapes_ || scene_->sh.size() != sceneSh_)
      throw Error("the scene now has " + std::to_string(scene_->splats.size()) + " splats and " +
                  std::to_string(scene_->shapes.size()) + " shapes, setScene saw " + std::to_string(sceneSplats_) +
                  " and " + std::to_string(sceneShapes_) + "; a scene that grows or shrinks is set again (setScene)");
    if (first > sceneSplats_ || count > sceneSplats_ - first)
      throw Error("the update range [" + std::to_string(first) + ", " + std::to_string(first + count) +
                  ") lies outside the scene's " + std::to_string(sceneSplats_) + " splats");
    if (count == 0) return;
    if (splats_.device.mapped && readersPending()) {
      // The device reads the host's writes where they are, and a pending frame reads this
      // buffer: the whole scene goes into a fresh one. (Staged, only the range is copied, in the
      // command buffer, after those frames' reads.)
      setScene(*scene_);
      return;
    }
    prepareWrite(splats_, "splat buffer");
    if (!scene_->shapes.empty()) prepareWrite(shapes_, "shape buffer");
    if (!scene_->sh.empty()) prepareWrite(sh_, "view-dependent colour buffer");
    writeSplats(first, count);
    ++revision_;
    adoptedHash_.reset();
  });
}

void SplatRenderer::writeSplats(std::size_t first, std::size_t count) {
  const Scene& scene = *scene_;
  auto* out = static_cast<gpu::GpuSplat*>(splats_.target());
  for (std::size_t i = first; i < first + count; ++i) out[i] = storedSplat(scene, i, origin_);
  splats_.wrote(first * sizeof(gpu::GpuSplat), count * sizeof(gpu::GpuSplat));
  if (!scene.shapes.empty()) {
    auto* shapes = static_cast<gpu::GpuShape*>(shapes_.target());
    for (std::size_t i = first; i < first + count; ++i) shapes[i] = gpuShape(scene, i);
    shapes_.wrote(first * sizeof(gpu::GpuShape), count * sizeof(gpu::GpuShape));
  }
  if (!scene.sh.empty()) {
    const std::size_t stride = shFloatsPerSplat(scene.shDegree);
    std::memcpy(static_cast<float*>(sh_.target()) + first * stride, scene.sh.data() + first * stride,
                count * stride * sizeof(float));
    sh_.wrote(first * stride * sizeof(float), count * stride * sizeof(float));
  }
}

void SplatRenderer::recordLayerDepth(VkCommandBuffer cmd, VkImageView depth, VkFormat depthFormat) {
  guardedCall("SplatRenderer", "recordLayerDepth", [&] {
    if (!prepared_ || !settings_.layers || !hostDepth_)
      throw Error("recordLayerDepth needs a frame prepared with RenderSettings::layers and the host's view "
                  "(prepare(settings, hostView)), recorded first");
    if (!depthPass_) depthPass_ = std::make_unique<LayerDepthPass>(ctx_, std::uint32_t(slots_.size()));
    depthPass_->record(cmd, frame_, layers_->buffer(frame_), *hostDepth_, depth, depthFormat);
  });
}

std::uint64_t SplatRenderer::deviceBytes(bool deviceLocalOnly) const {
  std::uint64_t bytes = 0;
  auto add = [&](const Buffer& b) {
    if (b.buffer && (!deviceLocalOnly || b.deviceLocal())) bytes += b.size;
  };
  add(splats_.device);
  add(shapes_.device);
  add(sh_.device);
  add(footprint_);
  for (const FrameSlot& slot : slots_) add(slot.order);
  if (layers_ && !deviceLocalOnly) bytes += layers_->deviceBytes();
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

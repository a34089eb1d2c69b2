// ComputeSplatRenderer's scene and memory (compute_renderer.h): the scene it keeps by reference
// and the revision its updates count, the older prepare forms that take a scene, and where each
// binding's memory lives.
#include "engine/compute_renderer.h"
#include "engine/renderer_parts.h"

#include "model/error.h"

namespace psplat {
namespace {

template <class F>
auto guarded(const char* call, F&& body) -> decltype(body()) {
  return guardedCall("ComputeSplatRenderer", call, std::forward<F>(body));
}

}  // namespace

// What each binding's memory is for: the tile pass's own scratch and output stay on the device,
// the counters come back to the host, and the rest the host writes each prepared frame.
MemoryUse ComputeSplatRenderer::memoryUse(std::uint32_t binding) {
  switch (binding) {
    case PSPLAT_CBINDING_PIXELS:
    case PSPLAT_CBINDING_ACCUMULATION: return MemoryUse::DeviceOnly;
    case PSPLAT_CBINDING_SKIPPED: return MemoryUse::Readback;
    default: return MemoryUse::HostWrite;
  }
}

void ComputeSplatRenderer::setScene(const Scene& scene) {
  adoptedHash_.reset();
  scene_ = &scene;
  sceneSplats_ = scene.splats.size();
  sceneShapes_ = scene.shapes.size();
  ++revision_;
}

void ComputeSplatRenderer::update(std::size_t first, std::size_t count) {
  guarded("update", [&] {
    if (!scene_) throw Error("ComputeSplatRenderer::update was called with no scene; call setScene(scene) first");
    if (first > sceneSplats_ || count > sceneSplats_ - first)
      throw Error("the update range [" + std::to_string(first) + ", " + std::to_string(first + count) +
                  ") lies outside the scene's " + std::to_string(sceneSplats_) + " splats");
    // The set-up is made from the scene on the CPU each prepared frame: a new revision is all.
    ++revision_;
    adoptedHash_.reset();
  });
}

void ComputeSplatRenderer::adopt(const Scene& scene) {
  // The older forms see another scene, or an edit in place of this one, by its contents.
  const std::uint64_t hash = sceneContentHash(scene);
  if (adoptedHash_ && *adoptedHash_ == hash) {  // the same contents (another copy of them too): the same splats
    scene_ = &scene;
    return;
  }
  setScene(scene);
  adoptedHash_ = hash;
}

FrameStats ComputeSplatRenderer::prepare(const Scene& scene, const RenderSettings& settings) {
  return guarded("prepare", [&] {
    adopt(scene);
    return prepareFrame(settings, nullptr);
  });
}

FrameStats ComputeSplatRenderer::prepare(Scene& scene, const RenderSettings& settings, const HostView& view) {
  return guarded("prepare", [&] {
    const HostCamera host = hostCamera(view);
    scene.camera = host.camera;
    scene.image = host.image;
    adopt(scene);
    return prepareFrame(settings, nullptr);
  });
}

}  // namespace psplat

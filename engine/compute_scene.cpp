// ComputeSplatRenderer's scene and memory (compute_renderer.h): the scene it keeps by reference
// and the revision its updates count, the older prepare forms that take a scene, where each
// binding's memory lives, and the refusal of a frame too large for the bins or the device.
#include "engine/compute_renderer.h"
#include "engine/renderer_parts.h"

#include "engine/device_memory.h"

#include <cstring>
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
    case PSPLAT_CBINDING_SKIPPED:
    case PSPLAT_CBINDING_LAYERS: return MemoryUse::Readback;
    default: return MemoryUse::HostWrite;
  }
}

std::size_t ComputeSplatRenderer::pixelBytes(std::uint32_t output) {
  return output == PSPLAT_OUTPUT_RGBA8 ? 4 : output == PSPLAT_OUTPUT_RGBA32F ? 16 : 8;
}

namespace {
const char* const kFewer = "draw fewer or smaller splats, a smaller image, or with the raster backend "
                           "(RenderSettings::backend = Backend::Raster), ";
}  // namespace

void ComputeSplatRenderer::checkBinLimits(std::uint64_t records, std::uint64_t entries, std::size_t drawn) {
  const std::uint64_t slots = std::uint64_t(PSPLAT_LIST_SLOT_MASK) + 1;
  if (records > slots)
    throw Error("the compute backend's bin lists name at most " + withThousands(slots) + " splats that cover pixels " +
                    "in one frame (2^" + std::to_string(PSPLAT_LIST_SLOT_BITS) + ", PSPLAT_LIST_SLOT_BITS), and this " +
                    "frame has " + withThousands(records) + " of its " + withThousands(drawn) + " splats drawn; " +
                    kFewer + "which has no such limit",
                Error::Kind::Unsupported);
  if (entries > 0xffffffffull)
    throw Error("the compute backend's bin lists would hold " + withThousands(entries) + " entries in one frame (" +
                    std::to_string(entries / std::max<std::uint64_t>(records, 1)) + " bins a splat for " +
                    withThousands(records) + " splats that cover pixels), more than 2^32 - 1; " + kFewer +
                    "which has no such limit",
                Error::Kind::Unsupported);
}

void ComputeSplatRenderer::requireFrameMemory(const FrameSlot& slot, const RenderSettings& settings,
                                              std::size_t records, std::size_t drawn) const {
  checkBinLimits(records, bins_.entries, drawn);
  // What prepareFrame asks each binding for (the same sizes, grown as ensureBuffer grows them).
  const std::size_t pixels = std::size_t(slot.extent.width) * slot.extent.height;
  const std::size_t texels = !slot.ellipsoids                          ? 0
                             : settings.footprint == FootprintMode::Plane ? PSPLAT_SHAPE_TEXELS_PLANE
                                                                          : PSPLAT_SHAPE_TEXELS_WHITENED;
  const std::uint32_t passes = std::max<std::uint32_t>(1, (bins_.longestList + PSPLAT_LIST_WINDOW - 1) / PSPLAT_LIST_WINDOW);
  std::array<std::size_t, PSPLAT_CBINDING_COUNT> bytes{};
  std::array<const char*, PSPLAT_CBINDING_COUNT> purpose{};
  auto ask = [&](std::uint32_t binding, std::size_t size, const char* name) {
    bytes[binding] = size;
    purpose[binding] = name;
  };
  ask(PSPLAT_CBINDING_FOOTPRINT, 2 * sizeof(float) * settings.lutEntries * PSPLAT_KERNEL_COUNT, "footprint tables");
  ask(PSPLAT_CBINDING_SPLATS, records * sizeof(gpu::TileSplat), "splat set-up buffer");
  ask(PSPLAT_CBINDING_SHAPES, (texels ? records * texels : 1) * sizeof(glm::vec4), "ellipsoid set-up buffer");
  ask(PSPLAT_CBINDING_LIST, bins_.entries * bins_.layout.listWords() * sizeof(std::uint32_t), "bin lists");
  ask(PSPLAT_CBINDING_TILES, bins_.ranges.size() * sizeof(std::uint32_t), "bin ranges");
  ask(PSPLAT_CBINDING_PIXELS, pixels * pixelBytes(output_), "compute pixels");
  ask(PSPLAT_CBINDING_SKIPPED, (settings.composite == Composite::Under ? pixels : 1) * sizeof(std::uint32_t),
      "skipped evaluations");
  ask(PSPLAT_CBINDING_ACCUMULATION, (passes > 1 ? pixels : 1) * sizeof(glm::vec4), "accumulation between tile passes");
  ask(PSPLAT_CBINDING_PARAMS, sizeof(gpu::ComputeParams), "compute parameters");
  ask(PSPLAT_CBINDING_LAYER_SPLATS, (settings.layers ? records : 1) * sizeof(gpu::TileLayer), "layer set-up buffer");
  ask(PSPLAT_CBINDING_LAYERS, (settings.layers ? pixels : 1) * PSPLAT_LAYER_WORDS * sizeof(std::uint32_t), "layers");
  std::vector<BufferNeed> needs;
  for (std::uint32_t b = 0; b < PSPLAT_CBINDING_COUNT; ++b)
    needs.push_back({purpose[b] ? purpose[b] : "compute buffer", grownCapacity(slot.buffers[b].size, bytes[b]),
                     memoryUse(b)});
  std::uint64_t others = 0;  // the other frame slots keep theirs
  for (const FrameSlot& other : slots_)
    if (&other != &slot)
      for (const Buffer& buffer : other.buffers) others += buffer.size;
  if (others) needs.push_back({"the other frame slots' buffers", others, MemoryUse::HostWrite});
  MemoryRefusal refusal;
  refusal.what = "the compute backend's frame";
  refusal.splats = drawn;
  refusal.splatsWord = "splats drawn";
  refusal.advice = std::string(kFewer) + "which keeps " + std::to_string(sizeof(gpu::GpuSplat)) +
                   " bytes a splat on the device (" + std::to_string(sizeof(gpu::GpuSplat) + sizeof(gpu::GpuShape)) +
                   " with ellipsoids) and 4 a splat for each frame in flight";
  requireDeviceMemory(ctx_, needs, refusal);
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
    hostDepth_.reset();
    return prepareFrame(settings, nullptr);
  });
}

FrameStats ComputeSplatRenderer::prepare(Scene& scene, const RenderSettings& settings, const HostView& view) {
  return guarded("prepare", [&] {
    const HostCamera host = hostCamera(view);
    hostDepth_ = glm::dvec3(host.depthScale, host.depthOffset, host.camera.projection == Projection::Orthographic);
    scene.camera = host.camera;
    scene.image = host.image;
    adopt(scene);
    return prepareFrame(settings, nullptr);
  });
}

void ComputeSplatRenderer::recordLayerDepth(VkCommandBuffer cmd, VkImageView depth, VkFormat depthFormat) {
  guarded("recordLayerDepth", [&] {
    const FrameSlot& slot = slots_[frame_];
    if (!slot.prepared || !slot.settings.layers || !hostDepth_)
      throw Error("recordLayerDepth needs a frame prepared with RenderSettings::layers and the host's view "
                  "(prepare(settings, hostView)), recorded first");
    if (!depthPass_) depthPass_ = std::make_unique<LayerDepthPass>(ctx_, std::uint32_t(slots_.size()));
    const LayerBuffer layers{slot.buffers[PSPLAT_CBINDING_LAYERS].buffer.get(), 1u, 0u, slot.extent};
    depthPass_->record(cmd, frame_, layers, *hostDepth_, depth, depthFormat);
  });
}

PixelLayers ComputeSplatRenderer::readLayers() const {
  return guarded("readLayers", [&] {
    const FrameSlot& slot = slots_[frame_];
    if (!slot.prepared || !slot.settings.layers)
      throw Error("readLayers was called for a frame prepared without layers; set RenderSettings::layers before prepare()");
    const Buffer& buffer = slot.buffers[PSPLAT_CBINDING_LAYERS];
    buffer.invalidate();
    const auto* words = static_cast<const std::uint32_t*>(buffer.mapped);
    PixelLayers out;
    out.width = slot.extent.width;
    out.height = slot.extent.height;
    const std::size_t pixels = std::size_t(out.width) * out.height;
    out.depth.resize(pixels);
    out.normal.resize(3 * pixels);
    out.id.resize(pixels);
    for (std::size_t p = 0; p < pixels; ++p) {
      const std::uint32_t* w = words + PSPLAT_LAYER_WORDS * p;
      std::memcpy(&out.depth[p], &w[0], sizeof(float));
      std::memcpy(&out.normal[3 * p], &w[1], 3 * sizeof(float));
      out.id[p] = w[4];
    }
    return out;
  });
}

}  // namespace psplat

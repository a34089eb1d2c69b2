// The compute backend: the same splat primitive as SplatRenderer (core/splat_math.glsl's set-up
// and footprint coordinate, the same kernels, AA schemes, footprint mappings and draw order),
// drawn by a compute pass instead of the rasterizer. The CPU (core/tile_bins.h, in passes that
// stream through memory on every core) culls and classifies each splat as the raster backend's
// draw order does (core/draw_order.h), computes its float32 set-up and the pixels the raster
// backend would cover, sorts into the same draw order, and bins the splats per bin of the
// device's subgroup size (8 to 64 pixels; 4x2 on lavapipe) in draw order; the tile pass, one workgroup per screen tile and one invocation per
// pixel, walks its bin's list, accumulates in float32 registers (core/composite.glsl) and writes
// each pixel once, rounded to the target's format once. docs/rendering.md ("The compute backend") says why and what it measured.
#pragma once

#include <algorithm>
#include <array>
#include <map>
#include <optional>
#include <vector>

#include <vulkan/vulkan.h>

#include "core/compute_shared.h"
#include "core/draw_order_cache.h"
#include "core/layers.h"
#include "core/tile_bins.h"
#include "engine/context.h"
#include "engine/host_view.h"
#include "engine/layer_depth.h"
#include "engine/resources.h"
#include "engine/splat_renderer.h"
#include <psplat/scene.h>

namespace psplat {

// A bin's shape in pixels (core/tile_bins.h's BinLayout::binWidth x binHeight).
struct BinShape {
  std::uint32_t width = PSPLAT_BIN_WIDTH, height = PSPLAT_BIN_HEIGHT;
  std::uint32_t pixels() const { return width * height; }
  bool operator==(const BinShape&) const = default;
};
// The default bin of a device whose subgroups run `subgroupSize` invocations together
// (Context::subgroupSize): that many pixels, clamped to [8, 64] and rounded down to a power of
// two, in the shape 4x2 (8), 4x4 (16), 8x4 (32) or 8x8 (64).
BinShape binShapeForSubgroup(std::uint32_t subgroupSize);
// The bins `settings` asks for (RenderSettings::binPixels and binWidth; 0: the device's default
// of `subgroupSize`, the bin size's default shape). Throws Error with one sentence naming a
// value the compute backend cannot draw.
BinShape binShapeFor(const RenderSettings& settings, std::uint32_t subgroupSize);

class ComputeSplatRenderer {
 public:
  // The tile (workgroup) side when RenderSettings::tileSize is 0; each side is rounded up to
  // whole bins (docs/rendering.md measures the others).
  static constexpr int kDefaultTileSize = 8;

  // `colorFormat`: the format of the targets record() writes; one of app/headless.h's four
  // (R8G8B8A8_UNORM, R16G16B16A16_UNORM, R16G16B16A16_SFLOAT, R32G32B32A32_SFLOAT).
  ComputeSplatRenderer(Context& ctx, VkFormat colorFormat);
  // The host form (docs/embedding.md, "Either backend"): colorFormat and framesInFlight as for
  // SplatRenderer. The compute backend has no depth test: a depth format is refused with an
  // Error (the raster backend has one). forceStaging changes nothing here: the set-up is
  // host-written every prepared frame, into memory the device reads where it is.
  ComputeSplatRenderer(Context& ctx, const RendererOptions& options);
  ~ComputeSplatRenderer();  // waits for nothing: destroy it once its submissions have completed
  ComputeSplatRenderer(const ComputeSplatRenderer&) = delete;
  ComputeSplatRenderer& operator=(const ComputeSplatRenderer&) = delete;

  // The scene, kept by reference, as SplatRenderer's: the set-up is made from it on the CPU each
  // prepared frame; update() says it was edited (a new revision: the next frame prepares).
  void setScene(const Scene& scene);
  void update(std::size_t first, std::size_t count);
  void updateAll() { update(0, sceneSplats_); }
  const Scene* scene() const { return scene_; }
  // Compile the tile pipelines `settings` can need (spheres, and ellipsoids unless
  // settings.spheres, at settings' tile size), outside any command buffer. A frame whose
  // settings were warmed up never compiles; one that was not compiles at prepare(), never in
  // record().
  void warmUp(const RenderSettings& settings);

  // Frames in flight, as SplatRenderer::beginFrame: the host has waited for the fence of the
  // last submission that used slot `frameIndex`; the next prepare() writes only that slot's
  // buffers. Never told (the headless path), the renderer uses slot 0 and needs each command
  // buffer complete before the next prepare(); once told, it must be told before every prepare().
  void beginFrame(std::uint32_t frameIndex);

  // CPU work for one frame: cull, sort, bin, upload. Call outside any command buffer. A frame
  // the bins cannot name (checkBinLimits) or the device cannot hold (engine/device_memory.h) is
  // refused once counted, before any buffer grows: the slot then holds no prepared frame, and
  // the next prepare() may draw another. When the
  // slot last prepared the same frame (core/draw_order_cache.h's FrameKey: the camera, image,
  // spacing, kernel, every splat and shape, and the settings), nothing is redone and
  // stats.reusedPrepare is set; an edit in place of any of them prepares again. invalidate()
  // makes the next prepare() of every slot start afresh (to time a prepare).
  FrameStats prepare(const RenderSettings& settings);
  // The same for a host's camera (hostCamera, with its refusals). There is no depth test.
  FrameStats prepare(const RenderSettings& settings, const HostView& view);
  // The older forms, as SplatRenderer's: `scene` becomes the set scene when it is another object
  // or its contents changed (sceneContentHash).
  FrameStats prepare(const Scene& scene, const RenderSettings& settings);
  FrameStats prepare(Scene& scene, const RenderSettings& settings, const HostView& view);
  void invalidate();

  // Record the frame outside any render pass: the tile pass, then a copy of the
  // finished pixels into `target`, which must be a 2D colour image of this renderer's format
  // and the scene's image size, created with TRANSFER_DST usage, and in
  // TRANSFER_DST_OPTIMAL layout; it is left in that layout, its copy complete at the
  // COPY stage (the caller's barrier takes it from there). Every pixel is written: no clear is
  // needed, and nothing the image held before survives. Throws Error before prepare(), for a
  // zero extent, or an extent other than the prepared image size.
  void record(VkCommandBuffer cmd, VkImage target, VkExtent2D extent);

  // After the frame's commands have completed (the host waited for its fence; record()'s last
  // barrier makes the tile pass's writes visible to the host): the compute path's counters that
  // only the device knows (FrameStats::skippedEvaluations, with Composite::Under).
  void collectFrameStats(FrameStats& stats) const;
  // After the frame's commands have completed, as collectFrameStats: the layers of a frame
  // prepared with RenderSettings::layers (core/layers.h). Throws Error for a frame prepared
  // without them.
  PixelLayers readLayers() const;
  // After record(), for a frame prepared with layers and a host's view: the expected depth as
  // the host's depth value into `depth` (engine/layer_depth.h).
  void recordLayerDepth(VkCommandBuffer cmd, VkImageView depth, VkFormat depthFormat);

  VkFormat colorFormat() const { return format_; }
  VkExtent2D preparedExtent() const {
    return slots_[frame_].prepared ? slots_[frame_].extent : VkExtent2D{0, 0};
  }
  std::size_t pipelineCount() const { return tilePipelines_.size(); }
  std::uint32_t currentFrame() const { return frame_; }
  std::uint32_t framesInFlight() const { return std::uint32_t(slots_.size()); }

  // The bins' limits: a list entry names one of 2^PSPLAT_LIST_SLOT_BITS records (the splats
  // that cover a pixel), and one frame's lists hold at most 2^32 - 1 entries. Throws Error
  // (Unsupported) naming the counts, `drawn` splats, and what to change.
  static void checkBinLimits(std::uint64_t records, std::uint64_t entries, std::size_t drawn);

 private:
  // One frame slot's buffers, views and descriptor set, and what it last prepared; only the
  // slot's own submissions read them, so replacing one never waits on the device.
  struct FrameSlot {
    // One buffer per binding (PSPLAT_CBINDING_*), grown as needed, in memory for its use
    // (memoryUse: pixels and accumulation device-only, counters read back, the rest host-written).
    // The footprint tables are per slot too: a few kilobytes, and no slot's change of table
    // can touch what another slot's pending submission reads.
    std::array<Buffer, PSPLAT_CBINDING_COUNT> buffers;
    std::array<UniqueBufferView, PSPLAT_CBINDING_COUNT> views;  // for the texel-buffer bindings
    VkDescriptorSet set = VK_NULL_HANDLE;  // freed with the pool
    bool descriptorsDirty = true;
    int lutEntries = 0;
    // The slot's prepared frame.
    bool prepared = false;
    RenderSettings settings;
    bool ellipsoids = false;
    gpu::FrameParams params{};
    VkExtent2D extent{0, 0};
    std::uint32_t tileWidth = 8, tileHeight = 8, passes = 1;
    std::uint32_t listWords = 1;  // of a list entry (BinLayout::listWords): the list view's format
    VkPipeline pipeline = VK_NULL_HANDLE;
    FrameStats stats;
    // The key of the slot's last prepared frame (empty: none), to recognise one that needs no
    // new work.
    FrameKey key;
  };
  using PipelineKey = std::array<std::uint32_t, 11>;
  // The bins and tiles (compute_bins.cpp); throws Error for a tile size or bin it cannot draw.
  BinLayout binLayout(const RenderSettings& settings, VkExtent2D extent) const;
  static MemoryUse memoryUse(std::uint32_t binding);
  // What ensureBuffer leaves a binding holding that holds `held` bytes and is asked for `bytes`.
  static std::size_t grownCapacity(std::size_t held, std::size_t bytes) {
    bytes = std::max<std::size_t>(bytes, 16);  // every binding is written, so none is empty
    return bytes <= held ? held : std::max(bytes, held * 3 / 2);
  }
  static std::size_t pixelBytes(std::uint32_t output);  // a packed pixel of PSPLAT_OUTPUT_*
  // Called when the binner asks for the records' storage, the first of its buffers, with bins_'s
  // counts complete: checkBinLimits, then what the slot's buffers will hold against the device's
  // memory, with the other slots' buffers. Throws Error before anything is allocated.
  void requireFrameMemory(const FrameSlot& slot, const RenderSettings& settings, std::size_t records,
                          std::size_t drawn) const;
  PipelineKey pipelineKey(const RenderSettings& settings, bool ellipsoids) const;
  VkPipeline ensurePipeline(const RenderSettings& settings, bool ellipsoids);
  void ensureBuffer(FrameSlot& slot, std::uint32_t binding, std::size_t bytes, const char* purpose);
  void ensureFootprintTables(FrameSlot& slot, int entries);
  void writeDescriptors(FrameSlot& slot);
  FrameStats prepareFrame(const RenderSettings& settings, const FrameCamera* camera);
  void adopt(const Scene& scene);
  void recordFrame(VkCommandBuffer cmd, VkImage target, VkExtent2D extent);

  Context& ctx_;
  VkFormat format_;
  const Scene* scene_ = nullptr;
  std::size_t sceneSplats_ = 0, sceneShapes_ = 0;
  std::uint64_t revision_ = 0;  // counts setScene and update
  std::optional<std::uint64_t> adoptedHash_;  // the older forms' sceneContentHash at setScene
  std::uint32_t output_;  // PSPLAT_OUTPUT_*
  UniqueDescriptorSetLayout setLayout_;
  UniquePipelineLayout layout_;
  UniqueDescriptorPool pool_;
  UniqueShaderModule tileShader_;
  std::map<PipelineKey, UniquePipeline> tilePipelines_;
  std::vector<FrameSlot> slots_;
  std::uint32_t frame_ = 0;
  // The last prepare()'s host depth, if a host's view: (depthScale, depthOffset, 1 for an
  // orthographic projection, whose depth is affine in d, else 0).
  std::optional<glm::dvec3> hostDepth_;
  std::unique_ptr<LayerDepthPass> depthPass_;  // made at the first recordLayerDepth
  bool frameBegun_ = false;
  bool explicitFrames_ = false;  // the host calls beginFrame

  // CPU scratch of prepare(), kept between frames: the draw order, set-up and bins.
  TileBinner binner_;
  TileBins bins_;
};

}  // namespace psplat

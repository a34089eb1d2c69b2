// The splat renderer a host embeds: it prepares a scene's splats on the CPU (cull, sort by
// eye depth, choose the point or quad path, round to float32 relative to the eye) and records
// their draws into a command buffer, into any colour target of the format it was made for, and
// depth-tested against the host's depth attachment when it was made for one.
//
// The contract with a host (docs/embedding.md): every call throws only psplat::Error (one
// sentence; Vulkan failures name the call and its VkResult, host memory exhaustion says so).
// Frames in flight: with N frame slots, beginFrame(i) says the host has waited for the fence of
// the last submission that used slot i; prepare() then writes only slot i's buffers, and
// nothing of psplat waits on the device (no vkDeviceWaitIdle, no fence) except the destructor.
#pragma once

#include <map>
#include <string>
#include <tuple>
#include <vector>

#include <vulkan/vulkan.h>

#include "engine/context.h"
#include "engine/device_workarounds.h"
#include "engine/host_view.h"
#include "engine/resources.h"
#include "core/draw_order_cache.h"
#include "core/footprint.h"
#include "model/scene.h"
#include "core/splat_shared.h"

namespace psplat {

struct RenderSettings {
  AAMode aa = AAMode::Swan;
  FootprintMode footprint = FootprintMode::Plane;
  KernelType kernel = KernelType::Gaussian;
  Composite composite = Composite::Over;
  int lutEntries = kDefaultLutEntries;  // footprint table entries per kernel
  double filterScale = 1.0;  // see PrimitiveSettings::filterScale
  bool spheres = false;      // see PrimitiveSettings::spheres
  bool showK = false;     // draw the splats at depth k black (the paper's line at k)
  Backend backend = Backend::Raster;  // which renderer draws (render.h's renderScene chooses by it)
  int tileSize = 0;       // compute backend: tile side in pixels; 0: its default (compute_renderer.h)
  int binWidth = 0;       // compute backend: bin width 8, 4 or 2 pixels, its height 8 / width; 0: the default (4)
};

struct FrameStats {
  std::size_t splatsInput = 0;
  std::size_t splatsDrawn = 0;  // after culling
  std::size_t pointPath = 0;    // drawn as point sprites
  std::size_t quadPath = 0;     // drawn as quads (wider than the largest point, or centre off screen)
  bool ellipsoids = false;      // the scene's kernels are ellipsoids
  double k = 0.0;               // Eq. 3, world units
  double focalPx = 0.0;         // D/p
  double prepareMs = 0.0;       // CPU: cull, sort, upload
  // The compute backend's prepare by stage (CPU, ms; zero for the raster backend): cull and
  // sort, each splat's set-up and coverage, binning and writing the upload buffers.
  double orderMs = 0.0, setupMs = 0.0, binMs = 0.0;
  // The compute backend's (engine/compute_renderer.h); zero for the raster backend.
  std::size_t tiles = 0;                 // screen tiles, one workgroup each
  std::size_t tileEntries = 0;           // entries of all tiles' splat lists
  std::uint64_t pixelEvaluations = 0;    // list entries times the tile's pixels: the most the tile pass evaluates
  std::uint64_t skippedEvaluations = 0;  // under: of those, skipped by early termination (after the frame)
  bool reusedPrepare = false;            // the frame (its FrameKey) was the last one's: the order (raster) or everything (compute) kept
  // The driver defects the renderer worked around on this device (engine/device_workarounds.h):
  // the raster renderer on lavapipe lists kLavapipeVectorWidthWorkaround; otherwise empty.
  std::vector<std::string> workarounds;
};

// What a renderer draws into, fixed for its lifetime (its pipelines are made for it).
struct RendererOptions {
  VkFormat colorFormat = VK_FORMAT_UNDEFINED;  // needs COLOR_ATTACHMENT and COLOR_ATTACHMENT_BLEND
  // UNDEFINED: no depth attachment. Otherwise a depth format (D16, X8_D24, D32, or one of those
  // with stencil, which the host binds as the stencil attachment too) that the splats test
  // against with `depthCompare` and never write: LESS_OR_EQUAL for depth that grows away from
  // the eye, GREATER_OR_EQUAL for reverse-Z.
  VkFormat depthFormat = VK_FORMAT_UNDEFINED;
  VkCompareOp depthCompare = VK_COMPARE_OP_LESS_OR_EQUAL;
  std::uint32_t framesInFlight = 2;  // frame slots, 1 to 8 (beginFrame)
  // Upload the splats through a staging buffer (recordUpload) even where device-local memory is
  // host-visible, as on lavapipe, where psplat otherwise writes them in place: a test seam.
  bool forceStaging = false;
};

class SplatRenderer {
 public:
  // `colorFormat` is the format of the targets this renderer will draw into (no depth).
  SplatRenderer(Context& ctx, VkFormat colorFormat);
  // Throws Error when the device cannot blend into the colour format, or the depth format is
  // not a depth format or not a depth attachment on this device.
  SplatRenderer(Context& ctx, const RendererOptions& options);
  ~SplatRenderer();  // waits for the device to be idle: destroy it between frames, not in them
  SplatRenderer(const SplatRenderer&) = delete;
  SplatRenderer& operator=(const SplatRenderer&) = delete;

  // Compile every pipeline `settings` can need (both draw paths; spheres, and ellipsoids unless
  // settings.spheres), outside any command buffer. A frame whose settings were warmed up never
  // compiles; one that was not compiles at prepare(), never while recording.
  void warmUp(const RenderSettings& settings);

  // Frames in flight: the host has waited for the fence of the last submission that used frame
  // slot `frameIndex` (0 <= frameIndex < framesInFlight); the next prepare() writes that slot.
  // A renderer never told (the headless path) uses slot 0 and needs each command buffer
  // complete before the next prepare(); one that was told once must be told before every
  // prepare() (a second prepare() without it is an Error).
  void beginFrame(std::uint32_t frameIndex);

  // CPU work for one frame. Call outside any command buffer; the data stays valid until the
  // next prepare() on the same frame slot, so the command buffer recorded after it must have
  // completed by then (beginFrame says so).
  FrameStats prepare(const Scene& scene, const RenderSettings& settings);
  // The same for a host's camera: scene.camera and scene.image are set from `view` (hostCamera),
  // and the splats' depth is the host projection's depth of their centres. A renderer made
  // with a depth format needs this form (the first throws Error there).
  FrameStats prepare(Scene& scene, const RenderSettings& settings, const HostView& view);
  // prepare() keeps the last draw order (cull, projection, sort) while the frame is unchanged
  // (core/draw_order_cache.h's FrameKey: the camera, image, spacing, kernel, every splat and
  // shape, and the settings; FrameStats::reusedPrepare); the splats are still uploaded every
  // frame. An edit in place of any of them prepares again. invalidate() makes the next
  // prepare() start afresh (to time a prepare).
  void invalidate() { drawOrders_.invalidate(); }

  // Where splats go through a staging buffer (a device whose device-local memory is not
  // host-visible, or forceStaging), record their copy into device-local memory; otherwise
  // nothing. Call after prepare() and outside any rendering (a copy may not be inside one),
  // before the rendering that recordDraws() draws in.
  void recordUpload(VkCommandBuffer cmd);
  bool needsUpload() const { return staging_; }

  // Record the draws of the last prepare() inside dynamic rendering that the caller has begun
  // on a target of this renderer's format (and a depth attachment of its depth format, when it
  // has one), with a viewport of the scene's image size. Vulkan cannot tell psplat whether a
  // rendering pass is open: that is the caller's precondition (record() opens one itself).
  // Throws Error before prepare(), or where an upload was needed and not recorded.
  void recordDraws(VkCommandBuffer cmd);

  // Convenience for hosts that do not manage rendering themselves: record the upload, begin
  // dynamic rendering on `target` (already in COLOR_ATTACHMENT_OPTIMAL), optionally clearing to
  // transparent black, record the draws, end rendering. The first form is for a renderer
  // without depth; the second loads and tests `depth` (in DEPTH_ATTACHMENT_OPTIMAL, or
  // DEPTH_STENCIL_ATTACHMENT_OPTIMAL for a format with stencil).
  void record(VkCommandBuffer cmd, VkImageView target, VkExtent2D extent, bool clear);
  void record(VkCommandBuffer cmd, VkImageView target, VkImageView depth, VkExtent2D extent, bool clear);

  const RendererOptions& options() const { return options_; }
  std::size_t pipelineCount() const { return pipelines_.size(); }
  std::uint32_t currentFrame() const { return frame_; }
  // What this renderer works around on its device (rasterWorkarounds of the device's name),
  // fixed at construction; each prepare()'s FrameStats::workarounds repeats it.
  const std::vector<std::string>& workarounds() const { return workarounds_; }
  // Replaced footprint tables kept until every slot that may read them has begun again.
  std::size_t retiredBuffers() const { return retired_.size(); }

 private:
  struct Run {
    std::uint32_t path, first, count;
  };
  // One frame slot's buffers and descriptor set; only the slot's own submissions read them.
  struct FrameSlot {
    Buffer splats, shapes;                 // read by the vertex stage
    Buffer splatStaging, shapeStaging;     // host-visible copies, where staging_
    std::size_t splatCapacity = 0, shapeCapacity = 0;
    VkDescriptorSet set = VK_NULL_HANDLE;  // freed with the pool
    bool descriptorsDirty = true;
    std::uint64_t epoch = 0;  // beginFrame calls on this slot
    bool pending = false;     // prepared since its last beginFrame: maybe on the device
  };
  // A footprint table replaced while other slots' submissions may still read it.
  struct Retired {
    Buffer buffer;
    std::vector<std::pair<std::uint32_t, std::uint64_t>> waits;  // (slot, epoch) to pass
  };
  using PipelineKey = std::tuple<std::uint32_t, std::uint32_t, std::uint32_t, std::uint32_t, std::uint32_t, std::uint32_t>;
  PipelineKey pipelineKey(const RenderSettings& settings, std::uint32_t path, bool ellipsoids) const;
  VkPipeline ensurePipeline(const RenderSettings& settings, std::uint32_t path, bool ellipsoids);
  void ensureSplatCapacity(FrameSlot& slot, std::size_t count, bool shapes);
  void ensureFootprintTables(int entries);
  void writeDescriptors(FrameSlot& slot);
  FrameStats prepareFrame(const Scene& scene, const RenderSettings& settings, const HostCamera* host);
  void beginSlot(std::uint32_t frameIndex);

  Context& ctx_;
  RendererOptions options_;
  VkFormat format_;
  bool staging_ = false;  // splats in device-local memory the host cannot write
  std::uint32_t laneBits_ = 0;  // splat.vert's kLaneBits: llvmpipeVectorBits of the device's name
  std::vector<std::string> workarounds_;
  // Owned objects go in reverse order of declaration; a constructor that throws half-way
  // destroys those it had made.
  UniqueDescriptorSetLayout setLayout_;
  UniquePipelineLayout layout_;
  UniqueDescriptorPool pool_;
  UniqueShaderModule vert_, frag_;
  std::map<PipelineKey, UniquePipeline> pipelines_;
  Buffer footprint_;
  int lutEntries_ = 0;
  std::vector<Retired> retired_;
  std::vector<FrameSlot> slots_;
  std::uint32_t frame_ = 0;
  bool frameBegun_ = false;
  bool explicitFrames_ = false;  // the host calls beginFrame

  // State of the last prepare().
  bool prepared_ = false, uploaded_ = false;
  std::size_t splatCount_ = 0;
  RenderSettings settings_;
  bool ellipsoids_ = false;
  gpu::FrameParams params_{};
  VkExtent2D extent_{0, 0};
  DrawOrderCache drawOrders_;
  std::vector<Run> runs_;
  std::vector<VkPipeline> runPipelines_;  // one per run, made at prepare()
};

}  // namespace psplat

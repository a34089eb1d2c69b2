// The raster backend: point sprites and quads through the rasterizer. The splats live on the
// device, uploaded once (setScene) and again only where the host says it edited them (update);
// a frame culls and sorts on the CPU (core/draw_order.h) and writes only its draw order, one
// 4-byte scene index a splat, or nothing when the view is unchanged. It records its draws into a
// command buffer, into any colour target of the format it was made for, depth-tested against the
// host's depth attachment when it was made for one.
//
// Internal: hosts reach it through psplat/psplat.h's Renderer. Every call throws only
// psplat::Error (one sentence); the public API turns that into a Status. Frames in flight: with
// N frame slots, beginFrame(i) says the host has waited for the fence of the last submission
// that used slot i; prepare() then writes only slot i's buffers, and what other slots may still
// read (replaced splat buffers and tables) is retired until those slots begin again. Nothing
// waits on the device.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include <vulkan/vulkan.h>

#include <psplat/psplat.h>
#include <psplat/scene.h>

#include "core/draw_order_cache.h"
#include "core/footprint.h"
#include "core/splat_shared.h"
#include "engine/context.h"
#include "engine/device_workarounds.h"
#include "engine/host_view.h"
#include "engine/resources.h"
#include "engine/splat_layers.h"

namespace psplat {

class SplatRenderer {
 public:
  // `colorFormat` is the format of the targets this renderer will draw into (no depth).
  SplatRenderer(Context& ctx, VkFormat colorFormat);
  // Throws Error when the device cannot blend into the colour format, or the depth format is
  // not a depth format or not a depth attachment on this device.
  SplatRenderer(Context& ctx, const RendererOptions& options);
  // Waits for nothing: the caller destroys it once its submissions have completed.
  ~SplatRenderer();
  SplatRenderer(const SplatRenderer&) = delete;
  SplatRenderer& operator=(const SplatRenderer&) = delete;

  // The scene to draw, kept by reference: its splats and shapes are written for the device now
  // (uploaded by the next recordUpload where they are staged), its positions read at each
  // re-sort. update() re-writes a range after edits in place; updateAll() all of it.
  void setScene(const Scene& scene);
  void update(std::size_t first, std::size_t count);
  void updateAll() { update(0, scene_ ? scene_->splats.size() : 0); }
  const Scene* scene() const { return scene_; }
  std::uint64_t sceneRevision() const { return revision_; }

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

  // CPU work for one frame: the set scene with its own camera and image size. Call outside any
  // command buffer; the data stays valid until the next prepare() on the same frame slot, so the
  // command buffer recorded after it must have completed by then (beginFrame says so).
  FrameStats prepare(const RenderSettings& settings);
  // The same with a host's camera (hostCamera of `view`): the splats' depth is the host
  // projection's depth of their centres. A renderer made with a depth format needs this form.
  FrameStats prepare(const RenderSettings& settings, const HostView& view);
  // The older forms, for psplat's own one-shot programs and tests: `scene` becomes the set scene
  // (setScene) when it is another object or its contents changed (sceneContentHash, read every
  // call: the guess the explicit setScene and update spare a host). With `view`, scene.camera
  // and scene.image are set from it.
  FrameStats prepare(const Scene& scene, const RenderSettings& settings);
  FrameStats prepare(Scene& scene, const RenderSettings& settings, const HostView& view);
  // prepare() keeps the last draw order (cull, projection, sort) while the frame is unchanged
  // (core/draw_order_cache.h's FrameKey with the scene's revision: the camera, image, spacing,
  // kernel, the settings, and the count of setScene and update calls; FrameStats::reusedPrepare),
  // and a slot that already holds that order writes nothing. invalidate() makes the next
  // prepare() start afresh (to time a prepare).
  void invalidate() { drawOrders_.invalidate(); }

  // Where splats go through a staging buffer (a device whose device-local memory is not
  // host-visible, or forceStaging), record the copy of what setScene/update wrote into
  // device-local memory; otherwise nothing. Call after prepare() and outside any rendering (a
  // copy may not be inside one), before the rendering that recordDraws() draws in.
  void recordUpload(VkCommandBuffer cmd);
  bool needsUpload() const { return splats_.pending || shapes_.pending || sh_.pending; }
  bool staged() const { return !splats_.device.mapped; }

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
  // Both refuse an extent other than the prepared image size.
  void record(VkCommandBuffer cmd, VkImageView target, VkExtent2D extent, bool clear);
  void record(VkCommandBuffer cmd, VkImageView target, VkImageView depth, VkExtent2D extent, bool clear);

  // A frame prepared with RenderSettings::layers: its layers pass (engine/splat_layers.h),
  // outside any rendering, after the rendering recordDraws drew in (record() records it itself).
  void recordLayers(VkCommandBuffer cmd);
  // After the fence of the submission that recorded it: the layers of that frame.
  PixelLayers readLayers() const;
  // After them, for a frame prepared with layers and a host's view: the expected depth as the
  // host's depth value into `depth` (engine/layer_depth.h).
  void recordLayerDepth(VkCommandBuffer cmd, VkImageView depth, VkFormat depthFormat);

  const RendererOptions& options() const { return options_; }
  VkExtent2D preparedExtent() const { return prepared_ ? extent_ : VkExtent2D{0, 0}; }
  const RenderSettings& preparedSettings() const { return settings_; }
  std::size_t pipelineCount() const { return pipelines_.size(); }
  std::uint32_t currentFrame() const { return frame_; }
  // What this renderer works around on its device (rasterWorkarounds of the device's name),
  // fixed at construction; each prepare()'s FrameStats::workarounds repeats it.
  const std::vector<std::string>& workarounds() const { return workarounds_; }
  // Replaced buffers (footprint tables, splat and shape buffers) kept until every slot that may
  // read them has begun again.
  std::size_t retiredBuffers() const { return retired_.size(); }
  // Bytes the device holds for this renderer, and how many of them are device-local.
  std::uint64_t deviceBytes(bool deviceLocalOnly) const;

 private:
  using Run = DrawRun;
  // One frame slot's draw order and descriptor set; only the slot's own submissions read them.
  struct FrameSlot {
    Buffer order;  // one word a drawn splat (PSPLAT_BINDING_ORDER), host-written
    std::size_t orderCapacity = 0;
    std::uint64_t orderGeneration = 0;  // the DrawOrderCache generation it holds; 0: none
    VkDescriptorSet set = VK_NULL_HANDLE;  // freed with the pool
    bool descriptorsDirty = true;
    std::uint64_t epoch = 0;  // counts beginFrame on this slot
    bool pending = false;     // prepared since its last beginFrame: a submission may read it
  };
  // A buffer replaced while other slots' submissions may still read it.
  struct Retired {
    Buffer buffer;
    std::vector<std::pair<std::uint32_t, std::uint64_t>> waits;  // (slot, epoch) to pass
  };
  using PipelineKey =
      std::tuple<std::uint32_t, std::uint32_t, std::uint32_t, std::uint32_t, std::uint32_t, std::uint32_t, std::uint32_t>;
  // shDegree: splat.vert's kShTerms (0: no view-dependent colour; else 1 + the degree drawn).
  PipelineKey pipelineKey(const RenderSettings& settings, std::uint32_t path, bool ellipsoids, std::uint32_t shDegree) const;
  VkPipeline ensurePipeline(const RenderSettings& settings, std::uint32_t path, bool ellipsoids, std::uint32_t shDegree);
  void retire(Buffer&& buffer);
  bool readersPending() const;  // a slot other than the one being prepared may read the scene's buffers
  void prepareWrite(UploadBuffer& buffer, const char* purpose);  // make a host write safe
  void ensureOrderCapacity(FrameSlot& slot, std::size_t count);
  void ensureFootprintTables(int entries);
  void writeSplats(std::size_t first, std::size_t count);
  // Throws Error (engine/device_memory.h) when a scene of `count` splats (and `shapeCount`
  // shape records, `shFloats` view-dependent colour coefficients) needs more device memory than
  // the device has.
  void requireSceneMemory(std::size_t count, std::size_t shapeCount, std::size_t shFloats) const;
  void adopt(const Scene& scene);
  void writeDescriptors(FrameSlot& slot);
  FrameStats prepareFrame(const RenderSettings& settings, const HostCamera* host);
  void beginSlot(std::uint32_t frameIndex);

  Context& ctx_;
  RendererOptions options_;
  VkFormat format_;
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
  // The scene on the device, shared by every slot: written at setScene and update.
  const Scene* scene_ = nullptr;
  std::size_t sceneSplats_ = 0, sceneShapes_ = 0, sceneSh_ = 0;  // the counts setScene saw
  glm::dvec3 origin_{0.0};                          // core/primitive.h's sceneOrigin, at setScene
  std::uint64_t revision_ = 0;                      // counts setScene and update
  std::optional<std::uint64_t> adoptedHash_;        // the older forms' sceneContentHash at setScene
  UploadBuffer splats_, shapes_, sh_;  // sh_: Scene::sh as it is (one stand-in float without)
  std::vector<Retired> retired_;
  std::vector<FrameSlot> slots_;
  std::uint32_t frame_ = 0;
  bool frameBegun_ = false;
  bool explicitFrames_ = false;  // the host calls beginFrame

  // State of the last prepare().
  bool prepared_ = false;
  std::size_t splatCount_ = 0;
  RenderSettings settings_;
  bool ellipsoids_ = false;
  std::uint32_t shDegree_ = 0;  // splat.vert's kShTerms: 0 without view-dependent colour, else 1 + its degree
  gpu::FrameParams params_{};
  VkExtent2D extent_{0, 0};
  DrawOrderCache drawOrders_;
  std::vector<Run> runs_;
  std::vector<VkPipeline> runPipelines_;  // one per run, made at prepare()
  // The layers pass, made at the first prepare() with RenderSettings::layers; its pipelines, one per run.
  std::unique_ptr<RasterLayers> layers_;
  std::vector<VkPipeline> layerPipelines_;
  // The last prepare()'s host depth, if a host's view: (depthScale, depthOffset, 1 for an
  // orthographic projection, whose depth is affine in d, else 0).
  std::optional<glm::dvec3> hostDepth_;
  std::unique_ptr<LayerDepthPass> depthPass_;
};

}  // namespace psplat

// The compute backend: the same splat primitive as SplatRenderer (core/splat_math.glsl's set-up
// and footprint coordinate, the same kernels, AA schemes, footprint mappings and draw order),
// drawn by a compute pass instead of the rasterizer. The CPU culls and sorts (core/draw_order.h),
// computes each splat's float32 set-up and the pixels the raster backend would cover, and bins
// the splats per row of 8 pixels in draw order (core/tile_bins.h); the tile pass, one workgroup
// per screen tile and one invocation per pixel, walks its bin's list, accumulates in float32
// registers (core/composite.glsl) and writes each pixel once, rounded to the target's format
// once. docs/rendering.md ("The compute backend") says why and what it measured.
#pragma once

#include <array>
#include <map>
#include <vector>

#include <vulkan/vulkan.h>

#include "core/compute_shared.h"
#include "core/tile_bins.h"
#include "engine/context.h"
#include "engine/resources.h"
#include "engine/splat_renderer.h"
#include "scenes/scene.h"

namespace psplat {

class ComputeSplatRenderer {
 public:
  // The tile (workgroup) height when RenderSettings::tileSize is 0; its width is the size rounded
  // up to a multiple of PSPLAT_BIN_WIDTH (docs/rendering.md measures the others).
  static constexpr int kDefaultTileSize = 8;

  // `colorFormat`: the format of the targets record() writes; one of engine/headless.h's four
  // (R8G8B8A8_UNORM, R16G16B16A16_UNORM, R16G16B16A16_SFLOAT, R32G32B32A32_SFLOAT).
  ComputeSplatRenderer(Context& ctx, VkFormat colorFormat);
  ~ComputeSplatRenderer();
  ComputeSplatRenderer(const ComputeSplatRenderer&) = delete;
  ComputeSplatRenderer& operator=(const ComputeSplatRenderer&) = delete;

  // CPU work for one frame: cull, sort, bin, upload. Call outside any command buffer; the
  // previous frame's commands must have completed. When the scene (the same object, the same
  // splat count), its camera and image and the settings equal the last call's, nothing is
  // redone and stats.reusedPrepare is set; a host that edits splats in place calls invalidate().
  FrameStats prepare(const Scene& scene, const RenderSettings& settings);
  void invalidate() { cached_ = false; }

  // Record the frame outside any render pass: the tile pass, then a copy of the
  // finished pixels into `target`, which must be a 2D colour image of this renderer's format
  // and the scene's image size, created with TRANSFER_DST usage, and in
  // TRANSFER_DST_OPTIMAL layout; it is left in that layout, its copy complete at the
  // COPY stage (the caller's barrier takes it from there). Every pixel is written: no clear is
  // needed.
  void record(VkCommandBuffer cmd, VkImage target, VkExtent2D extent);

  // After the frame's commands have completed: the compute path's counters that only the
  // device knows (FrameStats::skippedEvaluations, with --composite under).
  void collectFrameStats(FrameStats& stats) const;

 private:
  VkPipeline tilePipeline();
  void ensureBuffer(Buffer& buffer, std::size_t bytes, const char* purpose);
  void ensureFootprintTables(int entries);

  Context& ctx_;
  VkFormat format_;
  std::uint32_t output_;  // PSPLAT_OUTPUT_*
  UniqueDescriptorSetLayout setLayout_;
  UniquePipelineLayout layout_;
  UniqueDescriptorPool pool_;
  VkDescriptorSet set_ = VK_NULL_HANDLE;  // freed with the pool
  UniqueShaderModule tileShader_;
  std::map<std::array<std::uint32_t, 8>, UniquePipeline> tilePipelines_;
  // One buffer per binding (PSPLAT_CBINDING_*), grown as needed; all host-visible (lavapipe's
  // memory is the host's; a discrete GPU would keep setup, lists and pixels device-local).
  std::array<Buffer, PSPLAT_CBINDING_COUNT> buffers_;
  using UniqueBufferView = DeviceObject<VkBufferView, vkDestroyBufferView>;
  std::array<UniqueBufferView, PSPLAT_CBINDING_COUNT> views_;  // for the texel-buffer bindings
  int lutEntries_ = 0;
  bool descriptorsDirty_ = true;

  // State of the last prepare().
  RenderSettings settings_;
  bool ellipsoids_ = false;
  gpu::FrameParams params_{};
  VkExtent2D extent_{0, 0};
  std::uint32_t tileWidth_ = 8, tileHeight_ = 8, passes_ = 1;
  // The frame's splats' coverage, set-up records and bins.
  std::vector<PixelBox> covered_;
  std::vector<gpu::TileSplat> records_;  // in draw order; the buffer holds them in the bins' order
  std::vector<gpu::TileShape> recordShapes_;
  TileBins bins_;
  FrameStats stats_;
  // What the last prepare() saw, to recognise a frame that needs no new work.
  bool cached_ = false;
  const Scene* scene_ = nullptr;
  std::size_t sceneSplats_ = 0;
  Camera camera_;
  ImageSize image_;
};

}  // namespace psplat

// The splat renderer a host embeds: it prepares a scene's splats on the CPU (cull, sort by
// eye depth, choose the point or quad path, round to float32 relative to the eye) and records
// their draws into a command buffer, into any colour target of the format it was made for.
#pragma once

#include <map>
#include <tuple>
#include <vector>

#include <vulkan/vulkan.h>

#include "engine/context.h"
#include "engine/resources.h"
#include "core/footprint.h"
#include "scenes/scene.h"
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
  // The compute backend's (engine/compute_renderer.h); zero for the raster backend.
  std::size_t tiles = 0;                 // screen tiles, one workgroup each
  std::size_t tileEntries = 0;           // entries of all tiles' splat lists
  std::uint64_t pixelEvaluations = 0;    // list entries times the tile's pixels: the most the tile pass evaluates
  std::uint64_t skippedEvaluations = 0;  // under: of those, skipped by early termination (after the frame)
  bool reusedPrepare = false;            // the view, scene and settings were the last frame's: nothing redone
};

class SplatRenderer {
 public:
  // `colorFormat` is the format of the targets this renderer will draw into.
  SplatRenderer(Context& ctx, VkFormat colorFormat);
  ~SplatRenderer();
  SplatRenderer(const SplatRenderer&) = delete;
  SplatRenderer& operator=(const SplatRenderer&) = delete;

  // CPU work for one frame. Call outside any command buffer; the data stays valid until the
  // next prepare(), so the command buffer recorded after it must have completed by then.
  FrameStats prepare(const Scene& scene, const RenderSettings& settings);

  // Record the draws of the last prepare() inside dynamic rendering that the caller has begun
  // on a target of this renderer's format, with a viewport of the scene's image size.
  void recordDraws(VkCommandBuffer cmd);

  // Convenience for hosts that do not manage rendering themselves: begin dynamic rendering on
  // `target` (already in COLOR_ATTACHMENT_OPTIMAL), optionally clearing to transparent black,
  // record the draws, end rendering.
  void record(VkCommandBuffer cmd, VkImageView target, VkExtent2D extent, bool clear);

 private:
  struct Run {
    std::uint32_t path, first, count;
  };
  VkPipeline pipeline(std::uint32_t path);
  void ensureSplatCapacity(std::size_t count, bool shapes);
  void ensureFootprintTables(int entries);

  Context& ctx_;
  VkFormat format_;
  // Owned objects go in reverse order of declaration; a constructor that throws half-way
  // destroys those it had made.
  UniqueDescriptorSetLayout setLayout_;
  UniquePipelineLayout layout_;
  UniqueDescriptorPool pool_;
  VkDescriptorSet set_ = VK_NULL_HANDLE;  // freed with the pool
  UniqueShaderModule vert_, frag_;
  std::map<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t, std::uint32_t, std::uint32_t, std::uint32_t>,
           UniquePipeline>
      pipelines_;
  Buffer splats_, shapes_, footprint_;
  std::size_t splatCapacity_ = 0, shapeCapacity_ = 0;
  int lutEntries_ = 0;
  bool descriptorsDirty_ = true;

  // State of the last prepare().
  RenderSettings settings_;
  bool ellipsoids_ = false;
  gpu::FrameParams params_{};
  VkExtent2D extent_{0, 0};
  std::vector<Run> runs_;
};

}  // namespace psplat

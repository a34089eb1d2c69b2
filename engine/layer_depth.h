// The expected depth (the layers' Z, core/layers.h) written into a host's depth attachment as
// the host's own depth-buffer value, so that the host can depth-test its transparent geometry
// against the splats: one full-target triangle (shaders/fill.vert, layer_depth.frag) writes
// gl_FragDepth = depthScale + depthOffset / Z at every pixel (engine/host_view.h: the host's
// projection of view-space depth Z), and the far plane's value (1, or 0 for reverse-Z) where no
// splat is drawn. Both backends: each hands over the buffer its layers are in.
#pragma once

#include <cstdint>
#include <map>
#include <vector>

#include <glm/glm.hpp>

#include <vulkan/vulkan.h>

#include "engine/context.h"
#include "engine/resources.h"

namespace psplat {

// Where a frame's layers are on the device, after the commands that wrote them.
struct LayerBuffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  std::uint32_t format = 0;      // 0: the raster backend's (sums, then states from stateWord); 1: the compute backend's
  std::uint32_t stateWord = 0;   // the raster backend's: the first state's word
  VkExtent2D extent{0, 0};
};

class LayerDepthPass {
 public:
  LayerDepthPass(Context& ctx, std::uint32_t slots);
  // Outside any rendering, after the frame's layers were recorded: `depth`, a view of a depth
  // image of `depthFormat` and the layers' extent, in DEPTH_ATTACHMENT_OPTIMAL (or
  // DEPTH_STENCIL_ATTACHMENT_OPTIMAL with stencil, which is kept), before and after.
  // `host`: the host's depthScale, depthOffset and 1 for an orthographic projection (z affine in
  // the depth), else 0.
  void record(VkCommandBuffer cmd, std::uint32_t slot, const LayerBuffer& layers, const glm::dvec3& host,
              VkImageView depth, VkFormat depthFormat);

 private:
  Context& ctx_;
  UniqueDescriptorSetLayout setLayout_;
  UniquePipelineLayout layout_;
  UniqueDescriptorPool pool_;
  UniqueShaderModule vert_, frag_;
  std::map<VkFormat, UniquePipeline> pipelines_;
  std::vector<VkDescriptorSet> sets_;  // one a frame slot, freed with the pool
};

}  // namespace psplat

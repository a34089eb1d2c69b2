// The raster backend's layers (core/layers.h; RenderSettings::layers): a second pass over the
// frame's draw order, recorded after the colour's rendering, made and allocated only when a frame
// asks for layers. Its fragments write no colour: each reads its pixel's layer state from the two
// attachments it writes (RGBA32F: sum depth a T, sum normal a T; RGBA32UI: colour's alpha, the
// best a T, its id), as input attachments in rasterization order
// (VK_EXT_rasterization_order_attachment_access, a render pass of one subpass), and composites
// itself with core/composite.glsl's steps, as the compute backend's tile pass does in registers.
// The id (argmax a T) is no fixed-function blend; this way it is exact. The images are copied to
// a host buffer at the pass's end and read after the frame's fence (read()).
#pragma once

#include <cstdint>
#include <map>
#include <tuple>
#include <vector>

#include <vulkan/vulkan.h>

#include <psplat/psplat.h>
#include <psplat/scene.h>

#include "core/primitive.h"
#include "core/splat_shared.h"
#include "engine/context.h"
#include "engine/layer_depth.h"
#include "engine/resources.h"

namespace psplat {

// A run of the draw order drawn on one path (points or quads).
struct DrawRun {
  std::uint32_t path, first, count;
};

class RasterLayers {
 public:
  // `frameSet` is the colour pass's set-0 layout, bound again here. Throws Error (Unsupported)
  // on a context without the rasterization-order feature.
  RasterLayers(Context& ctx, VkDescriptorSetLayout frameSet, std::uint32_t slots);

  // CPU work for a frame on `slot`: every scene splat's depth and facing normal for `view`, and
  // the slot's images, framebuffer and read-back buffer at `extent`.
  void prepare(std::uint32_t slot, const Scene& scene, const View& view, VkExtent2D extent);
  // The pipeline for a run, compiled outside any command buffer; same constants as the colour
  // pass's (spec, 7 words: kernel, aa, footprint, path, shape, lane bits, SH terms) and the composite.
  VkPipeline pipeline(const std::uint32_t (&spec)[7], Composite composite);
  // Outside any rendering: clear, draw the runs, copy to the host buffer.
  void record(VkCommandBuffer cmd, std::uint32_t slot, VkDescriptorSet frameSet, const gpu::FrameParams& params,
              const std::vector<DrawRun>& runs, const std::vector<VkPipeline>& pipelines);
  // After the fence of the submission that recorded the slot's pass.
  PixelLayers read(std::uint32_t slot) const;
  // Where the slot's layers are once its pass's copy is done (engine/layer_depth.h).
  LayerBuffer buffer(std::uint32_t slot) const;
  std::uint64_t deviceBytes() const;

 private:
  struct Slot {
    VkExtent2D extent{0, 0};
    Image sums, state;
    UniqueFramebuffer framebuffer;
    Buffer splats, readback;
    std::size_t splatCapacity = 0;
    VkDescriptorSet set = VK_NULL_HANDLE;  // freed with the pool
    bool recorded = false;
  };
  void writeSet(Slot& slot);
  void requireMemory(std::size_t count, VkExtent2D extent) const;

  Context& ctx_;
  UniqueDescriptorSetLayout setLayout_;
  UniquePipelineLayout layout_;
  UniqueDescriptorPool pool_;
  UniqueRenderPass renderPass_;
  UniqueShaderModule vert_, frag_;
  std::map<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t, std::uint32_t, std::uint32_t, std::uint32_t,
                      std::uint32_t, std::uint32_t>,
           UniquePipeline>
      pipelines_;
  std::vector<Slot> slots_;
};

}  // namespace psplat

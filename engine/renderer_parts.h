// What the raster and compute renderers (splat_renderer.cpp, compute_renderer.cpp) build the
// same way: their error boundary and their descriptor objects. Internal: not installed.
#pragma once

#include <array>
#include <cstdint>
#include <exception>
#include <new>
#include <string>
#include <utility>
#include <vector>

#include <vulkan/vulkan.h>

#include "model/error.h"

#include "core/draw_order_cache.h"
#include "engine/context.h"
#include "engine/resources.h"
#include "engine/splat_renderer.h"

namespace psplat {

// Nothing but psplat::Error leaves a renderer: host memory exhaustion and any other standard
// exception become an Error naming the renderer and the call.
template <class F>
auto guardedCall(const char* renderer, const char* call, F&& body) -> decltype(body()) {
  try {
    return body();
  } catch (const Error&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw Error(std::string("psplat ran out of host memory in ") + renderer + "::" + call, Error::Kind::HostMemory);
  } catch (const std::exception& e) {
    throw Error(std::string(renderer) + "::" + call + " failed: " + e.what());
  }
}

// The key both renderers cache a frame under: `scene` drawn with `settings` on `ctx`'s device
// (core/draw_order_cache.h). primitiveSettings and settingsWords are its parts: the settings the
// primitive takes, and the rest of RenderSettings as FrameKey's `extra` words.
PrimitiveSettings primitiveSettings(const RenderSettings& settings);
// The settings a frame of `camera` draws with: under an orthographic camera the ray and exact
// mappings are the plane mapping (parallel rays), and the compute backend lays its shape texels
// out for the plane mapping's conic.
RenderSettings drawnSettings(const RenderSettings& settings, const Camera& camera);
std::array<std::uint64_t, 4> settingsWords(const RenderSettings& settings);
FrameKey frameKey(const Scene& scene, const RenderSettings& settings, const Context& ctx, std::uint64_t revision,
                  const FrameCamera* camera);

// A hash of a scene's splats and shapes (their bytes and counts): the older prepare(scene, ...)
// forms, which take a scene without setScene and update, see edits in place by it.
std::uint64_t sceneContentHash(const Scene& scene);

// The options of a renderer that draws into `colorFormat` alone.
RendererOptions colourOnly(VkFormat colorFormat);

// One descriptor set layout of `bindings`, a pipeline layout of it and `push`, and a pool with
// one set per frame slot: a slot's set changes only when that slot's last submission has
// completed.
struct FrameDescriptors {
  UniqueDescriptorSetLayout setLayout;
  UniquePipelineLayout layout;
  UniqueDescriptorPool pool;
  std::vector<VkDescriptorSet> sets;  // one per frame slot, freed with the pool
};
FrameDescriptors createFrameDescriptors(const Context& ctx, const std::vector<VkDescriptorSetLayoutBinding>& bindings,
                                        const VkPushConstantRange& push, std::uint32_t frames);

// Hand `d`'s objects to a renderer's members, and each of its frame slots (one per set) its set.
template <class Slot>
void adoptFrameDescriptors(FrameDescriptors&& d, UniqueDescriptorSetLayout& setLayout, UniquePipelineLayout& layout,
                           UniqueDescriptorPool& pool, std::vector<Slot>& slots) {
  setLayout = std::move(d.setLayout);
  layout = std::move(d.layout);
  pool = std::move(d.pool);
  slots.resize(d.sets.size());
  for (std::size_t i = 0; i < d.sets.size(); ++i) slots[i].set = d.sets[i];
}

// beginFrame's refusal of a frame index that is not below the number of frames in flight.
void checkFrameIndex(std::uint32_t frameIndex, std::size_t framesInFlight);

}  // namespace psplat

// Headless rendering: an offscreen colour target of one of four formats, a command buffer and
// a fence, and read-back through a buffer (engine/readback.h).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "engine/context.h"
#include "engine/readback.h"
#include "engine/resources.h"
#include "engine/splat_renderer.h"

namespace psplat {
class ComputeSplatRenderer;
}

namespace psplat {

enum class TargetFormat { Rgba8, Rgba16, Rgba16f, Rgba32f };
const char* toString(TargetFormat);
TargetFormat parseTargetFormat(const std::string& name, const std::string& what);
VkFormat vkFormat(TargetFormat);
std::size_t bytesPerPixel(TargetFormat);

struct ImageData {
  std::uint32_t width = 0, height = 0;
  TargetFormat format = TargetFormat::Rgba32f;
  std::vector<float> rgba;         // linear, premultiplied RGBA as floats; row 0 is the top
  std::vector<std::uint8_t> raw;   // the target's bytes as read back, rows tightly packed
};

struct HeadlessTimings {
  double gpuMs = 0.0;       // submit to fence: the draws
  double readbackMs = 0.0;  // copy, map and convert
};

// A target's bytes (rows tightly packed, row 0 the top) as ImageData: `raw` a copy of them,
// `rgba` each channel as a float (unorm scaled to [0, 1], half widened). readback() and the
// viewer's screenshots use it.
ImageData toImageData(const std::uint8_t* raw, VkExtent2D extent, TargetFormat format);

class HeadlessTarget {
 public:
  HeadlessTarget(Context& ctx, TargetFormat format, VkExtent2D extent);
  ~HeadlessTarget();
  HeadlessTarget(const HeadlessTarget&) = delete;
  HeadlessTarget& operator=(const HeadlessTarget&) = delete;

  // Clear, record the renderer's prepared draws, submit, wait.
  HeadlessTimings draw(SplatRenderer& renderer);
  // The same for the compute backend: its passes and copy into this target (no clear needed).
  HeadlessTimings draw(ComputeSplatRenderer& renderer);
  // Either backend through the public API: Renderer::record into this target, cleared.
  HeadlessTimings draw(Renderer& renderer);
  // Submit a command buffer recorded by `record` inside rendering on this target (baselines).
  template <class F>
  double drawCustom(F&& record);
  ImageData readback(HeadlessTimings* timings = nullptr);

  TargetFormat format() const { return format_; }
  VkExtent2D extent() const { return image_.extent; }

 private:
  // `recordBefore` (optional) records outside the rendering, before it begins (uploads);
  // `recordAfter` (optional) after it ends (the raster backend's layers pass).
  // Milliseconds from the submit to the fence.
  double submit(const std::function<void(VkCommandBuffer)>& recordInside,
                const std::function<void(VkCommandBuffer)>& recordBefore = {},
                const std::function<void(VkCommandBuffer)>& recordAfter = {});
  Context& ctx_;
  TargetFormat format_;
  // Owned objects go in reverse order of declaration; a constructor that throws half-way
  // destroys those it had made.
  Image image_;
  ImageReadback readback_;
  UniqueCommandPool pool_;
  VkCommandBuffer cmd_ = VK_NULL_HANDLE;  // freed with the pool
  UniqueFence fence_;
};

template <class F>
double HeadlessTarget::drawCustom(F&& record) {
  return submit(std::function<void(VkCommandBuffer)>(record));
}

}  // namespace psplat

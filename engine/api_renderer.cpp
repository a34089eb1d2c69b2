// The public API's Renderer (psplat/psplat.h): one interface over the raster and compute
// backends (engine/splat_renderer.h, engine/compute_renderer.h), every call guarded into a
// Status.
#include <psplat/psplat.h>

#include "engine/api_access.h"
#include "engine/resources.h"
#include "model/error.h"

namespace psplat {

Renderer::Renderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;
Renderer::~Renderer() = default;

Result<Renderer> Renderer::create(Engine& engine, const RendererOptions& options) {
  return guardResult<Renderer>([&] {
    if (!engine.impl()) throw Error("Renderer::create was given an Engine that was moved from");
    auto impl = std::make_unique<Impl>();
    impl->ctx = engine.impl()->ctx;
    impl->options = options;
    switch (options.backend) {
      case Backend::Raster: impl->raster = std::make_unique<SplatRenderer>(*impl->ctx, options); break;
      case Backend::Compute: impl->compute = std::make_unique<ComputeSplatRenderer>(*impl->ctx, options); break;
      default:
        throw Error("RendererOptions::backend is " + std::to_string(int(options.backend)) +
                    "; it must be Backend::Raster or Backend::Compute");
    }
    return ApiAccess::renderer(std::move(impl));
  });
}

namespace {
// The body of a call on a renderer that was not moved from.
template <class F>
Status onRenderer(Renderer::Impl* impl, const char* call, F&& body) {
  return guardStatus([&] {
    if (!impl) throw Error(std::string("Renderer::") + call + " was called on a Renderer that was moved from");
    body(*impl);
  });
}
}  // namespace

Status Renderer::setScene(const Scene& scene) {
  return onRenderer(impl_.get(), "setScene", [&](Impl& r) { r.raster ? r.raster->setScene(scene) : r.compute->setScene(scene); });
}

Status Renderer::update(std::size_t first, std::size_t count) {
  return onRenderer(impl_.get(), "update",
                    [&](Impl& r) { r.raster ? r.raster->update(first, count) : r.compute->update(first, count); });
}

Status Renderer::updateAll() {
  return onRenderer(impl_.get(), "updateAll", [&](Impl& r) { r.raster ? r.raster->updateAll() : r.compute->updateAll(); });
}

Status Renderer::warmUp(const RenderSettings& settings) {
  return onRenderer(impl_.get(), "warmUp",
                    [&](Impl& r) { r.raster ? r.raster->warmUp(settings) : r.compute->warmUp(settings); });
}

Status Renderer::beginFrame(std::uint32_t frameIndex) {
  return onRenderer(impl_.get(), "beginFrame",
                    [&](Impl& r) { r.raster ? r.raster->beginFrame(frameIndex) : r.compute->beginFrame(frameIndex); });
}

Result<FrameStats> Renderer::prepare(const HostView& view, const RenderSettings& settings) {
  FrameStats stats;
  Status status = onRenderer(impl_.get(), "prepare", [&](Impl& r) {
    stats = r.raster ? r.raster->prepare(settings, view) : r.compute->prepare(settings, view);
  });
  if (!status) return status;
  return stats;
}

Result<FrameStats> Renderer::prepare(const RenderSettings& settings) {
  FrameStats stats;
  Status status = onRenderer(impl_.get(), "prepare",
                             [&](Impl& r) { stats = r.raster ? r.raster->prepare(settings) : r.compute->prepare(settings); });
  if (!status) return status;
  return stats;
}

Status Renderer::record(VkCommandBuffer cmd, const FrameTarget& target) {
  return onRenderer(impl_.get(), "record", [&](Impl& r) {
    if (cmd == VK_NULL_HANDLE) throw Error("Renderer::record was given a null command buffer");
    const VkExtent2D prepared = r.raster ? r.raster->preparedExtent() : r.compute->preparedExtent();
    if (prepared.width == 0)
      throw Error("Renderer::record was called with no prepared frame; call prepare() (after beginFrame, when "
                  "frames are in flight) first");
    if (target.extent.width != prepared.width || target.extent.height != prepared.height)
      throw Error("Renderer::record was given a " + std::to_string(target.extent.width) + "x" +
                  std::to_string(target.extent.height) + " target, but the frame was prepared for " +
                  std::to_string(prepared.width) + "x" + std::to_string(prepared.height) +
                  " (prepare with the target's size: the scene's image, or the host view's extent)");
    if (r.raster) {
      if (target.view == VK_NULL_HANDLE) throw Error("FrameTarget::view is null; the raster backend renders into it");
      if (r.options.depthFormat != VK_FORMAT_UNDEFINED)
        r.raster->record(cmd, target.view, target.depth, target.extent, target.clear);
      else
        r.raster->record(cmd, target.view, target.extent, target.clear);
      return;
    }
    if (target.image == VK_NULL_HANDLE) throw Error("FrameTarget::image is null; the compute backend copies into it");
    if (!target.clear)
      throw Error("FrameTarget::clear is false, but the compute backend writes every pixel of its target; draw over "
                  "the host's image with the raster backend",
                  Error::Kind::Unsupported);
    // COLOR_ATTACHMENT_OPTIMAL in and out, as the raster backend leaves it; every pixel is
    // written, so the old contents are discarded (UNDEFINED) after the host's last writes.
    const Context& ctx = *r.ctx;
    imageBarrier(ctx, cmd, target.image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                 VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                 VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
    r.compute->record(cmd, target.image, target.extent);
    imageBarrier(ctx, cmd, target.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                 VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                 VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                 VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
  });
}

Status Renderer::recordUpload(VkCommandBuffer cmd) {
  return onRenderer(impl_.get(), "recordUpload", [&](Impl& r) {
    if (r.raster) r.raster->recordUpload(cmd);  // the compute backend's memory needs no copy
  });
}

Status Renderer::recordDraws(VkCommandBuffer cmd) {
  return onRenderer(impl_.get(), "recordDraws", [&](Impl& r) {
    if (!r.raster)
      throw Error("the compute backend draws no primitives inside the host's rendering; record(cmd, target) runs "
                  "its tile pass and copy outside it",
                  Error::Kind::Unsupported);
    r.raster->recordDraws(cmd);
  });
}

Status Renderer::recordLayers(VkCommandBuffer cmd) {
  return onRenderer(impl_.get(), "recordLayers", [&](Impl& r) {
    if (!r.raster)
      throw Error("the compute backend draws its layers in its tile pass; record(cmd, target) records them",
                  Error::Kind::Unsupported);
    r.raster->recordLayers(cmd);
  });
}

Status Renderer::recordLayerDepth(VkCommandBuffer cmd, VkImageView depth, VkFormat depthFormat) {
  return onRenderer(impl_.get(), "recordLayerDepth", [&](Impl& r) {
    if (r.raster) r.raster->recordLayerDepth(cmd, depth, depthFormat);
    else r.compute->recordLayerDepth(cmd, depth, depthFormat);
  });
}

Status Renderer::collectFrameStats(FrameStats& stats) const {
  return onRenderer(impl_.get(), "collectFrameStats", [&](Impl& r) {
    if (r.compute) r.compute->collectFrameStats(stats);
  });
}

Result<PixelLayers> Renderer::readLayers() const {
  return guardResult<PixelLayers>([&] {
    if (!impl_) throw Error("Renderer::readLayers was called on a Renderer that was moved from");
    return impl_->compute ? impl_->compute->readLayers() : impl_->raster->readLayers();
  });
}

const RendererOptions& Renderer::options() const {
  static const RendererOptions none;
  return impl_ ? impl_->options : none;
}

}  // namespace psplat

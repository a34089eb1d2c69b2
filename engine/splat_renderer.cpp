#include "engine/splat_renderer.h"
#include "engine/renderer_parts.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <new>

#include "engine/vk_check.h"
#include "core/draw_order.h"
#include "core/footprint.h"
#include "core/primitive.h"
#include "splat_frag_spv.h"
#include "splat_vert_spv.h"
#include "model/error.h"

namespace psplat {
namespace {

template <class F>
auto guarded(const char* call, F&& body) -> decltype(body()) {
  return guardedCall("SplatRenderer", call, std::forward<F>(body));
}

void checkOptions(const Context& ctx, const RendererOptions& options) {
  VkFormatProperties colour;
  ctx.vk().GetPhysicalDeviceFormatProperties(ctx.physicalDevice(), options.colorFormat, &colour);
  const VkFormatFeatureFlags blend = VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT | VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BLEND_BIT;
  if (options.colorFormat == VK_FORMAT_UNDEFINED || (colour.optimalTilingFeatures & blend) != blend)
    throw Error("device \"" + ctx.deviceName() + "\" cannot blend into " + formatName(options.colorFormat) +
                " as a colour attachment; psplat needs a format with COLOR_ATTACHMENT and COLOR_ATTACHMENT_BLEND");
  if (options.depthFormat != VK_FORMAT_UNDEFINED) {
    if (!isDepthFormat(options.depthFormat))
      throw Error("the depth format " + formatName(options.depthFormat) +
                  " is not a depth format; use D16_UNORM, X8_D24_UNORM_PACK32, D32_SFLOAT or one with stencil");
    VkFormatProperties depth;
    ctx.vk().GetPhysicalDeviceFormatProperties(ctx.physicalDevice(), options.depthFormat, &depth);
    if (!(depth.optimalTilingFeatures & VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT))
      throw Error("device \"" + ctx.deviceName() + "\" cannot use " + formatName(options.depthFormat) +
                  " as a depth attachment");
  }
  if (options.depthCompare < VK_COMPARE_OP_NEVER || options.depthCompare > VK_COMPARE_OP_ALWAYS)
    throw Error("the depth compare op " + std::to_string(int(options.depthCompare)) + " is not a VkCompareOp");
  if (options.framesInFlight < 1 || options.framesInFlight > 8)
    throw Error("framesInFlight is " + std::to_string(options.framesInFlight) + "; it must lie between 1 and 8");
}

}  // namespace

SplatRenderer::SplatRenderer(Context& ctx, VkFormat colorFormat) : SplatRenderer(ctx, colourOnly(colorFormat)) {}

SplatRenderer::SplatRenderer(Context& ctx, const RendererOptions& options)
    : ctx_(ctx), options_(options), format_(options.colorFormat) {
  guarded("SplatRenderer", [&] {
    checkOptions(ctx_, options_);
    laneBits_ = llvmpipeVectorBits(ctx_.deviceName());
    workarounds_ = rasterWorkarounds(ctx_.deviceName());

    vert_ = createShaderModule(ctx_, psplat_splat_vert_spv, sizeof(psplat_splat_vert_spv));
    frag_ = createShaderModule(ctx_, psplat_splat_frag_spv, sizeof(psplat_splat_frag_spv));

    const std::vector<VkDescriptorSetLayoutBinding> bindings = {
        {PSPLAT_BINDING_SPLATS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT, nullptr},
        {PSPLAT_BINDING_FOOTPRINT, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
        {PSPLAT_BINDING_SHAPES, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT, nullptr},
        {PSPLAT_BINDING_ORDER, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT, nullptr},
        {PSPLAT_BINDING_SH, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT, nullptr}};
    const VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(gpu::FrameParams)};
    adoptFrameDescriptors(createFrameDescriptors(ctx_, bindings, push, options_.framesInFlight), setLayout_, layout_, pool_,
                          slots_);
  });
}

SplatRenderer::~SplatRenderer() = default;

void SplatRenderer::beginFrame(std::uint32_t frameIndex) {
  guarded("beginFrame", [&] {
    checkFrameIndex(frameIndex, slots_.size());
    explicitFrames_ = true;
    beginSlot(frameIndex);
  });
}

void SplatRenderer::beginSlot(std::uint32_t frameIndex) {
  {
    FrameSlot& slot = slots_[frameIndex];
    slot.epoch++;
    slot.pending = false;
    // Free the footprint tables that no submission can read any more.
    std::erase_if(retired_, [&](const Retired& r) {
      return std::all_of(r.waits.begin(), r.waits.end(),
                         [&](const auto& wait) { return slots_[wait.first].epoch > wait.second; });
    });
    frame_ = frameIndex;
    frameBegun_ = true;
    prepared_ = false;
  }
}

void SplatRenderer::ensureOrderCapacity(FrameSlot& slot, std::size_t count) {
  count = std::max<std::size_t>(count, 1);
  if (count <= slot.orderCapacity) return;
  // Only this slot's submissions read its order, and the last of them has completed
  // (beginFrame): the old buffer goes at once. It goes before its successor is made, and the
  // capacity with it, so a failed creation leaves a renderer that allocates again.
  slot.descriptorsDirty = true;
  const std::size_t capacity = std::max(count, slot.orderCapacity * 3 / 2);
  slot.order = Buffer{};
  slot.orderCapacity = 0;
  slot.orderGeneration = 0;
  slot.order = createBuffer(ctx_, capacity * sizeof(std::uint32_t), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                            MemoryUse::HostWrite, "draw order buffer");
  slot.orderCapacity = capacity;
}

void SplatRenderer::ensureFootprintTables(int entries) {
  if (entries == lutEntries_) return;
  // Every slot's set reads the table: the old one waits for the slots that may still be on the
  // device, and each slot's set is rewritten at its next prepare().
  retire(std::move(footprint_));
  for (FrameSlot& slot : slots_) slot.descriptorsDirty = true;
  footprint_ = Buffer{};
  lutEntries_ = 0;
  footprint_ = createBuffer(ctx_, sizeof(float) * entries * PSPLAT_KERNEL_COUNT, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                            MemoryUse::HostWrite, "footprint tables");
  float* out = static_cast<float*>(footprint_.mapped);
  for (KernelType type : {KernelType::Gaussian, KernelType::Cubic}) {
    const std::vector<double> table = footprintTable(type, entries);
    for (int i = 0; i < entries; ++i) out[std::size_t(type) * entries + i] = float(table[i]);
  }
  footprint_.flush();
  lutEntries_ = entries;
}

void SplatRenderer::writeDescriptors(FrameSlot& slot) {
  if (!slot.descriptorsDirty) return;
  // Every binding is written, always (lavapipe 22.3 crashes on an unwritten one).
  const VkDescriptorBufferInfo infos[5] = {{splats_.device.buffer.get(), 0, VK_WHOLE_SIZE},
                                           {footprint_.buffer.get(), 0, VK_WHOLE_SIZE},
                                           {shapes_.device.buffer.get(), 0, VK_WHOLE_SIZE},
                                           {slot.order.buffer.get(), 0, VK_WHOLE_SIZE},
                                           {sh_.device.buffer.get(), 0, VK_WHOLE_SIZE}};
  const std::uint32_t bindings[5] = {PSPLAT_BINDING_SPLATS, PSPLAT_BINDING_FOOTPRINT, PSPLAT_BINDING_SHAPES,
                                     PSPLAT_BINDING_ORDER, PSPLAT_BINDING_SH};
  VkWriteDescriptorSet writes[5] = {};
  for (int i = 0; i < 5; ++i) {
    writes[i].sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
    writes[i].dstSet = slot.set;
    writes[i].dstBinding = bindings[i];
    writes[i].descriptorCount = 1;
    writes[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    writes[i].pBufferInfo = &infos[i];
  }
  ctx_.vk().UpdateDescriptorSets(ctx_.device(), 5, writes, 0, nullptr);
  slot.descriptorsDirty = false;
}

FrameStats SplatRenderer::prepare(const RenderSettings& settings) {
  return guarded("prepare", [&] { return prepareFrame(settings, nullptr); });
}

FrameStats SplatRenderer::prepare(const RenderSettings& settings, const HostView& view) {
  return guarded("prepare", [&] {
    if (!scene_) throw Error("SplatRenderer::prepare was called with no scene; call setScene(scene) first");
    const HostCamera host = hostCamera(view);
    return prepareFrame(settings, &host);
  });
}

FrameStats SplatRenderer::prepare(const Scene& scene, const RenderSettings& settings) {
  return guarded("prepare", [&] {
    adopt(scene);
    return prepareFrame(settings, nullptr);
  });
}

FrameStats SplatRenderer::prepare(Scene& scene, const RenderSettings& settings, const HostView& view) {
  return guarded("prepare", [&] {
    const HostCamera host = hostCamera(view);
    scene.camera = host.camera;
    scene.image = host.image;
    adopt(scene);
    return prepareFrame(settings, &host);
  });
}

FrameStats SplatRenderer::prepareFrame(const RenderSettings& settings, const HostCamera* host) {
  const auto start = std::chrono::steady_clock::now();
  if (!scene_) throw Error("SplatRenderer::prepare was called with no scene; call setScene(scene) first");
  // A renderer never told its frame slot (the headless path) reuses its slot, whose last
  // command buffer the caller has waited for. One that was told must be told every frame.
  if (!frameBegun_ && explicitFrames_)
    throw Error("prepare() was called again on frame slot " + std::to_string(frame_) +
                " without beginFrame; call beginFrame(i) before each frame's prepare()");
  if (!frameBegun_) beginSlot(frame_);
  prepared_ = false;
  if (!host && options_.depthFormat != VK_FORMAT_UNDEFINED)
    throw Error("this renderer tests the host's depth, which needs the host's projection; call "
                "prepare(settings, hostView)");
  if (settings.lutEntries < 2) throw Error("the footprint table needs at least 2 entries");
  // The host's camera instead of the scene's own (the set scene is the host's, and const).
  const Scene& scene = *scene_;
  FrameCamera hostFrame;
  if (host) hostFrame = {host->camera, host->image};
  const FrameCamera* camera = host ? &hostFrame : nullptr;
  const ImageSize& image = host ? host->image : scene.image;
  if (image.width == 0 || image.height == 0)
    throw Error("the image size is " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                "; both sides must be at least one pixel");
  settings_ = settings;
  hostDepth_ = host ? std::optional<glm::dvec3>(glm::dvec3(host->depthScale, host->depthOffset,
                                                         host->camera.projection == Projection::Orthographic))
                   : std::nullopt;
  // An unchanged frame (FrameKey: camera, image, settings and the scene's revision) keeps its
  // order: no cull, projection or sort.
  const std::array<std::uint64_t, 4> words = settingsWords(settings);
  const DrawOrder& order = drawOrders_.get(scene, primitiveSettings(settings), settings.composite, settings.showK,
                                           ctx_.maxPointSize(), words, revision_, camera);
  const View& view = order.frame.view;
  ellipsoids_ = order.frame.ellipsoids;
  shDegree_ = order.frame.viewColour ? order.frame.shDegree + 1 : 0;  // splat.vert's kShTerms

  FrameSlot& slot = slots_[frame_];
  slot.pending = true;  // from here on the host may submit what it records
  ensureOrderCapacity(slot, order.entries.size());
  ensureFootprintTables(settings.lutEntries);
  writeDescriptors(slot);
  FrameStats stats;
  stats.reusedPrepare = drawOrders_.lastWasHit();
  stats.workarounds = workarounds_;
  // The draw order: written only where this slot does not hold it yet.
  const bool write = slot.orderGeneration != drawOrders_.generation();
  auto* out = static_cast<std::uint32_t*>(slot.order.mapped);
  runs_.clear();
  for (std::size_t n = 0; n < order.entries.size(); ++n) {
    const DrawOrderEntry& entry = order.entries[n];
    if (write) out[n] = std::uint32_t(entry.index) | (entry.atK ? PSPLAT_ORDER_AT_K : 0u);
    const std::uint32_t path = entry.path == DrawPath::Point ? PSPLAT_PATH_POINT : PSPLAT_PATH_QUAD;
    (path == PSPLAT_PATH_POINT ? stats.pointPath : stats.quadPath)++;
    if (!runs_.empty() && runs_.back().path == path)
      runs_.back().count++;
    else
      runs_.push_back({path, std::uint32_t(n), 1});
  }
  if (write) {
    slot.order.flush(0, order.entries.size() * sizeof(std::uint32_t));
    slot.orderGeneration = drawOrders_.generation();
    stats.bytesUploaded = order.entries.size() * sizeof(std::uint32_t);
  }
  // Every pipeline the draws need exists before recording starts.
  runPipelines_.clear();
  for (const Run& run : runs_) runPipelines_.push_back(ensurePipeline(settings_, run.path, ellipsoids_, shDegree_));
  layerPipelines_.clear();
  if (settings.layers) {  // the layers pass: made, sized and written only for frames that ask
    if (!layers_) layers_ = std::make_unique<RasterLayers>(ctx_, setLayout_.get(), std::uint32_t(slots_.size()));
    layers_->prepare(frame_, scene, view, {image.width, image.height});
    for (const Run& run : runs_) {
      const std::uint32_t spec[7] = {std::uint32_t(settings.kernel), std::uint32_t(settings.aa),
                                     std::uint32_t(settings.footprint), run.path,
                                     ellipsoids_ ? std::uint32_t(PSPLAT_SHAPE_ELLIPSOID) : PSPLAT_SHAPE_SPHERE,
                                     laneBits_, shDegree_};
      layerPipelines_.push_back(layers_->pipeline(spec, settings.composite));
    }
  }

  params_ = frameParams(order.frame, settings.lutEntries);
  params_.eye = glm::vec4(eyeOffset(view, origin_), settings.composite != Composite::Xray ? 0.0f : 1.0f);
  if (host) {
    // The vertex stage's z = filterParams.y + filterParams.z / d (orthographic: * d): the host's depth of the centre.
    params_.filterParams.y = float(host->depthScale);
    params_.filterParams.z = float(host->depthOffset);
  }
  extent_ = {image.width, image.height};
  splatCount_ = order.entries.size();
  prepared_ = true;
  frameBegun_ = false;  // a failed prepare() may be retried on the same slot

  stats.splatsInput = scene.splats.size();
  stats.splatsDrawn = order.entries.size();
  stats.ellipsoids = ellipsoids_;
  stats.k = order.frame.k;
  stats.focalPx = view.focalPx;
  stats.prepareMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return stats;
}

SplatRenderer::PipelineKey SplatRenderer::pipelineKey(const RenderSettings& settings, std::uint32_t path,
                                                      bool ellipsoids, std::uint32_t shDegree) const {
  const std::uint32_t shape = ellipsoids ? PSPLAT_SHAPE_ELLIPSOID : PSPLAT_SHAPE_SPHERE;
  return std::make_tuple(std::uint32_t(settings.kernel), std::uint32_t(settings.aa), std::uint32_t(settings.footprint),
                         std::uint32_t(settings.composite), path, shape, shDegree);
}

VkPipeline SplatRenderer::ensurePipeline(const RenderSettings& settings, std::uint32_t path, bool ellipsoids,
                                         std::uint32_t shDegree) {
  const auto key = pipelineKey(settings, path, ellipsoids, shDegree);
  if (auto it = pipelines_.find(key); it != pipelines_.end()) return it->second.get();

  const std::uint32_t shape = ellipsoids ? PSPLAT_SHAPE_ELLIPSOID : PSPLAT_SHAPE_SPHERE;
  // kLaneBits (splat.vert) makes each llvmpipe vector width's vertex shader a shader cache entry
  // of its own (engine/device_workarounds.h); splat.frag does not declare it.
  const std::uint32_t spec[7] = {std::uint32_t(settings.kernel), std::uint32_t(settings.aa),
                                 std::uint32_t(settings.footprint), path, shape, laneBits_, shDegree};
  const VkSpecializationMapEntry entries[7] = {{PSPLAT_SPEC_KERNEL, 0, 4},    {PSPLAT_SPEC_AA, 4, 4},
                                               {PSPLAT_SPEC_FOOTPRINT, 8, 4}, {PSPLAT_SPEC_PATH, 12, 4},
                                               {PSPLAT_SPEC_SHAPE, 16, 4},    {PSPLAT_SPEC_LANE_BITS, 20, 4},
                                               {PSPLAT_SPEC_SH_DEGREE, 24, 4}};
  VkSpecializationInfo specInfo{7, entries, sizeof(spec), spec};
  PipelineDesc desc;
  desc.layout = layout_.get();
  desc.vertex = vert_.get();
  desc.fragment = frag_.get();
  desc.specialization = &specInfo;
  desc.topology = path == PSPLAT_PATH_POINT ? VK_PRIMITIVE_TOPOLOGY_POINT_LIST : VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  desc.colorFormat = format_;
  desc.depthFormat = options_.depthFormat;
  desc.depthCompare = options_.depthCompare;
  desc.blend.blendEnable = VK_TRUE;
  // Premultiplied colour: over = src + (1 - src_alpha) dst; xray = src + dst; under (front to
  // back) = (1 - dst_alpha) src + dst.
  const VkBlendFactor dst = settings.composite == Composite::Over ? VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA : VK_BLEND_FACTOR_ONE;
  const VkBlendFactor src = settings.composite == Composite::Under ? VK_BLEND_FACTOR_ONE_MINUS_DST_ALPHA : VK_BLEND_FACTOR_ONE;
  desc.blend.srcColorBlendFactor = desc.blend.srcAlphaBlendFactor = src;
  desc.blend.dstColorBlendFactor = desc.blend.dstAlphaBlendFactor = dst;
  desc.blend.colorBlendOp = desc.blend.alphaBlendOp = VK_BLEND_OP_ADD;
  desc.blend.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
  return pipelines_.emplace(key, createGraphicsPipeline(ctx_, desc)).first->second.get();
}

void SplatRenderer::warmUp(const RenderSettings& settings) {
  guarded("warmUp", [&] {
    for (std::uint32_t path : {std::uint32_t(PSPLAT_PATH_POINT), std::uint32_t(PSPLAT_PATH_QUAD)}) {
      // The view-dependent colour's degree comes with the scene: without one, none.
      const std::uint32_t sh =
          scene_ && scene_->shDegree > 0 ? std::min(scene_->shDegree, std::uint32_t(settings.shDegree)) + 1 : 0u;
      ensurePipeline(settings, path, false, sh);
      if (!settings.spheres) ensurePipeline(settings, path, true, sh);
    }
  });
}

void SplatRenderer::recordUpload(VkCommandBuffer cmd) {
  guarded("recordUpload", [&] {
    if (!prepared_)
      throw Error("SplatRenderer::recordUpload was called with no prepared frame; call prepare() first");
    if (!needsUpload()) return;
    // Earlier submissions' vertex stages may still read the device copy: the copy waits for
    // them (queue order), then the draws wait for the copy.
    memoryBarrier(ctx_, cmd, VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT, 0, VK_PIPELINE_STAGE_2_COPY_BIT, 0);
    splats_.recordCopy(ctx_, cmd);
    shapes_.recordCopy(ctx_, cmd);
    sh_.recordCopy(ctx_, cmd);
    memoryBarrier(ctx_, cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
  });
}

void SplatRenderer::recordDraws(VkCommandBuffer cmd) {
  guarded("recordDraws", [&] {
    if (!prepared_)
      throw Error("SplatRenderer::recordDraws was called with no prepared frame; call prepare() (after "
                  "beginFrame, when frames are in flight) first");
    if (needsUpload())
      throw Error("this renderer uploads its splats through a staging buffer: call recordUpload(cmd) before "
                  "beginning the rendering that recordDraws draws in");
    const FrameSlot& slot = slots_[frame_];
    VkViewport viewport{0.0f, 0.0f, float(extent_.width), float(extent_.height), 0.0f, 1.0f};
    VkRect2D scissor{{0, 0}, extent_};
    ctx_.vk().CmdSetViewport(cmd, 0, 1, &viewport);
    ctx_.vk().CmdSetScissor(cmd, 0, 1, &scissor);
    ctx_.vk().CmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.get(), 0, 1, &slot.set, 0, nullptr);
    ctx_.vk().CmdPushConstants(cmd, layout_.get(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                       sizeof(params_), &params_);
    for (std::size_t i = 0; i < runs_.size(); ++i) {
      const Run& run = runs_[i];
      ctx_.vk().CmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, runPipelines_[i]);
      if (run.path == PSPLAT_PATH_POINT)
        ctx_.vk().CmdDraw(cmd, run.count, 1, run.first, 0);
      else
        ctx_.vk().CmdDraw(cmd, 6, run.count, 0, run.first);
    }
  });
}

void SplatRenderer::record(VkCommandBuffer cmd, VkImageView target, VkExtent2D extent, bool clear) {
  guarded("record", [&] {
    if (options_.depthFormat != VK_FORMAT_UNDEFINED)
      throw Error("this renderer was made for a depth attachment; record with the depth view, or recordDraws "
                  "inside rendering that has one");
    record(cmd, target, VK_NULL_HANDLE, extent, clear);
  });
}

void SplatRenderer::record(VkCommandBuffer cmd, VkImageView target, VkImageView depth, VkExtent2D extent, bool clear) {
  guarded("record", [&] {
    if (extent.width == 0 || extent.height == 0)
      throw Error("the target extent is " + std::to_string(extent.width) + "x" + std::to_string(extent.height) +
                  "; both sides must be at least one pixel");
    if (!prepared_)
      throw Error("SplatRenderer::record was called with no prepared frame; call prepare() first");
    if (extent.width != extent_.width || extent.height != extent_.height)
      throw Error("SplatRenderer::record was given a " + std::to_string(extent.width) + "x" +
                  std::to_string(extent.height) + " target, but the frame was prepared for " +
                  std::to_string(extent_.width) + "x" + std::to_string(extent_.height) +
                  "; prepare with the target's size (the scene's image, or the host view's extent)");
    if ((depth != VK_NULL_HANDLE) != (options_.depthFormat != VK_FORMAT_UNDEFINED))
      throw Error(depth != VK_NULL_HANDLE ? "this renderer was made without a depth format; it cannot draw with a "
                                            "depth attachment (RendererOptions::depthFormat)"
                                          : "this renderer was made for a depth attachment; pass its depth view");
    recordUpload(cmd);
    beginRendering(ctx_, cmd, target, depth, options_.depthFormat, extent, clear);
    recordDraws(cmd);
    ctx_.vk().CmdEndRendering(cmd);
    if (settings_.layers) recordLayers(cmd);
  });
}

void SplatRenderer::recordLayers(VkCommandBuffer cmd) {
  guarded("recordLayers", [&] {
    if (!prepared_ || !settings_.layers)
      throw Error("recordLayers was called for a frame prepared without layers; set RenderSettings::layers before prepare()");
    layers_->record(cmd, frame_, slots_[frame_].set, params_, runs_, layerPipelines_);
  });
}

PixelLayers SplatRenderer::readLayers() const {
  return guarded("readLayers", [&] {
    if (!prepared_ || !settings_.layers)
      throw Error("readLayers was called for a frame prepared without layers; set RenderSettings::layers before prepare()");
    return layers_->read(frame_);
  });
}

}  // namespace psplat

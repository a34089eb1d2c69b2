#include "engine/compute_renderer.h"
#include "engine/renderer_parts.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <new>

#include "core/draw_order.h"
#include "core/footprint.h"
#include "core/primitive.h"
#include "engine/vk_check.h"
#include "splat_tiles_comp_spv.h"
#include "model/error.h"

namespace psplat {
namespace {

std::uint32_t outputFor(VkFormat format) {
  switch (format) {
    case VK_FORMAT_R8G8B8A8_UNORM: return PSPLAT_OUTPUT_RGBA8;
    case VK_FORMAT_R16G16B16A16_UNORM: return PSPLAT_OUTPUT_RGBA16;
    case VK_FORMAT_R16G16B16A16_SFLOAT: return PSPLAT_OUTPUT_RGBA16F;
    case VK_FORMAT_R32G32B32A32_SFLOAT: return PSPLAT_OUTPUT_RGBA32F;
    default: break;
  }
  throw Error("the compute backend writes rgba8, rgba16, rgba16f or rgba32f targets, not VkFormat " +
              std::to_string(int(format)));
}

// The texel format of a binding read through a texel buffer, or UNDEFINED for a storage buffer;
// the list's entries are `listWords` 32-bit words (BinLayout::listWords).
VkFormat texelFormat(std::uint32_t binding, std::uint32_t listWords = 1) {
  switch (binding) {
    case PSPLAT_CBINDING_FOOTPRINT: return VK_FORMAT_R32G32_SFLOAT;
    case PSPLAT_CBINDING_SPLATS: return VK_FORMAT_R32G32B32A32_UINT;
    case PSPLAT_CBINDING_SHAPES:
    case PSPLAT_CBINDING_LAYER_SPLATS: return VK_FORMAT_R32G32B32A32_UINT;
    case PSPLAT_CBINDING_LIST: return listWords == 1 ? VK_FORMAT_R32_UINT : VK_FORMAT_R32G32_UINT;
    default: return VK_FORMAT_UNDEFINED;
  }
}

std::size_t texelBytes(VkFormat format) {
  return format == VK_FORMAT_R32G32B32A32_UINT                                   ? 16
         : format == VK_FORMAT_R32G32_SFLOAT || format == VK_FORMAT_R32G32_UINT ? 8
                                                                                : 4;
}

VkDescriptorType descriptorType(std::uint32_t binding) {
  return texelFormat(binding) == VK_FORMAT_UNDEFINED ? VK_DESCRIPTOR_TYPE_STORAGE_BUFFER
                                                     : VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER;
}

UniquePipeline createComputePipeline(const Context& ctx, VkPipelineLayout layout, VkShaderModule module,
                                     const VkSpecializationInfo& spec) {
  VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  info.flags = VK_PIPELINE_CREATE_DISPATCH_BASE_BIT;  // the tile passes' vkCmdDispatchBase
  info.stage.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
  info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  info.stage.module = module;
  info.stage.pName = "main";
  info.stage.pSpecializationInfo = &spec;
  info.layout = layout;
  VkPipeline pipeline = VK_NULL_HANDLE;
  PSPLAT_VK_CHECK(ctx.vk().CreateComputePipelines(ctx.device(), VK_NULL_HANDLE, 1, &info, ctx.allocationCallbacks(), &pipeline));
  return UniquePipeline(ctx, pipeline);
}

void computeBarrier(const Context& ctx, VkCommandBuffer cmd, VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) {
  memoryBarrier(ctx, cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, dstStage, dstAccess);
}

template <class F>
auto guarded(const char* call, F&& body) -> decltype(body()) {
  return guardedCall("ComputeSplatRenderer", call, std::forward<F>(body));
}

const RendererOptions& checkOptions(const RendererOptions& options) {
  if (options.depthFormat != VK_FORMAT_UNDEFINED)
    throw Error("the compute backend has no depth test against a host's depth attachment (depth format " +
                formatName(options.depthFormat) + "); draw with the raster backend (SplatRenderer) to test depth");
  if (options.framesInFlight < 1 || options.framesInFlight > 8)
    throw Error("framesInFlight is " + std::to_string(options.framesInFlight) + "; it must lie between 1 and 8");
  return options;
}

}  // namespace

ComputeSplatRenderer::ComputeSplatRenderer(Context& ctx, VkFormat colorFormat)
    : ComputeSplatRenderer(ctx, colourOnly(colorFormat)) {}

ComputeSplatRenderer::ComputeSplatRenderer(Context& ctx, const RendererOptions& options)
    : ctx_(ctx),
      format_(checkOptions(options).colorFormat),
      output_(guarded("ComputeSplatRenderer", [&] { return outputFor(options.colorFormat); })) {
  guarded("ComputeSplatRenderer", [&] {
    tileShader_ = createShaderModule(ctx_, psplat_splat_tiles_comp_spv, sizeof(psplat_splat_tiles_comp_spv));

    std::vector<VkDescriptorSetLayoutBinding> bindings;
    for (std::uint32_t b = 0; b < PSPLAT_CBINDING_COUNT; ++b)
      bindings.push_back({b, descriptorType(b), 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr});
    const VkPushConstantRange push{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(gpu::FrameParams)};
    adoptFrameDescriptors(createFrameDescriptors(ctx_, bindings, push, options.framesInFlight), setLayout_, layout_, pool_,
                          slots_);
  });
}

ComputeSplatRenderer::~ComputeSplatRenderer() = default;

void ComputeSplatRenderer::ensureBuffer(FrameSlot& slot, std::uint32_t binding, std::size_t bytes,
                                        const char* purpose) {
  Buffer& buffer = slot.buffers[binding];
  const std::size_t capacity = grownCapacity(buffer.size, bytes);
  if (capacity == buffer.size) return;
  // Only this slot's submissions read its buffers, and the last of them has completed
  // (beginFrame, or the headless caller's wait): the old buffer goes at once, with no wait on
  // the device, and its view with it.
  slot.descriptorsDirty = true;
  slot.key = FrameKey{};
  slot.views[binding] = UniqueBufferView{};
  buffer = Buffer{};  // the old one goes first (memory); a failed creation leaves an empty one
  buffer = createBuffer(ctx_, capacity,
                        VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT |
                            VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                        memoryUse(binding), purpose);
}

void ComputeSplatRenderer::ensureFootprintTables(FrameSlot& slot, int entries) {
  if (entries == slot.lutEntries) return;
  slot.lutEntries = 0;
  // Texel i of a kernel's table holds its entries i and i + 1: the tile pass interpolates
  // between the two with one fetch where two cost 12 of 65 ms (400k splats, llvmpipe).
  ensureBuffer(slot, PSPLAT_CBINDING_FOOTPRINT, 2 * sizeof(float) * entries * PSPLAT_KERNEL_COUNT, "footprint tables");
  float* out = static_cast<float*>(slot.buffers[PSPLAT_CBINDING_FOOTPRINT].mapped);  // flushed with the frame
  for (KernelType type : {KernelType::Gaussian, KernelType::Cubic}) {
    const std::vector<double> values = footprintTable(type, entries);
    float* pairs = out + 2 * std::size_t(type) * entries;
    for (int i = 0; i < entries; ++i) {
      pairs[2 * i] = float(values[i]);
      pairs[2 * i + 1] = float(values[std::min(i + 1, entries - 1)]);
    }
  }
  slot.lutEntries = entries;
}

void ComputeSplatRenderer::beginFrame(std::uint32_t frameIndex) {
  guarded("beginFrame", [&] {
    checkFrameIndex(frameIndex, slots_.size());
    explicitFrames_ = true;
    frame_ = frameIndex;
    frameBegun_ = true;
    slots_[frame_].prepared = false;
  });
}

void ComputeSplatRenderer::invalidate() {
  for (FrameSlot& slot : slots_) slot.key = FrameKey{};
}

FrameStats ComputeSplatRenderer::prepare(const RenderSettings& settings) {
  return guarded("prepare", [&] {
    hostDepth_.reset();
    return prepareFrame(settings, nullptr);
  });
}

FrameStats ComputeSplatRenderer::prepare(const RenderSettings& settings, const HostView& view) {
  return guarded("prepare", [&] {
    const HostCamera host = hostCamera(view);
    hostDepth_ = glm::dvec3(host.depthScale, host.depthOffset, host.camera.projection == Projection::Orthographic);
    const FrameCamera camera{host.camera, host.image};
    return prepareFrame(settings, &camera);
  });
}

FrameStats ComputeSplatRenderer::prepareFrame(const RenderSettings& requested, const FrameCamera* camera) {
  if (!scene_) throw Error("ComputeSplatRenderer::prepare was called with no scene; call setScene(scene) first");
  const Scene& scene = *scene_;
  const RenderSettings settings = drawnSettings(requested, camera ? camera->camera : scene.camera);
  const ImageSize& image = camera ? camera->image : scene.image;
  const auto start = std::chrono::steady_clock::now();
  // A renderer never told its frame slot (the headless path) reuses its slot, whose last
  // command buffer the caller has waited for. One that was told must be told every frame.
  if (!frameBegun_ && explicitFrames_)
    throw Error("prepare() was called again on frame slot " + std::to_string(frame_) +
                " without beginFrame; call beginFrame(i) before each frame's prepare()");
  FrameSlot& slot = slots_[frame_];
  slot.prepared = false;
  if (settings.lutEntries < 2) throw Error("the footprint table needs at least 2 entries");
  binLayout(settings, {1, 1});  // its refusals of a bad tile size or bin
  if (image.width == 0 || image.height == 0)
    throw Error("the image size is " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                "; both sides must be at least one pixel");
  // The slot's last frame, unchanged (FrameKey: camera, image, settings, the scene's revision).
  FrameKey key = frameKey(scene, settings, ctx_, revision_, camera);
  if (key == slot.key) {
    FrameStats stats = slot.stats;
    stats.reusedPrepare = true;
    stats.skippedEvaluations = stats.bytesUploaded = 0;  // the slot's buffers hold this frame: nothing written
    stats.prepareMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    slot.prepared = true;
    frameBegun_ = false;
    return stats;
  }
  slot.key = FrameKey{};
  slot.settings = settings;
  const PrimitiveFrame frame = makePrimitiveFrame(scene, primitiveSettings(settings), camera);
  const View& view = frame.view;
  slot.ellipsoids = frame.ellipsoids;
  slot.params = frameParams(frame, settings.lutEntries);
  slot.extent = {image.width, image.height};
  FrameStats stats;

  // The draw order, set-up and coverage (what splat.vert and the rasterizer compute), then the
  // bins, written straight into the upload buffers (core/tile_bins.h).
  TileInputs in;
  in.scene = &scene;
  in.frame = &frame;
  in.composite = settings.composite;
  in.showK = settings.showK;
  // The paper's black line at depth k; white in X-ray mode, where black would add nothing.
  in.kColour = glm::vec3(settings.composite != Composite::Xray ? 0.0f : 1.0f);
  in.params = slot.params;
  in.ellipsoids = slot.ellipsoids;
  in.aa = std::uint32_t(settings.aa);
  in.mapping = std::uint32_t(settings.footprint);
  in.subpixelBits = int(ctx_.properties().limits.subPixelPrecisionBits);
  in.maxPointSize = ctx_.maxPointSize();
  in.layers = settings.layers;
  const BinLayout layout = binLayout(settings, slot.extent);
  slot.tileWidth = layout.tileWidth;
  slot.tileHeight = layout.tileHeight;
  if (layout.listWords() != slot.listWords) slot.descriptorsDirty = true;  // the list's texel format
  slot.listWords = layout.listWords();
  TileStorage storage;
  std::uint64_t uploaded = 0;
  storage.records = [&](std::size_t records) {
    requireFrameMemory(slot, settings, records, bins_.drawn);  // counted, and nothing allocated yet
    uploaded += records * sizeof(gpu::TileSplat);
    ensureBuffer(slot, PSPLAT_CBINDING_SPLATS, records * sizeof(gpu::TileSplat), "splat set-up buffer");
    return static_cast<gpu::TileSplat*>(slot.buffers[PSPLAT_CBINDING_SPLATS].mapped);
  };
  storage.shapes = [&](std::size_t texels) {
    uploaded += texels * sizeof(glm::vec4);
    ensureBuffer(slot, PSPLAT_CBINDING_SHAPES, texels * sizeof(glm::vec4), "ellipsoid set-up buffer");
    return static_cast<glm::vec4*>(slot.buffers[PSPLAT_CBINDING_SHAPES].mapped);
  };
  storage.list = [&](std::size_t words) {
    uploaded += words * sizeof(std::uint32_t);
    ensureBuffer(slot, PSPLAT_CBINDING_LIST, words * sizeof(std::uint32_t), "bin lists");
    return static_cast<std::uint32_t*>(slot.buffers[PSPLAT_CBINDING_LIST].mapped);
  };
  storage.layers = [&](std::size_t records) {
    uploaded += records * sizeof(gpu::TileLayer);
    ensureBuffer(slot, PSPLAT_CBINDING_LAYER_SPLATS, records * sizeof(gpu::TileLayer), "layer set-up buffer");
    return static_cast<gpu::TileLayer*>(slot.buffers[PSPLAT_CBINDING_LAYER_SPLATS].mapped);
  };
  binner_.run(in, layout, storage, bins_);
  if (!settings.layers) ensureBuffer(slot, PSPLAT_CBINDING_LAYER_SPLATS, sizeof(gpu::TileLayer), "layer set-up buffer");
  ensureFootprintTables(slot, settings.lutEntries);
  if (!slot.ellipsoids) ensureBuffer(slot, PSPLAT_CBINDING_SHAPES, sizeof(glm::vec4), "ellipsoid set-up buffer");
  stats.orderMs = bins_.orderMs;
  stats.setupMs = bins_.setupMs;
  stats.binMs = bins_.binMs;
  stats.pointPath = bins_.pointPath;
  stats.quadPath = bins_.quadPath;
  ensureBuffer(slot, PSPLAT_CBINDING_TILES, bins_.ranges.size() * sizeof(std::uint32_t), "bin ranges");
  std::memcpy(slot.buffers[PSPLAT_CBINDING_TILES].mapped, bins_.ranges.data(), bins_.ranges.size() * sizeof(std::uint32_t));

  slot.passes = std::max<std::uint32_t>(1, (bins_.longestList + PSPLAT_LIST_WINDOW - 1) / PSPLAT_LIST_WINDOW);
  const std::size_t pixels = std::size_t(slot.extent.width) * slot.extent.height;
  ensureBuffer(slot, PSPLAT_CBINDING_PIXELS, pixels * pixelBytes(output_), "compute pixels");
  ensureBuffer(slot, PSPLAT_CBINDING_SKIPPED,
               (settings.composite == Composite::Under ? pixels : 1) * sizeof(std::uint32_t), "skipped evaluations");
  ensureBuffer(slot, PSPLAT_CBINDING_LAYERS, (settings.layers ? pixels : 1) * PSPLAT_LAYER_WORDS * sizeof(std::uint32_t),
               "layers");
  ensureBuffer(slot, PSPLAT_CBINDING_ACCUMULATION, (slot.passes > 1 ? pixels : 1) * sizeof(glm::vec4),
               "accumulation between tile passes");
  ensureBuffer(slot, PSPLAT_CBINDING_PARAMS, sizeof(gpu::ComputeParams), "compute parameters");
  const gpu::ComputeParams params{layout.binsX(), slot.passes, 0, 0};
  std::memcpy(slot.buffers[PSPLAT_CBINDING_PARAMS].mapped, &params, sizeof(params));
  // What the host wrote becomes visible to the device (a no-op where memory is coherent).
  for (std::uint32_t b = 0; b < PSPLAT_CBINDING_COUNT; ++b)
    if (memoryUse(b) == MemoryUse::HostWrite) slot.buffers[b].flush();
  stats.bytesUploaded = uploaded + bins_.ranges.size() * sizeof(std::uint32_t) + sizeof(params);

  stats.splatsInput = scene.splats.size();
  stats.splatsDrawn = bins_.drawn;
  stats.ellipsoids = slot.ellipsoids;
  stats.k = frame.k;
  stats.focalPx = view.focalPx;
  stats.tiles = std::size_t((slot.extent.width + slot.tileWidth - 1) / slot.tileWidth) *
                ((slot.extent.height + slot.tileHeight - 1) / slot.tileHeight);
  stats.tileEntries = bins_.entries;
  stats.pixelEvaluations = bins_.pixelEvaluations;
  stats.binWidth = layout.binWidth;
  stats.binHeight = layout.binHeight;
  stats.prepareMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  slot.stats = stats;
  writeDescriptors(slot);
  // Every pipeline the frame needs exists before recording starts.
  slot.pipeline = ensurePipeline(settings, slot.ellipsoids);
  slot.key = std::move(key);  // complete: a prepare that threw keeps no key
  slot.prepared = true;
  frameBegun_ = false;  // a failed prepare() may be retried on the same slot
  return stats;
}

ComputeSplatRenderer::PipelineKey ComputeSplatRenderer::pipelineKey(const RenderSettings& settings,
                                                                    bool ellipsoids) const {
  const BinLayout layout = binLayout(settings, {1, 1});
  const std::uint32_t shape = ellipsoids ? PSPLAT_SHAPE_ELLIPSOID : PSPLAT_SHAPE_SPHERE;
  return {std::uint32_t(settings.kernel), std::uint32_t(settings.aa), std::uint32_t(settings.footprint), shape,
          std::uint32_t(settings.composite), output_, layout.tileWidth, layout.tileHeight, layout.binWidth,
          layout.binPixels(), std::uint32_t(settings.layers)};
}

VkPipeline ComputeSplatRenderer::ensurePipeline(const RenderSettings& settings, bool ellipsoids) {
  const PipelineKey key = pipelineKey(settings, ellipsoids);
  if (auto it = tilePipelines_.find(key); it != tilePipelines_.end()) return it->second.get();
  const VkSpecializationMapEntry entries[11] = {{PSPLAT_SPEC_KERNEL, 0, 4},     {PSPLAT_SPEC_AA, 4, 4},
                                                {PSPLAT_SPEC_FOOTPRINT, 8, 4},  {PSPLAT_SPEC_SHAPE, 12, 4},
                                                {PSPLAT_SPEC_COMPOSITE, 16, 4}, {PSPLAT_SPEC_OUTPUT, 20, 4},
                                                {PSPLAT_SPEC_TILE_X, 24, 4},    {PSPLAT_SPEC_TILE_Y, 28, 4},
                                                {PSPLAT_SPEC_BIN_WIDTH, 32, 4}, {PSPLAT_SPEC_BIN_PIXELS, 36, 4},
                                                {PSPLAT_SPEC_LAYERS, 40, 4}};
  const VkSpecializationInfo spec{11, entries, sizeof(key), key.data()};
  return tilePipelines_.emplace(key, createComputePipeline(ctx_, layout_.get(), tileShader_.get(), spec))
      .first->second.get();
}

void ComputeSplatRenderer::warmUp(const RenderSettings& settings) {
  guarded("warmUp", [&] {
    binLayout(settings, {1, 1});  // its refusals
    ensurePipeline(settings, false);
    if (!settings.spheres) ensurePipeline(settings, true);
  });
}

void ComputeSplatRenderer::writeDescriptors(FrameSlot& slot) {
  if (!slot.descriptorsDirty) return;
  // Every binding is written, always (lavapipe 22.3 crashes on an unwritten one).
  VkDescriptorBufferInfo infos[PSPLAT_CBINDING_COUNT];
  VkBufferView views[PSPLAT_CBINDING_COUNT];
  VkWriteDescriptorSet writes[PSPLAT_CBINDING_COUNT] = {};
  const std::uint32_t maxTexels = ctx_.properties().limits.maxTexelBufferElements;
  for (std::uint32_t b = 0; b < PSPLAT_CBINDING_COUNT; ++b) {
    writes[b].sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
    writes[b].dstSet = slot.set;
    writes[b].dstBinding = b;
    writes[b].descriptorCount = 1;
    writes[b].descriptorType = descriptorType(b);
    const VkFormat format = texelFormat(b, slot.listWords);
    if (format == VK_FORMAT_UNDEFINED) {
      infos[b] = {slot.buffers[b].buffer.get(), 0, VK_WHOLE_SIZE};
      writes[b].pBufferInfo = &infos[b];
      continue;
    }
    const VkDeviceSize texels = slot.buffers[b].size / texelBytes(format);
    if (texels > maxTexels)
      throw Error("the compute backend needs " + std::to_string(texels) + " texels in one texel buffer; device \"" +
                  ctx_.deviceName() + "\" allows " + std::to_string(maxTexels));
    VkBufferViewCreateInfo viewInfo{VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO};
    viewInfo.buffer = slot.buffers[b].buffer.get();
    viewInfo.format = format;
    viewInfo.range = texels * texelBytes(format);
    VkBufferView view = VK_NULL_HANDLE;
    slot.views[b] = UniqueBufferView{};
    PSPLAT_VK_CHECK(ctx_.vk().CreateBufferView(ctx_.device(), &viewInfo, ctx_.allocationCallbacks(), &view));
    slot.views[b] = UniqueBufferView(ctx_, view);
    views[b] = view;
    writes[b].pTexelBufferView = &views[b];
  }
  ctx_.vk().UpdateDescriptorSets(ctx_.device(), PSPLAT_CBINDING_COUNT, writes, 0, nullptr);
  slot.descriptorsDirty = false;
}

void ComputeSplatRenderer::record(VkCommandBuffer cmd, VkImage target, VkExtent2D extent) {
  guarded("record", [&] { recordFrame(cmd, target, extent); });
}

void ComputeSplatRenderer::recordFrame(VkCommandBuffer cmd, VkImage target, VkExtent2D extent) {
  if (extent.width == 0 || extent.height == 0)
    throw Error("the target extent is " + std::to_string(extent.width) + "x" + std::to_string(extent.height) +
                "; both sides must be at least one pixel");
  const FrameSlot& slot = slots_[frame_];
  if (!slot.prepared)
    throw Error("ComputeSplatRenderer::record was called with no prepared frame; call prepare() (after "
                "beginFrame, when frames are in flight) first");
  if (extent.width != slot.extent.width || extent.height != slot.extent.height)
    throw Error("the compute backend's target is " + std::to_string(extent.width) + "x" + std::to_string(extent.height) +
                " but the prepared scene is " + std::to_string(slot.extent.width) + "x" +
                std::to_string(slot.extent.height));
  if (target == VK_NULL_HANDLE) throw Error("ComputeSplatRenderer::record was given a null target image");
  ctx_.vk().CmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_.get(), 0, 1, &slot.set, 0, nullptr);
  ctx_.vk().CmdPushConstants(cmd, layout_.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(slot.params), &slot.params);
  ctx_.vk().CmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, slot.pipeline);
  for (std::uint32_t pass = 0; pass < slot.passes; ++pass) {
    if (pass > 0)
      computeBarrier(ctx_, cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                     VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    ctx_.vk().CmdDispatchBase(cmd, 0, 0, pass, (slot.extent.width + slot.tileWidth - 1) / slot.tileWidth,
                      (slot.extent.height + slot.tileHeight - 1) / slot.tileHeight, 1);  // gl_WorkGroupID.z = pass
  }
  // The copy below reads the pixels; the host reads the skipped-evaluation counters
  // (collectFrameStats) and the layers (readLayers) after the fence, which alone makes no device write visible to it.
  computeBarrier(ctx_, cmd, VK_PIPELINE_STAGE_2_COPY_BIT | VK_PIPELINE_STAGE_2_HOST_BIT,
                 VK_ACCESS_2_TRANSFER_READ_BIT | VK_ACCESS_2_HOST_READ_BIT);
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {extent.width, extent.height, 1};
  ctx_.vk().CmdCopyBufferToImage(cmd, slot.buffers[PSPLAT_CBINDING_PIXELS].buffer.get(), target,
                         VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
}

void ComputeSplatRenderer::collectFrameStats(FrameStats& stats) const {
  stats.skippedEvaluations = 0;
  const FrameSlot& slot = slots_[frame_];
  if (slot.settings.composite != Composite::Under || !slot.buffers[PSPLAT_CBINDING_SKIPPED].mapped) return;
  slot.buffers[PSPLAT_CBINDING_SKIPPED].invalidate();
  const auto* skipped = static_cast<const std::uint32_t*>(slot.buffers[PSPLAT_CBINDING_SKIPPED].mapped);
  const std::size_t pixels = std::size_t(slot.extent.width) * slot.extent.height;
  std::uint64_t sum = 0;
  for (std::size_t p = 0; p < pixels; ++p) sum += skipped[p];
  stats.skippedEvaluations = sum;
}

}  // namespace psplat

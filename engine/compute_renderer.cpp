#include "engine/compute_renderer.h"

#include <algorithm>
#include <chrono>
#include <cstring>

#include "core/draw_order.h"
#include "core/footprint.h"
#include "core/primitive.h"
#include "engine/vk_check.h"
#include "splat_tiles_comp_spv.h"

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

std::size_t outputBytesPerPixel(std::uint32_t output) {
  return output == PSPLAT_OUTPUT_RGBA8 ? 4 : output == PSPLAT_OUTPUT_RGBA32F ? 16 : 8;
}

// The texel format of a binding read through a texel buffer, or UNDEFINED for a storage buffer.
VkFormat texelFormat(std::uint32_t binding) {
  switch (binding) {
    case PSPLAT_CBINDING_FOOTPRINT: return VK_FORMAT_R32_SFLOAT;
    case PSPLAT_CBINDING_SPLATS: return VK_FORMAT_R32G32B32A32_UINT;
    case PSPLAT_CBINDING_SHAPES: return VK_FORMAT_R32G32B32A32_UINT;
    case PSPLAT_CBINDING_LIST: return VK_FORMAT_R32_UINT;
    default: return VK_FORMAT_UNDEFINED;
  }
}

std::size_t texelBytes(VkFormat format) { return format == VK_FORMAT_R32G32B32A32_UINT ? 16 : 4; }

VkDescriptorType descriptorType(std::uint32_t binding) {
  return texelFormat(binding) == VK_FORMAT_UNDEFINED ? VK_DESCRIPTOR_TYPE_STORAGE_BUFFER
                                                     : VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER;
}

bool sameSettings(const RenderSettings& a, const RenderSettings& b) {
  return a.aa == b.aa && a.footprint == b.footprint && a.kernel == b.kernel && a.composite == b.composite &&
         a.lutEntries == b.lutEntries && a.filterScale == b.filterScale && a.spheres == b.spheres &&
         a.showK == b.showK && a.backend == b.backend && a.tileSize == b.tileSize;
}

bool sameCamera(const Camera& a, const Camera& b) {
  return a.eye == b.eye && a.target == b.target && a.up == b.up && a.fovYDeg == b.fovYDeg && a.nearDepth == b.nearDepth;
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
  PSPLAT_VK_CHECK(vkCreateComputePipelines(ctx.device(), VK_NULL_HANDLE, 1, &info, nullptr, &pipeline));
  return UniquePipeline(ctx.device(), pipeline);
}

void computeBarrier(VkCommandBuffer cmd, VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) {
  VkMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
  barrier.srcStageMask = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
  barrier.srcAccessMask = VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT;
  barrier.dstStageMask = dstStage;
  barrier.dstAccessMask = dstAccess;
  VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.memoryBarrierCount = 1;
  dep.pMemoryBarriers = &barrier;
  vkCmdPipelineBarrier2(cmd, &dep);
}

}  // namespace

ComputeSplatRenderer::ComputeSplatRenderer(Context& ctx, VkFormat colorFormat)
    : ctx_(ctx), format_(colorFormat), output_(outputFor(colorFormat)) {
  VkDevice device = ctx_.device();
  tileShader_ = createShaderModule(ctx_, psplat_splat_tiles_comp_spv, sizeof(psplat_splat_tiles_comp_spv));

  VkDescriptorSetLayoutBinding bindings[PSPLAT_CBINDING_COUNT];
  for (std::uint32_t b = 0; b < PSPLAT_CBINDING_COUNT; ++b)
    bindings[b] = {b, descriptorType(b), 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr};
  VkDescriptorSetLayoutCreateInfo setInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  setInfo.bindingCount = PSPLAT_CBINDING_COUNT;
  setInfo.pBindings = bindings;
  VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
  PSPLAT_VK_CHECK(vkCreateDescriptorSetLayout(device, &setInfo, nullptr, &setLayout));
  setLayout_ = UniqueDescriptorSetLayout(device, setLayout);

  VkPushConstantRange push{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(gpu::FrameParams)};
  VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layoutInfo.setLayoutCount = 1;
  layoutInfo.pSetLayouts = &setLayout;
  layoutInfo.pushConstantRangeCount = 1;
  layoutInfo.pPushConstantRanges = &push;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  PSPLAT_VK_CHECK(vkCreatePipelineLayout(device, &layoutInfo, nullptr, &layout));
  layout_ = UniquePipelineLayout(device, layout);

  const VkDescriptorPoolSize poolSizes[2] = {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, PSPLAT_CBINDING_COUNT},
                                             {VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, PSPLAT_CBINDING_COUNT}};
  VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  poolInfo.maxSets = 1;
  poolInfo.poolSizeCount = 2;
  poolInfo.pPoolSizes = poolSizes;
  VkDescriptorPool pool = VK_NULL_HANDLE;
  PSPLAT_VK_CHECK(vkCreateDescriptorPool(device, &poolInfo, nullptr, &pool));
  pool_ = UniqueDescriptorPool(device, pool);
  VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  alloc.descriptorPool = pool;
  alloc.descriptorSetCount = 1;
  alloc.pSetLayouts = &setLayout;
  PSPLAT_VK_CHECK(vkAllocateDescriptorSets(device, &alloc, &set_));
}

ComputeSplatRenderer::~ComputeSplatRenderer() {
  vkDeviceWaitIdle(ctx_.device());  // then the members destroy their objects
}

void ComputeSplatRenderer::ensureBuffer(Buffer& buffer, std::size_t bytes, const char* purpose) {
  bytes = std::max<std::size_t>(bytes, 16);  // every binding is written, so none is empty
  if (bytes <= buffer.size) return;
  vkDeviceWaitIdle(ctx_.device());
  descriptorsDirty_ = true;
  const std::size_t capacity = std::max(bytes, std::size_t(buffer.size) * 3 / 2);
  buffer = Buffer{};  // the old one goes first (memory); a failed creation leaves an empty one
  buffer = createHostBuffer(ctx_, capacity,
                            VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT |
                                VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                            purpose);
}

void ComputeSplatRenderer::ensureFootprintTables(int entries) {
  if (entries == lutEntries_) return;
  Buffer& table = buffers_[PSPLAT_CBINDING_FOOTPRINT];
  lutEntries_ = 0;
  ensureBuffer(table, sizeof(float) * entries * PSPLAT_KERNEL_COUNT, "footprint tables");
  float* out = static_cast<float*>(table.mapped);
  for (KernelType type : {KernelType::Gaussian, KernelType::Cubic}) {
    const std::vector<double> values = footprintTable(type, entries);
    for (int i = 0; i < entries; ++i) out[std::size_t(type) * entries + i] = float(values[i]);
  }
  lutEntries_ = entries;
}

FrameStats ComputeSplatRenderer::prepare(const Scene& scene, const RenderSettings& settings) {
  const auto start = std::chrono::steady_clock::now();
  if (settings.lutEntries < 2) throw Error("the footprint table needs at least 2 entries");
  if (settings.tileSize < 0 || settings.tileSize > 32)
    throw Error("the compute backend's tile size is " + std::to_string(settings.tileSize) +
                " pixels; it must be 1 to 32 (or 0 for the default)");
  if (cached_ && scene_ == &scene && sceneSplats_ == scene.splats.size() && sameCamera(camera_, scene.camera) &&
      image_.width == scene.image.width && image_.height == scene.image.height && sameSettings(settings_, settings)) {
    FrameStats stats = stats_;
    stats.reusedPrepare = true;
    stats.skippedEvaluations = 0;
    stats.prepareMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return stats;
  }
  cached_ = false;
  settings_ = settings;
  const DrawOrder order =
      prepareDrawOrder(scene, {settings.aa, settings.footprint, settings.kernel, settings.filterScale, settings.spheres},
                       settings.composite, settings.showK, ctx_.maxPointSize());
  const View& view = order.frame.view;
  ellipsoids_ = order.frame.ellipsoids;
  const std::size_t n = order.entries.size();
  params_ = frameParams(order.frame, settings.lutEntries);
  extent_ = {scene.image.width, scene.image.height};

  FrameStats stats;
  for (const DrawOrderEntry& entry : order.entries) (entry.path == DrawPath::Quad ? stats.quadPath : stats.pointPath)++;

  // Set-up and coverage (what splat.vert and the rasterizer compute), then the bins.
  ensureFootprintTables(settings.lutEntries);
  TileInputs in;
  // The raster backend's float32 inputs, in draw order.
  in.input = [&](std::size_t i, gpu::GpuSplat& splat, gpu::GpuShape& shape) {
    // The draw order visits the scene's splats at random: fetch ahead (measured 21% of a
    // prepare of 400k random splats went to this gather before).
    constexpr std::size_t kAhead = 16;
    if (i + kAhead < n) {
      const std::uint32_t ahead = order.entries[i + kAhead].index;
      __builtin_prefetch(&scene.splats[ahead]);
      if (ellipsoids_) __builtin_prefetch(&scene.shapes[ahead]);
    }
    const DrawOrderEntry& entry = order.entries[i];
    splat = gpuSplat(scene, entry.index, view);
    if (entry.atK)  // The paper's black line at depth k; white in X-ray mode, where black would add nothing.
      splat.colorAlpha = glm::vec4(glm::vec3(settings.composite != Composite::Xray ? 0.0f : 1.0f), 1.0f);
    if (ellipsoids_) shape = gpuShape(scene, entry.index);
    return entry.path == DrawPath::Quad;
  };
  in.count = n;
  in.params = params_;
  in.ellipsoids = ellipsoids_;
  in.aa = std::uint32_t(settings.aa);
  in.mapping = std::uint32_t(settings.footprint);
  in.subpixelBits = int(ctx_.properties().limits.subPixelPrecisionBits);
  in.maxPointSize = ctx_.maxPointSize();
  covered_.resize(n);
  records_.resize(n);
  recordShapes_.resize(ellipsoids_ ? n : 0);
  setUpTileSplats(in, records_.data(), recordShapes_.data(), covered_.data());
  const std::uint32_t side = std::uint32_t(settings.tileSize ? settings.tileSize : kDefaultTileSize);
  tileWidth_ = (side + PSPLAT_BIN_WIDTH - 1) / PSPLAT_BIN_WIDTH * PSPLAT_BIN_WIDTH;
  tileHeight_ = side;
  binSplats(covered_, extent_.width, extent_.height, PSPLAT_BIN_WIDTH, tileWidth_, tileHeight_, bins_,
            [&](std::size_t entries) {  // straight into the upload buffer
              ensureBuffer(buffers_[PSPLAT_CBINDING_LIST], entries * sizeof(std::uint32_t), "bin lists");
              return static_cast<std::uint32_t*>(buffers_[PSPLAT_CBINDING_LIST].mapped);
            });
  // The records in the bins' order (splats that cover nothing have none).
  ensureBuffer(buffers_[PSPLAT_CBINDING_SPLATS], bins_.records * sizeof(gpu::TileSplat), "splat set-up buffer");
  ensureBuffer(buffers_[PSPLAT_CBINDING_SHAPES], (ellipsoids_ ? bins_.records : 1) * sizeof(gpu::TileShape),
               "ellipsoid set-up buffer");
  auto* records = static_cast<gpu::TileSplat*>(buffers_[PSPLAT_CBINDING_SPLATS].mapped);
  auto* recordShapes = static_cast<gpu::TileShape*>(buffers_[PSPLAT_CBINDING_SHAPES].mapped);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t slot = bins_.slot[i];
    if (slot == kNoSlot) continue;
    records[slot] = records_[i];
    if (ellipsoids_) recordShapes[slot] = recordShapes_[i];
  }
  ensureBuffer(buffers_[PSPLAT_CBINDING_TILES], bins_.ranges.size() * sizeof(std::uint32_t), "bin ranges");
  std::memcpy(buffers_[PSPLAT_CBINDING_TILES].mapped, bins_.ranges.data(), bins_.ranges.size() * sizeof(std::uint32_t));

  passes_ = std::max<std::uint32_t>(1, (bins_.longestList + PSPLAT_LIST_WINDOW - 1) / PSPLAT_LIST_WINDOW);
  const std::size_t pixels = std::size_t(extent_.width) * extent_.height;
  ensureBuffer(buffers_[PSPLAT_CBINDING_PIXELS], pixels * outputBytesPerPixel(output_), "compute pixels");
  ensureBuffer(buffers_[PSPLAT_CBINDING_SKIPPED],
               (settings.composite == Composite::Under ? pixels : 1) * sizeof(std::uint32_t), "skipped evaluations");
  ensureBuffer(buffers_[PSPLAT_CBINDING_ACCUMULATION], (passes_ > 1 ? pixels : 1) * sizeof(glm::vec4),
               "accumulation between tile passes");
  ensureBuffer(buffers_[PSPLAT_CBINDING_PARAMS], sizeof(gpu::ComputeParams), "compute parameters");
  const gpu::ComputeParams params{bins_.binsX, passes_, 0, 0};
  std::memcpy(buffers_[PSPLAT_CBINDING_PARAMS].mapped, &params, sizeof(params));

  stats.splatsInput = scene.splats.size();
  stats.splatsDrawn = n;
  stats.ellipsoids = ellipsoids_;
  stats.k = order.frame.k;
  stats.focalPx = view.focalPx;
  stats.tiles = std::size_t((extent_.width + tileWidth_ - 1) / tileWidth_) * ((extent_.height + tileHeight_ - 1) / tileHeight_);
  stats.tileEntries = bins_.entries;
  stats.pixelEvaluations = bins_.pixelEvaluations;
  stats.prepareMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  stats_ = stats;
  cached_ = true;
  scene_ = &scene;
  sceneSplats_ = scene.splats.size();
  camera_ = scene.camera;
  image_ = scene.image;
  return stats;
}

VkPipeline ComputeSplatRenderer::tilePipeline() {
  const std::uint32_t shape = ellipsoids_ ? PSPLAT_SHAPE_ELLIPSOID : PSPLAT_SHAPE_SPHERE;
  const std::array<std::uint32_t, 8> key{std::uint32_t(settings_.kernel), std::uint32_t(settings_.aa),
                                         std::uint32_t(settings_.footprint), shape,
                                         std::uint32_t(settings_.composite), output_, tileWidth_,
                                         tileHeight_};
  if (auto it = tilePipelines_.find(key); it != tilePipelines_.end()) return it->second.get();
  const VkSpecializationMapEntry entries[8] = {{PSPLAT_SPEC_KERNEL, 0, 4},     {PSPLAT_SPEC_AA, 4, 4},
                                               {PSPLAT_SPEC_FOOTPRINT, 8, 4},  {PSPLAT_SPEC_SHAPE, 12, 4},
                                               {PSPLAT_SPEC_COMPOSITE, 16, 4}, {PSPLAT_SPEC_OUTPUT, 20, 4},
                                               {PSPLAT_SPEC_TILE_X, 24, 4},    {PSPLAT_SPEC_TILE_Y, 28, 4}};
  const VkSpecializationInfo spec{8, entries, sizeof(key), key.data()};
  return tilePipelines_.emplace(key, createComputePipeline(ctx_, layout_.get(), tileShader_.get(), spec))
      .first->second.get();
}

void ComputeSplatRenderer::record(VkCommandBuffer cmd, VkImage target, VkExtent2D extent) {
  if (extent.width != extent_.width || extent.height != extent_.height)
    throw Error("the compute backend's target is " + std::to_string(extent.width) + "x" + std::to_string(extent.height) +
                " but the prepared scene is " + std::to_string(extent_.width) + "x" + std::to_string(extent_.height));
  if (descriptorsDirty_) {
    // Every binding is written, always (lavapipe 22.3 crashes on an unwritten one).
    VkDescriptorBufferInfo infos[PSPLAT_CBINDING_COUNT];
    VkBufferView views[PSPLAT_CBINDING_COUNT];
    VkWriteDescriptorSet writes[PSPLAT_CBINDING_COUNT] = {};
    const std::uint32_t maxTexels = ctx_.properties().limits.maxTexelBufferElements;
    for (std::uint32_t b = 0; b < PSPLAT_CBINDING_COUNT; ++b) {
      writes[b].sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
      writes[b].dstSet = set_;
      writes[b].dstBinding = b;
      writes[b].descriptorCount = 1;
      writes[b].descriptorType = descriptorType(b);
      const VkFormat format = texelFormat(b);
      if (format == VK_FORMAT_UNDEFINED) {
        infos[b] = {buffers_[b].buffer.get(), 0, VK_WHOLE_SIZE};
        writes[b].pBufferInfo = &infos[b];
        continue;
      }
      const VkDeviceSize texels = buffers_[b].size / texelBytes(format);
      if (texels > maxTexels)
        throw Error("the compute backend needs " + std::to_string(texels) + " texels in one texel buffer; device \"" +
                    ctx_.deviceName() + "\" allows " + std::to_string(maxTexels));
      VkBufferViewCreateInfo viewInfo{VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO};
      viewInfo.buffer = buffers_[b].buffer.get();
      viewInfo.format = format;
      viewInfo.range = texels * texelBytes(format);
      VkBufferView view = VK_NULL_HANDLE;
      views_[b] = UniqueBufferView{};
      PSPLAT_VK_CHECK(vkCreateBufferView(ctx_.device(), &viewInfo, nullptr, &view));
      views_[b] = UniqueBufferView(ctx_.device(), view);
      views[b] = view;
      writes[b].pTexelBufferView = &views[b];
    }
    vkUpdateDescriptorSets(ctx_.device(), PSPLAT_CBINDING_COUNT, writes, 0, nullptr);
    descriptorsDirty_ = false;
  }
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_.get(), 0, 1, &set_, 0, nullptr);
  vkCmdPushConstants(cmd, layout_.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(params_), &params_);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, tilePipeline());
  for (std::uint32_t pass = 0; pass < passes_; ++pass) {
    if (pass > 0)
      computeBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                     VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    vkCmdDispatchBase(cmd, 0, 0, pass, (extent_.width + tileWidth_ - 1) / tileWidth_,
                      (extent_.height + tileHeight_ - 1) / tileHeight_, 1);  // gl_WorkGroupID.z = pass
  }
  computeBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {extent.width, extent.height, 1};
  vkCmdCopyBufferToImage(cmd, buffers_[PSPLAT_CBINDING_PIXELS].buffer.get(), target,
                         VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
}

void ComputeSplatRenderer::collectFrameStats(FrameStats& stats) const {
  stats.skippedEvaluations = 0;
  if (settings_.composite != Composite::Under) return;
  const auto* skipped = static_cast<const std::uint32_t*>(buffers_[PSPLAT_CBINDING_SKIPPED].mapped);
  const std::size_t pixels = std::size_t(extent_.width) * extent_.height;
  std::uint64_t sum = 0;
  for (std::size_t p = 0; p < pixels; ++p) sum += skipped[p];
  stats.skippedEvaluations = sum;
}

}  // namespace psplat

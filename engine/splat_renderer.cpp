#include "engine/splat_renderer.h"

#include <algorithm>
#include <chrono>

#include "engine/vk_check.h"
#include "core/draw_order.h"
#include "core/footprint.h"
#include "core/primitive.h"
#include "splat_frag_spv.h"
#include "splat_vert_spv.h"

namespace psplat {
SplatRenderer::SplatRenderer(Context& ctx, VkFormat colorFormat) : ctx_(ctx), format_(colorFormat) {
  VkDevice device = ctx_.device();
  vert_ = createShaderModule(ctx_, psplat_splat_vert_spv, sizeof(psplat_splat_vert_spv));
  frag_ = createShaderModule(ctx_, psplat_splat_frag_spv, sizeof(psplat_splat_frag_spv));

  VkDescriptorSetLayoutBinding bindings[3] = {
      {PSPLAT_BINDING_SPLATS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT, nullptr},
      {PSPLAT_BINDING_FOOTPRINT, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
      {PSPLAT_BINDING_SHAPES, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT, nullptr}};
  VkDescriptorSetLayoutCreateInfo setInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  setInfo.bindingCount = 3;
  setInfo.pBindings = bindings;
  VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
  PSPLAT_VK_CHECK(vkCreateDescriptorSetLayout(device, &setInfo, nullptr, &setLayout));
  setLayout_ = UniqueDescriptorSetLayout(device, setLayout);

  VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(gpu::FrameParams)};
  VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layoutInfo.setLayoutCount = 1;
  layoutInfo.pSetLayouts = &setLayout;
  layoutInfo.pushConstantRangeCount = 1;
  layoutInfo.pPushConstantRanges = &push;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  PSPLAT_VK_CHECK(vkCreatePipelineLayout(device, &layoutInfo, nullptr, &layout));
  layout_ = UniquePipelineLayout(device, layout);

  VkDescriptorPoolSize poolSize{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 3};
  VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  poolInfo.maxSets = 1;
  poolInfo.poolSizeCount = 1;
  poolInfo.pPoolSizes = &poolSize;
  VkDescriptorPool pool = VK_NULL_HANDLE;
  PSPLAT_VK_CHECK(vkCreateDescriptorPool(device, &poolInfo, nullptr, &pool));
  pool_ = UniqueDescriptorPool(device, pool);
  VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  alloc.descriptorPool = pool;
  alloc.descriptorSetCount = 1;
  alloc.pSetLayouts = &setLayout;
  PSPLAT_VK_CHECK(vkAllocateDescriptorSets(device, &alloc, &set_));
}

SplatRenderer::~SplatRenderer() {
  vkDeviceWaitIdle(ctx_.device());  // then the members destroy their objects
}

void SplatRenderer::ensureSplatCapacity(std::size_t count, bool shapes) {
  count = std::max<std::size_t>(count, 1);
  // Spheres need no shapes, but the binding is always written: one record stands in.
  const std::size_t shapeCount = shapes ? count : 1;
  if (count <= splatCapacity_ && shapeCount <= shapeCapacity_) return;
  vkDeviceWaitIdle(ctx_.device());
  descriptorsDirty_ = true;
  // Each old buffer goes before its successor is made (memory), and the capacity with it, so
  // that a failed creation leaves a renderer that allocates again rather than one that writes
  // into no buffer.
  if (count > splatCapacity_) {
    const std::size_t capacity = std::max(count, splatCapacity_ * 3 / 2);
    splats_ = Buffer{};
    splatCapacity_ = 0;
    splats_ = createHostBuffer(ctx_, capacity * sizeof(gpu::GpuSplat), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "splat buffer");
    splatCapacity_ = capacity;
  }
  if (shapeCount > shapeCapacity_) {
    const std::size_t capacity = std::max(shapeCount, shapeCapacity_ * 3 / 2);
    shapes_ = Buffer{};
    shapeCapacity_ = 0;
    shapes_ = createHostBuffer(ctx_, capacity * sizeof(gpu::GpuShape), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "shape buffer");
    shapeCapacity_ = capacity;
  }
}

void SplatRenderer::ensureFootprintTables(int entries) {
  if (entries == lutEntries_) return;
  vkDeviceWaitIdle(ctx_.device());
  descriptorsDirty_ = true;
  footprint_ = Buffer{};
  lutEntries_ = 0;
  footprint_ = createHostBuffer(ctx_, sizeof(float) * entries * PSPLAT_KERNEL_COUNT,
                                VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "footprint tables");
  float* out = static_cast<float*>(footprint_.mapped);
  for (KernelType type : {KernelType::Gaussian, KernelType::Cubic}) {
    const std::vector<double> table = footprintTable(type, entries);
    for (int i = 0; i < entries; ++i) out[std::size_t(type) * entries + i] = float(table[i]);
  }
  lutEntries_ = entries;
}

FrameStats SplatRenderer::prepare(const Scene& scene, const RenderSettings& settings) {
  const auto start = std::chrono::steady_clock::now();
  if (settings.lutEntries < 2) throw Error("the footprint table needs at least 2 entries");
  settings_ = settings;
  const DrawOrder order = prepareDrawOrder(scene, {settings.aa, settings.footprint, settings.kernel, settings.filterScale, settings.spheres},
                                           settings.composite, settings.showK, ctx_.maxPointSize());
  const View& view = order.frame.view;
  ellipsoids_ = order.frame.ellipsoids;

  ensureSplatCapacity(order.entries.size(), ellipsoids_);
  ensureFootprintTables(settings.lutEntries);
  auto* out = static_cast<gpu::GpuSplat*>(splats_.mapped);
  auto* shapes = static_cast<gpu::GpuShape*>(shapes_.mapped);
  runs_.clear();
  FrameStats stats;
  for (std::size_t n = 0; n < order.entries.size(); ++n) {
    const DrawOrderEntry& entry = order.entries[n];
    out[n] = gpuSplat(scene, entry.index, view);
    if (entry.atK)  // The paper's black line at depth k; white in X-ray mode, where black would add nothing.
      out[n].colorAlpha = glm::vec4(glm::vec3(settings.composite != Composite::Xray ? 0.0f : 1.0f), 1.0f);
    if (ellipsoids_) shapes[n] = gpuShape(scene, entry.index);
    const std::uint32_t path = entry.path == DrawPath::Point ? PSPLAT_PATH_POINT : PSPLAT_PATH_QUAD;
    (path == PSPLAT_PATH_POINT ? stats.pointPath : stats.quadPath)++;
    if (!runs_.empty() && runs_.back().path == path)
      runs_.back().count++;
    else
      runs_.push_back({path, std::uint32_t(n), 1});
  }

  params_ = frameParams(order.frame, settings.lutEntries);
  extent_ = {scene.image.width, scene.image.height};

  stats.splatsInput = scene.splats.size();
  stats.splatsDrawn = order.entries.size();
  stats.ellipsoids = ellipsoids_;
  stats.k = order.frame.k;
  stats.focalPx = view.focalPx;
  stats.prepareMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return stats;
}

VkPipeline SplatRenderer::pipeline(std::uint32_t path) {
  const std::uint32_t shape = ellipsoids_ ? PSPLAT_SHAPE_ELLIPSOID : PSPLAT_SHAPE_SPHERE;
  const auto key = std::make_tuple(std::uint32_t(settings_.kernel), std::uint32_t(settings_.aa),
                                   std::uint32_t(settings_.footprint), std::uint32_t(settings_.composite), path, shape);
  if (auto it = pipelines_.find(key); it != pipelines_.end()) return it->second.get();

  const std::uint32_t spec[5] = {std::uint32_t(settings_.kernel), std::uint32_t(settings_.aa),
                                 std::uint32_t(settings_.footprint), path, shape};
  const VkSpecializationMapEntry entries[5] = {{PSPLAT_SPEC_KERNEL, 0, 4},
                                               {PSPLAT_SPEC_AA, 4, 4},
                                               {PSPLAT_SPEC_FOOTPRINT, 8, 4},
                                               {PSPLAT_SPEC_PATH, 12, 4},
                                               {PSPLAT_SPEC_SHAPE, 16, 4}};
  VkSpecializationInfo specInfo{5, entries, sizeof(spec), spec};
  PipelineDesc desc;
  desc.layout = layout_.get();
  desc.vertex = vert_.get();
  desc.fragment = frag_.get();
  desc.specialization = &specInfo;
  desc.topology = path == PSPLAT_PATH_POINT ? VK_PRIMITIVE_TOPOLOGY_POINT_LIST : VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  desc.colorFormat = format_;
  desc.blend.blendEnable = VK_TRUE;
  // Premultiplied colour: over = src + (1 - src_alpha) dst; xray = src + dst; under (front to
  // back) = (1 - dst_alpha) src + dst.
  const VkBlendFactor dst = settings_.composite == Composite::Over ? VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA : VK_BLEND_FACTOR_ONE;
  const VkBlendFactor src = settings_.composite == Composite::Under ? VK_BLEND_FACTOR_ONE_MINUS_DST_ALPHA : VK_BLEND_FACTOR_ONE;
  desc.blend.srcColorBlendFactor = desc.blend.srcAlphaBlendFactor = src;
  desc.blend.dstColorBlendFactor = desc.blend.dstAlphaBlendFactor = dst;
  desc.blend.colorBlendOp = desc.blend.alphaBlendOp = VK_BLEND_OP_ADD;
  desc.blend.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
  return pipelines_.emplace(key, createGraphicsPipeline(ctx_, desc)).first->second.get();
}

void SplatRenderer::recordDraws(VkCommandBuffer cmd) {
  if (descriptorsDirty_) {
    // Every binding is written, always (lavapipe 22.3 crashes on an unwritten one).
    VkDescriptorBufferInfo splatInfo{splats_.buffer.get(), 0, VK_WHOLE_SIZE};
    VkDescriptorBufferInfo footprintInfo{footprint_.buffer.get(), 0, VK_WHOLE_SIZE};
    VkDescriptorBufferInfo shapeInfo{shapes_.buffer.get(), 0, VK_WHOLE_SIZE};
    VkWriteDescriptorSet writes[3] = {};
    for (int i = 0; i < 3; ++i) {
      writes[i].sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
      writes[i].dstSet = set_;
      writes[i].descriptorCount = 1;
      writes[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    }
    writes[0].dstBinding = PSPLAT_BINDING_SPLATS;
    writes[0].pBufferInfo = &splatInfo;
    writes[1].dstBinding = PSPLAT_BINDING_FOOTPRINT;
    writes[1].pBufferInfo = &footprintInfo;
    writes[2].dstBinding = PSPLAT_BINDING_SHAPES;
    writes[2].pBufferInfo = &shapeInfo;
    vkUpdateDescriptorSets(ctx_.device(), 3, writes, 0, nullptr);
    descriptorsDirty_ = false;
  }
  VkViewport viewport{0.0f, 0.0f, float(extent_.width), float(extent_.height), 0.0f, 1.0f};
  VkRect2D scissor{{0, 0}, extent_};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.get(), 0, 1, &set_, 0, nullptr);
  vkCmdPushConstants(cmd, layout_.get(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                     sizeof(params_), &params_);
  for (const Run& run : runs_) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline(run.path));
    if (run.path == PSPLAT_PATH_POINT)
      vkCmdDraw(cmd, run.count, 1, run.first, 0);
    else
      vkCmdDraw(cmd, 6, run.count, 0, run.first);
  }
}

void SplatRenderer::record(VkCommandBuffer cmd, VkImageView target, VkExtent2D extent, bool clear) {
  beginRendering(cmd, target, extent, clear);
  recordDraws(cmd);
  vkCmdEndRendering(cmd);
}

}  // namespace psplat

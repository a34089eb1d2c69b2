#include "engine/splat_layers.h"

#include <cstring>
#include <string>

#include "core/compute_shared.h"
#include "core/layers.h"
#include "engine/device_memory.h"
#include "engine/vk_check.h"
#include "model/error.h"
#include "splat_layers_frag_spv.h"
#include "splat_layers_vert_spv.h"

namespace psplat {
namespace {

constexpr VkFormat kSumsFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
constexpr VkFormat kStateFormat = VK_FORMAT_R32G32B32A32_UINT;
constexpr VkDeviceSize kTexel = 16;  // bytes a pixel in each image

UniqueRenderPass createLayersPass(const Context& ctx) {
  VkAttachmentDescription attachments[2] = {};
  const VkFormat formats[2] = {kSumsFormat, kStateFormat};
  for (int i = 0; i < 2; ++i) {
    attachments[i].format = formats[i];
    attachments[i].samples = VK_SAMPLE_COUNT_1_BIT;
    attachments[i].loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    attachments[i].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    attachments[i].stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    attachments[i].stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    attachments[i].initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    attachments[i].finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;  // the copy reads it there
  }
  // Each attachment is read (input) and written (colour) by the same fragments: GENERAL, and
  // the subpass's rasterization-order flag orders a pixel's fragments without barriers.
  const VkAttachmentReference refs[2] = {{0, VK_IMAGE_LAYOUT_GENERAL}, {1, VK_IMAGE_LAYOUT_GENERAL}};
  VkSubpassDescription subpass{};
  subpass.flags = VK_SUBPASS_DESCRIPTION_RASTERIZATION_ORDER_ATTACHMENT_COLOR_ACCESS_BIT_EXT;
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.inputAttachmentCount = 2;
  subpass.pInputAttachments = refs;
  subpass.colorAttachmentCount = 2;
  subpass.pColorAttachments = refs;
  const VkPipelineStageFlags attachmentStages =
      VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT;
  const VkAccessFlags attachmentAccess = VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT |
                                         VK_ACCESS_INPUT_ATTACHMENT_READ_BIT;
  // The last frame's copy out of the images, then this pass; this pass, then its copy.
  const VkSubpassDependency dependencies[2] = {
      {VK_SUBPASS_EXTERNAL, 0, VK_PIPELINE_STAGE_TRANSFER_BIT, attachmentStages, 0, attachmentAccess, 0},
      {0, VK_SUBPASS_EXTERNAL, attachmentStages, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT,
       VK_ACCESS_TRANSFER_READ_BIT, 0}};
  VkRenderPassCreateInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  info.attachmentCount = 2;
  info.pAttachments = attachments;
  info.subpassCount = 1;
  info.pSubpasses = &subpass;
  info.dependencyCount = 2;
  info.pDependencies = dependencies;
  VkRenderPass pass = VK_NULL_HANDLE;
  PSPLAT_VK_CHECK(ctx.vk().CreateRenderPass(ctx.device(), &info, ctx.allocationCallbacks(), &pass));
  return UniqueRenderPass(ctx, pass);
}

}  // namespace

RasterLayers::RasterLayers(Context& ctx, VkDescriptorSetLayout frameSet, std::uint32_t slots) : ctx_(ctx) {
  if (!ctx_.rasterOrderAttachments())
    throw Error("the raster backend draws the depth, normal and id layers with VK_EXT_rasterization_order_attachment_"
                "access, which device \"" + ctx_.deviceName() + "\" (or the host's device) does not enable; draw "
                "them with the compute backend (--backend compute, RenderSettings::backend = Backend::Compute)",
                Error::Kind::Unsupported);
  const VkDescriptorSetLayoutBinding bindings[3] = {
      {PSPLAT_BINDING_LAYER_SUMS, VK_DESCRIPTOR_TYPE_INPUT_ATTACHMENT, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
      {PSPLAT_BINDING_LAYER_STATE, VK_DESCRIPTOR_TYPE_INPUT_ATTACHMENT, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
      {PSPLAT_BINDING_LAYER_SPLATS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT, nullptr}};
  VkDescriptorSetLayoutCreateInfo setInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  setInfo.bindingCount = 3;
  setInfo.pBindings = bindings;
  VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
  PSPLAT_VK_CHECK(ctx_.vk().CreateDescriptorSetLayout(ctx_.device(), &setInfo, ctx_.allocationCallbacks(), &setLayout));
  setLayout_ = UniqueDescriptorSetLayout(ctx_, setLayout);

  const VkDescriptorSetLayout sets[2] = {frameSet, setLayout};
  const VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(gpu::FrameParams)};
  VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layoutInfo.setLayoutCount = 2;
  layoutInfo.pSetLayouts = sets;
  layoutInfo.pushConstantRangeCount = 1;
  layoutInfo.pPushConstantRanges = &push;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  PSPLAT_VK_CHECK(ctx_.vk().CreatePipelineLayout(ctx_.device(), &layoutInfo, ctx_.allocationCallbacks(), &layout));
  layout_ = UniquePipelineLayout(ctx_, layout);

  const VkDescriptorPoolSize sizes[2] = {{VK_DESCRIPTOR_TYPE_INPUT_ATTACHMENT, 2 * slots},
                                         {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, slots}};
  VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  poolInfo.maxSets = slots;
  poolInfo.poolSizeCount = 2;
  poolInfo.pPoolSizes = sizes;
  VkDescriptorPool pool = VK_NULL_HANDLE;
  PSPLAT_VK_CHECK(ctx_.vk().CreateDescriptorPool(ctx_.device(), &poolInfo, ctx_.allocationCallbacks(), &pool));
  pool_ = UniqueDescriptorPool(ctx_, pool);
  slots_.resize(slots);
  for (Slot& slot : slots_) {
    VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    alloc.descriptorPool = pool;
    alloc.descriptorSetCount = 1;
    alloc.pSetLayouts = &setLayout;
    PSPLAT_VK_CHECK(ctx_.vk().AllocateDescriptorSets(ctx_.device(), &alloc, &slot.set));
  }
  renderPass_ = createLayersPass(ctx_);
  vert_ = createShaderModule(ctx_, psplat_splat_layers_vert_spv, sizeof(psplat_splat_layers_vert_spv));
  frag_ = createShaderModule(ctx_, psplat_splat_layers_frag_spv, sizeof(psplat_splat_layers_frag_spv));
}

// What the layers pass holds once every frame slot has drawn a frame of `count` splats at
// `extent` (16 bytes a splat, 64 a pixel, per slot): a frame the device cannot hold is refused
// before anything grows, as the scene's own buffers are (device_memory.h).
void RasterLayers::requireMemory(std::size_t count, VkExtent2D extent) const {
  const std::uint64_t slots = slots_.size(), pixels = std::uint64_t(extent.width) * extent.height;
  const std::vector<BufferNeed> needs = {
      {"layer set-up buffers", slots * count * sizeof(glm::vec4), MemoryUse::HostWrite},
      {"depth, normal and id images", slots * 2 * kTexel * pixels, MemoryUse::DeviceOnly},
      {"their read-back buffers", slots * 2 * kTexel * pixels, MemoryUse::Readback}};
  MemoryRefusal refusal;
  refusal.what = "the raster backend's layers pass";  // its bytes are mostly the pixels': no figure a splat
  refusal.advice = "draw the layers at a smaller image size, with the compute backend, or not at all";
  requireDeviceMemory(ctx_, needs, refusal);
}

void RasterLayers::prepare(std::uint32_t index, const Scene& scene, const View& view, VkExtent2D extent) {
  Slot& slot = slots_[index];
  const std::size_t count = std::max<std::size_t>(scene.splats.size(), 1);
  if (count > slot.splatCapacity || slot.extent.width != extent.width || slot.extent.height != extent.height)
    requireMemory(std::max(count, slot.splatCapacity), extent);
  slot.recorded = false;
  bool dirty = false;
  if (count > slot.splatCapacity) {
    slot.splats = Buffer{};
    slot.splatCapacity = 0;
    slot.splats = createBuffer(ctx_, count * sizeof(glm::vec4), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::HostWrite,
                               "layer set-up buffer");
    slot.splatCapacity = count;
    dirty = true;
  }
  auto* out = static_cast<glm::vec4*>(slot.splats.mapped);
  for (std::size_t i = 0; i < scene.splats.size(); ++i)
    out[i] = glm::vec4(float(layerDepth(view, scene.splats[i].position)), glm::vec3(layerNormal(scene, i, view.eye)));
  slot.splats.flush(0, scene.splats.size() * sizeof(glm::vec4));
  if (slot.extent.width != extent.width || slot.extent.height != extent.height) {
    slot.framebuffer.reset();
    slot.sums = Image{};
    slot.state = Image{};
    slot.readback = Buffer{};
    slot.extent = {0, 0};
    const VkImageUsageFlags usage =
        VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_INPUT_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    slot.sums = createTargetImage(ctx_, kSumsFormat, extent, usage, VK_IMAGE_ASPECT_COLOR_BIT, "depth and normal layers");
    slot.state = createTargetImage(ctx_, kStateFormat, extent, usage, VK_IMAGE_ASPECT_COLOR_BIT, "id layer");
    slot.readback = createBuffer(ctx_, 2 * kTexel * extent.width * extent.height, VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                 MemoryUse::Readback, "layers read-back buffer");
    const VkImageView views[2] = {slot.sums.view.get(), slot.state.view.get()};
    VkFramebufferCreateInfo info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
    info.renderPass = renderPass_.get();
    info.attachmentCount = 2;
    info.pAttachments = views;
    info.width = extent.width;
    info.height = extent.height;
    info.layers = 1;
    VkFramebuffer framebuffer = VK_NULL_HANDLE;
    PSPLAT_VK_CHECK(ctx_.vk().CreateFramebuffer(ctx_.device(), &info, ctx_.allocationCallbacks(), &framebuffer));
    slot.framebuffer = UniqueFramebuffer(ctx_, framebuffer);
    slot.extent = extent;
    dirty = true;
  }
  if (dirty) writeSet(slot);
}

void RasterLayers::writeSet(Slot& slot) {
  const VkDescriptorImageInfo images[2] = {{VK_NULL_HANDLE, slot.sums.view.get(), VK_IMAGE_LAYOUT_GENERAL},
                                           {VK_NULL_HANDLE, slot.state.view.get(), VK_IMAGE_LAYOUT_GENERAL}};
  const VkDescriptorBufferInfo buffer{slot.splats.buffer.get(), 0, VK_WHOLE_SIZE};
  VkWriteDescriptorSet writes[3] = {};
  for (std::uint32_t i = 0; i < 3; ++i) {
    writes[i].sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
    writes[i].dstSet = slot.set;
    writes[i].dstBinding = i;  // PSPLAT_BINDING_LAYER_SUMS, _STATE, _SPLATS
    writes[i].descriptorCount = 1;
    writes[i].descriptorType = i < 2 ? VK_DESCRIPTOR_TYPE_INPUT_ATTACHMENT : VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    if (i < 2) writes[i].pImageInfo = &images[i];
    else writes[i].pBufferInfo = &buffer;
  }
  ctx_.vk().UpdateDescriptorSets(ctx_.device(), 3, writes, 0, nullptr);
}

VkPipeline RasterLayers::pipeline(const std::uint32_t (&spec)[7], Composite composite) {
  const std::uint32_t words[8] = {spec[0], spec[1], spec[2], spec[3], spec[4], spec[5], spec[6], std::uint32_t(composite)};
  const auto key = std::make_tuple(words[0], words[1], words[2], words[3], words[4], words[5], words[6], words[7]);
  if (auto it = pipelines_.find(key); it != pipelines_.end()) return it->second.get();
  const VkSpecializationMapEntry entries[8] = {{PSPLAT_SPEC_KERNEL, 0, 4},    {PSPLAT_SPEC_AA, 4, 4},
                                               {PSPLAT_SPEC_FOOTPRINT, 8, 4}, {PSPLAT_SPEC_PATH, 12, 4},
                                               {PSPLAT_SPEC_SHAPE, 16, 4},    {PSPLAT_SPEC_LANE_BITS, 20, 4},
                                               {PSPLAT_SPEC_SH_DEGREE, 24, 4}, {PSPLAT_SPEC_COMPOSITE, 28, 4}};
  const VkSpecializationInfo specInfo{8, entries, sizeof(words), words};
  PipelineDesc desc;
  desc.layout = layout_.get();
  desc.vertex = vert_.get();
  desc.fragment = frag_.get();
  desc.specialization = &specInfo;
  desc.topology = spec[3] == PSPLAT_PATH_POINT ? VK_PRIMITIVE_TOPOLOGY_POINT_LIST : VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  desc.renderPass = renderPass_.get();
  desc.colorAttachments = 2;
  desc.blendFlags = VK_PIPELINE_COLOR_BLEND_STATE_CREATE_RASTERIZATION_ORDER_ATTACHMENT_ACCESS_BIT_EXT;
  desc.blend.blendEnable = VK_FALSE;  // the fragment composites itself
  desc.blend.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT |
                              VK_COLOR_COMPONENT_A_BIT;
  return pipelines_.emplace(key, createGraphicsPipeline(ctx_, desc)).first->second.get();
}

void RasterLayers::record(VkCommandBuffer cmd, std::uint32_t index, VkDescriptorSet frameSet,
                          const gpu::FrameParams& params, const std::vector<DrawRun>& runs,
                          const std::vector<VkPipeline>& pipelines) {
  Slot& slot = slots_[index];
  VkClearValue clears[2] = {};
  clears[1].color.uint32[2] = kNoSplat;  // colour's alpha 0, best 0, no splat
  VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  begin.renderPass = renderPass_.get();
  begin.framebuffer = slot.framebuffer.get();
  begin.renderArea = {{0, 0}, slot.extent};
  begin.clearValueCount = 2;
  begin.pClearValues = clears;
  const VulkanFunctions& vk = ctx_.vk();
  vk.CmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
  const VkViewport viewport{0.0f, 0.0f, float(slot.extent.width), float(slot.extent.height), 0.0f, 1.0f};
  const VkRect2D scissor{{0, 0}, slot.extent};
  vk.CmdSetViewport(cmd, 0, 1, &viewport);
  vk.CmdSetScissor(cmd, 0, 1, &scissor);
  const VkDescriptorSet sets[2] = {frameSet, slot.set};
  vk.CmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.get(), 0, 2, sets, 0, nullptr);
  vk.CmdPushConstants(cmd, layout_.get(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(params),
                      &params);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    vk.CmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines[i]);
    if (runs[i].path == PSPLAT_PATH_POINT)
      vk.CmdDraw(cmd, runs[i].count, 1, runs[i].first, 0);
    else
      vk.CmdDraw(cmd, 6, runs[i].count, 0, runs[i].first);
  }
  vk.CmdEndRenderPass(cmd);
  const VkDeviceSize pixels = VkDeviceSize(slot.extent.width) * slot.extent.height;
  VkBufferImageCopy regions[2] = {};
  for (int i = 0; i < 2; ++i) {
    regions[i].bufferOffset = i * kTexel * pixels;
    regions[i].imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    regions[i].imageExtent = {slot.extent.width, slot.extent.height, 1};
  }
  vk.CmdCopyImageToBuffer(cmd, slot.sums.image.get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, slot.readback.buffer.get(), 1, &regions[0]);
  vk.CmdCopyImageToBuffer(cmd, slot.state.image.get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, slot.readback.buffer.get(), 1, &regions[1]);
  memoryBarrier(ctx_, cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                VK_ACCESS_2_HOST_READ_BIT);
  slot.recorded = true;
}

PixelLayers RasterLayers::read(std::uint32_t index) const {
  const Slot& slot = slots_[index];
  if (!slot.recorded)
    throw Error("readLayers was called before the layers pass was recorded; record the frame with record(), or call "
                "recordLayers(cmd) after the rendering that recordDraws drew in");
  slot.readback.invalidate();
  PixelLayers out;
  out.width = slot.extent.width;
  out.height = slot.extent.height;
  const std::size_t pixels = std::size_t(out.width) * out.height;
  const auto* sums = static_cast<const float*>(slot.readback.mapped);
  const auto* state = static_cast<const std::uint32_t*>(slot.readback.mapped) + 4 * pixels;
  out.depth.resize(pixels);
  out.normal.resize(3 * pixels);
  out.id.resize(pixels);
  for (std::size_t p = 0; p < pixels; ++p) {
    float alpha;
    std::memcpy(&alpha, &state[4 * p], sizeof(float));
    // Z = sum(depth a T) / sum(a T) in float32, as the compute backend's last pass divides.
    out.depth[p] = alpha > 0.0f ? sums[4 * p] / alpha : 0.0f;
    std::memcpy(&out.normal[3 * p], &sums[4 * p + 1], 3 * sizeof(float));
    out.id[p] = state[4 * p + 2];
  }
  return out;
}

LayerBuffer RasterLayers::buffer(std::uint32_t index) const {
  const Slot& slot = slots_[index];
  if (!slot.recorded) throw Error("recordLayerDepth was called before the layers pass was recorded; record the frame first");
  return {slot.readback.buffer.get(), 0u, std::uint32_t(4 * slot.extent.width * slot.extent.height), slot.extent};
}

std::uint64_t RasterLayers::deviceBytes() const {
  std::uint64_t bytes = 0;
  for (const Slot& slot : slots_)
    bytes += slot.splatCapacity * sizeof(glm::vec4) + 4 * kTexel * slot.extent.width * slot.extent.height;
  return bytes;
}

}  // namespace psplat

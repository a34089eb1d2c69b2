#include "engine/layer_depth.h"

#include "engine/vk_check.h"
#include "fill_vert_spv.h"
#include "layer_depth_frag_spv.h"
#include "model/error.h"

namespace psplat {

namespace {
struct Push {
  float depth[4];
  std::uint32_t shape[4];
};
}  // namespace

LayerDepthPass::LayerDepthPass(Context& ctx, std::uint32_t slots) : ctx_(ctx) {
  const VkDescriptorSetLayoutBinding binding{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
  VkDescriptorSetLayoutCreateInfo setInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  setInfo.bindingCount = 1;
  setInfo.pBindings = &binding;
  VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
  PSPLAT_VK_CHECK(ctx_.vk().CreateDescriptorSetLayout(ctx_.device(), &setInfo, ctx_.allocationCallbacks(), &setLayout));
  setLayout_ = UniqueDescriptorSetLayout(ctx_, setLayout);
  const VkPushConstantRange push{VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(Push)};
  VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layoutInfo.setLayoutCount = 1;
  layoutInfo.pSetLayouts = &setLayout;
  layoutInfo.pushConstantRangeCount = 1;
  layoutInfo.pPushConstantRanges = &push;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  PSPLAT_VK_CHECK(ctx_.vk().CreatePipelineLayout(ctx_.device(), &layoutInfo, ctx_.allocationCallbacks(), &layout));
  layout_ = UniquePipelineLayout(ctx_, layout);
  const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, slots};
  VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  poolInfo.maxSets = slots;
  poolInfo.poolSizeCount = 1;
  poolInfo.pPoolSizes = &size;
  VkDescriptorPool pool = VK_NULL_HANDLE;
  PSPLAT_VK_CHECK(ctx_.vk().CreateDescriptorPool(ctx_.device(), &poolInfo, ctx_.allocationCallbacks(), &pool));
  pool_ = UniqueDescriptorPool(ctx_, pool);
  sets_.resize(slots);
  for (VkDescriptorSet& set : sets_) {
    VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    alloc.descriptorPool = pool;
    alloc.descriptorSetCount = 1;
    alloc.pSetLayouts = &setLayout;
    PSPLAT_VK_CHECK(ctx_.vk().AllocateDescriptorSets(ctx_.device(), &alloc, &set));
  }
  vert_ = createShaderModule(ctx_, psplat_fill_vert_spv, sizeof(psplat_fill_vert_spv));
  frag_ = createShaderModule(ctx_, psplat_layer_depth_frag_spv, sizeof(psplat_layer_depth_frag_spv));
}

void LayerDepthPass::record(VkCommandBuffer cmd, std::uint32_t slot, const LayerBuffer& layers, const glm::dvec3& host,
                            VkImageView depth, VkFormat depthFormat) {
  if (depth == VK_NULL_HANDLE) throw Error("recordLayerDepth was given a null depth view");
  if (!isDepthFormat(depthFormat))
    throw Error("recordLayerDepth was given " + formatName(depthFormat) +
                ", which is not a depth format; use D16_UNORM, X8_D24_UNORM_PACK32, D32_SFLOAT or one with stencil");
  auto it = pipelines_.find(depthFormat);
  if (it == pipelines_.end()) {
    PipelineDesc desc;
    desc.layout = layout_.get();
    desc.vertex = vert_.get();
    desc.fragment = frag_.get();
    desc.colorAttachments = 0;
    desc.depthFormat = depthFormat;
    desc.depthCompare = VK_COMPARE_OP_ALWAYS;
    desc.depthWrite = true;
    it = pipelines_.emplace(depthFormat, createGraphicsPipeline(ctx_, desc)).first;
  }
  const VkDescriptorBufferInfo info{layers.buffer, 0, VK_WHOLE_SIZE};
  VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  write.dstSet = sets_[slot];
  write.dstBinding = 0;
  write.descriptorCount = 1;
  write.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
  write.pBufferInfo = &info;
  ctx_.vk().UpdateDescriptorSets(ctx_.device(), 1, &write, 0, nullptr);

  // The layers' writes (a copy or the tile pass) and the host's earlier depth writes, then this pass.
  memoryBarrier(ctx_, cmd,
                VK_PIPELINE_STAGE_2_COPY_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT |
                    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_SHADER_WRITE_BIT |
                    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT |
                    VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);
  VkRenderingAttachmentInfo attachment{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  attachment.imageView = depth;
  attachment.imageLayout = hasStencilAspect(depthFormat) ? VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL
                                                         : VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  attachment.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
  attachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
  rendering.renderArea = {{0, 0}, layers.extent};
  rendering.layerCount = 1;
  rendering.pDepthAttachment = &attachment;
  if (hasStencilAspect(depthFormat)) rendering.pStencilAttachment = &attachment;
  const VulkanFunctions& vk = ctx_.vk();
  vk.CmdBeginRendering(cmd, &rendering);
  const VkViewport viewport{0.0f, 0.0f, float(layers.extent.width), float(layers.extent.height), 0.0f, 1.0f};
  const VkRect2D scissor{{0, 0}, layers.extent};
  vk.CmdSetViewport(cmd, 0, 1, &viewport);
  vk.CmdSetScissor(cmd, 0, 1, &scissor);
  vk.CmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, it->second.get());
  vk.CmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.get(), 0, 1, &sets_[slot], 0, nullptr);
  // A conventional projection's depth grows with Z toward 1 at the far plane (a perspective's
  // depthOffset < 0, an orthographic's > 0); reverse-Z's shrinks toward 0.
  const double depthScale = host.x, depthOffset = host.y;
  const bool orthographic = host.z != 0.0;
  const bool grows = orthographic ? depthOffset > 0.0 : depthOffset < 0.0;
  const Push push{{float(depthScale), float(depthOffset), grows ? 1.0f : 0.0f, orthographic ? 1.0f : 0.0f},
                  {layers.extent.width, layers.format, layers.stateWord, 0u}};
  vk.CmdPushConstants(cmd, layout_.get(), VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(push), &push);
  vk.CmdDraw(cmd, 3, 1, 0, 0);
  vk.CmdEndRendering(cmd);
}

}  // namespace psplat

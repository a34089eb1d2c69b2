#include "engine/renderer_parts.h"

#include <map>

#include "engine/vk_check.h"
#include "model/error.h"

namespace psplat {

// A new field changes what a frame draws: add it to settingsWords or primitiveSettings.
static_assert(sizeof(RenderSettings) == 64, "RenderSettings changed: key frames on the new field");

PrimitiveSettings primitiveSettings(const RenderSettings& s) {
  return {s.aa, s.footprint, s.kernel, s.filterScale, s.spheres, std::uint32_t(s.shDegree)};
}

RenderSettings drawnSettings(const RenderSettings& settings, const Camera& camera) {
  RenderSettings drawn = settings;
  if (camera.projection == Projection::Orthographic) drawn.footprint = FootprintMode::Plane;
  return drawn;
}

std::array<std::uint64_t, 4> settingsWords(const RenderSettings& s) {
  return {std::uint64_t(std::uint32_t(s.lutEntries)), std::uint64_t(s.backend) | std::uint64_t(s.layers) << 32, std::uint64_t(std::uint32_t(s.tileSize)),
          std::uint64_t(std::uint32_t(s.binWidth)) | std::uint64_t(std::uint32_t(s.binPixels)) << 32};
}

FrameKey frameKey(const Scene& scene, const RenderSettings& settings, const Context& ctx, std::uint64_t revision,
                  const FrameCamera* camera) {
  const std::array<std::uint64_t, 4> words = settingsWords(settings);
  return FrameKey(scene, primitiveSettings(settings), settings.composite, settings.showK, ctx.maxPointSize(), words,
                  revision, camera);
}

std::uint64_t sceneContentHash(const Scene& scene) {
  const std::uint64_t words[6] = {hashBytes(scene.splats.data(), scene.splats.size() * sizeof(Splat)),
                                  hashBytes(scene.shapes.data(), scene.shapes.size() * sizeof(SplatShape)),
                                  scene.splats.size(), scene.shapes.size(), scene.shDegree,
                                  hashBytes(scene.sh.data(), scene.sh.size() * sizeof(float))};
  return hashBytes(words, sizeof words);
}

RendererOptions colourOnly(VkFormat colorFormat) {
  RendererOptions options;
  options.colorFormat = colorFormat;
  return options;
}

FrameDescriptors createFrameDescriptors(const Context& ctx, const std::vector<VkDescriptorSetLayoutBinding>& bindings,
                                        const VkPushConstantRange& push, std::uint32_t frames) {
  VkDevice device = ctx.device();
  FrameDescriptors d;
  VkDescriptorSetLayoutCreateInfo setInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  setInfo.bindingCount = std::uint32_t(bindings.size());
  setInfo.pBindings = bindings.data();
  VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
  PSPLAT_VK_CHECK(ctx.vk().CreateDescriptorSetLayout(device, &setInfo, ctx.allocationCallbacks(), &setLayout));
  d.setLayout = UniqueDescriptorSetLayout(ctx, setLayout);

  VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layoutInfo.setLayoutCount = 1;
  layoutInfo.pSetLayouts = &setLayout;
  layoutInfo.pushConstantRangeCount = 1;
  layoutInfo.pPushConstantRanges = &push;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  PSPLAT_VK_CHECK(ctx.vk().CreatePipelineLayout(device, &layoutInfo, ctx.allocationCallbacks(), &layout));
  d.layout = UniquePipelineLayout(ctx, layout);

  // The pool holds each frame's descriptors, by type.
  std::map<VkDescriptorType, std::uint32_t> perType;
  for (const VkDescriptorSetLayoutBinding& b : bindings) perType[b.descriptorType] += b.descriptorCount * frames;
  std::vector<VkDescriptorPoolSize> poolSizes;
  for (const auto& [type, count] : perType) poolSizes.push_back({type, count});
  VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  poolInfo.maxSets = frames;
  poolInfo.poolSizeCount = std::uint32_t(poolSizes.size());
  poolInfo.pPoolSizes = poolSizes.data();
  VkDescriptorPool pool = VK_NULL_HANDLE;
  PSPLAT_VK_CHECK(ctx.vk().CreateDescriptorPool(device, &poolInfo, ctx.allocationCallbacks(), &pool));
  d.pool = UniqueDescriptorPool(ctx, pool);

  const std::vector<VkDescriptorSetLayout> layouts(frames, setLayout);
  d.sets.resize(frames);
  VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  alloc.descriptorPool = pool;
  alloc.descriptorSetCount = frames;
  alloc.pSetLayouts = layouts.data();
  PSPLAT_VK_CHECK(ctx.vk().AllocateDescriptorSets(device, &alloc, d.sets.data()));
  return d;
}

void checkFrameIndex(std::uint32_t frameIndex, std::size_t framesInFlight) {
  if (frameIndex >= framesInFlight)
    throw Error("beginFrame(" + std::to_string(frameIndex) + ") on a renderer with " + std::to_string(framesInFlight) +
                " frames in flight; the frame index must be below that");
}

}  // namespace psplat

// A host that loads Vulkan through volk, owns its VMA allocator, is compiled with
// -fno-exceptions and draws with a jittered projection (a temporal anti-aliasing host), on
// psplat's public API alone (<psplat/psplat.h>):
// - volk opens the system loader; the program links no libvulkan, and psplat calls Vulkan
//   through volk's vkGetInstanceProcAddr (HostDevice::getInstanceProcAddr);
// - its device has psplat's features merged into its own chain (DeviceRequirements::mergeInto)
//   and psplat's optional VK_EXT_memory_budget where the device has it;
// - psplat allocates through the host's VmaAllocator (HostDevice::allocator; vma.cpp compiles
//   the implementation from the installed psplat/third_party/vk_mem_alloc.h);
// - kFrames frames in two frame slots, a command buffer and a fence each, the projection
//   jittered by a different sub-pixel offset (within +-0.5 px) every frame, the mesh and the
//   splats with the same matrix: the mesh first with depth writes, then psplat's splats in the
//   same dynamic-rendering pass (recordUpload outside it, recordDraws inside), depth-tested.
// The last frame is read back and checked: the splats hidden behind the near red quad, drawn
// over the background and in front of the far blue quad, and, with PSPLAT_VALIDATION=1 (the
// Khronos validation layer and a messenger of the host's), no validation message.
// Usage: psplat_volk_host   (exit 0 when the frame holds; 1 with a sentence per failure)
// PSPLAT_DEVICE=NAME: that device.
#include <cstdio>
#include <cstring>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <psplat/psplat.h>

#include "gpu.h"

namespace {

constexpr VkExtent2D kExtent{256, 192};
constexpr VkFormat kColorFormat = VK_FORMAT_R8G8B8A8_UNORM;
constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;
constexpr std::uint32_t kFramesInFlight = 2;
constexpr std::uint32_t kFrames = 6;

bool ok(const psplat::Status& status, const char* what) {
  if (status) return true;
  std::fprintf(stderr, "psplat %s: %s\n", what, status.message().c_str());
  return false;
}

// The Halton sequence's element `index` (>= 1) in `base`, in (0, 1): a TAA jitter pattern.
double halton(std::uint32_t index, std::uint32_t base) {
  double f = 1.0, r = 0.0;
  for (; index > 0; index /= base) {
    f /= base;
    r += f * double(index % base);
  }
  return r;
}

// The host's projection for `frame`: a Vulkan depth-0..1 perspective, y flipped, moved by a
// sub-pixel jitter in (-0.5, 0.5) px on each axis, a different one each frame.
glm::dmat4 jitteredProjection(std::uint32_t frame) {
  glm::dmat4 projection = glm::perspectiveRH_ZO(glm::radians(60.0), double(kExtent.width) / kExtent.height, 0.1, 100.0);
  projection[1][1] *= -1.0;
  const double jx = halton(frame + 1, 2) - 0.5, jy = halton(frame + 1, 3) - 0.5;
  return glm::translate(glm::dmat4(1.0), glm::dvec3(2.0 * jx / kExtent.width, 2.0 * jy / kExtent.height, 0.0)) *
         projection;
}

// A band of green splats at z = 0 across the whole width of the view, y from -3 to 3.
psplat::Scene splatBand() {
  psplat::Scene scene;
  scene.name = "volk host band";
  scene.spacing = 0.25;
  scene.kernel = {psplat::KernelType::Gaussian, 0.5};
  for (double y = -3.0; y <= 3.0; y += scene.spacing)
    for (double x = -10.0; x <= 10.0; x += scene.spacing) {
      psplat::Splat s;
      s.position = {x, y, 0.0};
      s.color = {0.0f, 1.0f, 0.0f};
      scene.splats.push_back(s);
    }
  return scene;
}

// The last frame's regions (as tests/install/check_frame.cpp checks examples/host's), away from
// the quads' edges and the band's soft edge by more than the jitter: the number that fail.
int checkFrame(const std::uint8_t* rgba) {
  struct Region {
    const char* meaning;
    std::uint32_t x0, x1, y0, y1;
    bool (*holds)(const std::uint8_t*);
  };
  const Region regions[] = {
      {"the near red mesh hides the splats", 4, 66, 64, 128,
       [](const std::uint8_t* p) { return p[0] >= 250 && p[1] <= 4 && p[2] <= 4; }},
      {"the splats show over the background", 82, 150, 64, 128,
       [](const std::uint8_t* p) { return p[1] >= 200 && p[0] <= 4 && p[2] <= 4; }},
      {"the splats show in front of the far blue mesh", 172, 252, 64, 128,
       [](const std::uint8_t* p) { return p[1] >= 200 && p[0] <= 4 && p[2] <= 40; }},
      {"the far blue mesh shows where no splat is", 172, 252, 4, 30,
       [](const std::uint8_t* p) { return p[2] >= 250 && p[0] <= 4 && p[1] <= 4; }},
      {"the background shows where no splat is", 82, 150, 4, 30,
       [](const std::uint8_t* p) { return p[0] <= 4 && p[1] <= 4 && p[2] <= 4; }},
  };
  int failures = 0;
  for (const Region& r : regions) {
    std::size_t bad = 0;
    for (std::uint32_t y = r.y0; y < r.y1; ++y)
      for (std::uint32_t x = r.x0; x < r.x1; ++x) {
        const std::uint8_t* p = rgba + 4 * (std::size_t(y) * kExtent.width + x);
        if (r.holds(p)) continue;
        if (bad++ == 0)
          std::fprintf(stderr, "pixel (%u, %u) is %d %d %d %d: %s\n", x, y, p[0], p[1], p[2], p[3], r.meaning);
      }
    if (bad) std::fprintf(stderr, "%zu pixels break '%s'\n", bad, r.meaning);
    failures += bad ? 1 : 0;
  }
  return failures;
}

struct Frames {
  VkCommandPool pool = VK_NULL_HANDLE;
  VkCommandBuffer cmds[kFramesInFlight]{};
  VkFence fences[kFramesInFlight]{};
  bool submitted[kFramesInFlight]{};
};

bool createFrames(const gpu::Device& d, Frames& f) {
  VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  poolInfo.queueFamilyIndex = d.family;
  if (!gpu::ok(vkCreateCommandPool(d.device, &poolInfo, nullptr, &f.pool), "vkCreateCommandPool")) return false;
  VkCommandBufferAllocateInfo allocInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  allocInfo.commandPool = f.pool;
  allocInfo.commandBufferCount = kFramesInFlight;
  if (!gpu::ok(vkAllocateCommandBuffers(d.device, &allocInfo, f.cmds), "vkAllocateCommandBuffers")) return false;
  for (VkFence& fence : f.fences) {
    VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    if (!gpu::ok(vkCreateFence(d.device, &fenceInfo, nullptr, &fence), "vkCreateFence")) return false;
  }
  return true;
}

void destroyFrames(const gpu::Device& d, Frames& f) {
  for (VkFence fence : f.fences)
    if (fence) vkDestroyFence(d.device, fence, nullptr);
  if (f.pool) vkDestroyCommandPool(d.device, f.pool, nullptr);
}

// Everything the host draws with, on its own device.
struct Scene {
  gpu::Image color, depth;
  gpu::Buffer vertices, readback;
  gpu::MeshPipeline mesh;
  Frames frames;
};

bool createScene(const gpu::Device& d, Scene& s) {
  // A red quad at z = 4 (nearer than the splats) on the left, a blue one at z = -5 (farther) on
  // the right.
  const gpu::Vertex mesh[12] = {
      {{-6, -5, 4}, {1, 0, 0}}, {{-2, -5, 4}, {1, 0, 0}}, {{-2, 5, 4}, {1, 0, 0}},
      {{-6, -5, 4}, {1, 0, 0}}, {{-2, 5, 4}, {1, 0, 0}},  {{-6, 5, 4}, {1, 0, 0}},
      {{3, -9, -5}, {0, 0, 1}}, {{15, -9, -5}, {0, 0, 1}}, {{15, 9, -5}, {0, 0, 1}},
      {{3, -9, -5}, {0, 0, 1}}, {{15, 9, -5}, {0, 0, 1}},  {{3, 9, -5}, {0, 0, 1}}};
  if (!gpu::createImage(d, kColorFormat, kExtent, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                        VK_IMAGE_ASPECT_COLOR_BIT, s.color) ||
      !gpu::createImage(d, kDepthFormat, kExtent, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, VK_IMAGE_ASPECT_DEPTH_BIT,
                        s.depth) ||
      !gpu::createMappedBuffer(d, sizeof(mesh), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, false, s.vertices) ||
      !gpu::createMappedBuffer(d, VkDeviceSize(kExtent.width) * kExtent.height * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                               true, s.readback) ||
      !gpu::createMeshPipeline(d, kColorFormat, kDepthFormat, s.mesh) || !createFrames(d, s.frames))
    return false;
  std::memcpy(s.vertices.mapped, mesh, sizeof(mesh));
  return vmaFlushAllocation(d.allocator, s.vertices.allocation, 0, VK_WHOLE_SIZE) == VK_SUCCESS;
}

void destroyScene(const gpu::Device& d, Scene& s) {
  destroyFrames(d, s.frames);
  gpu::destroy(d, s.mesh);
  gpu::destroy(d, s.readback);
  gpu::destroy(d, s.vertices);
  gpu::destroy(d, s.depth);
  gpu::destroy(d, s.color);
}

// One frame into `cmd`: psplat's upload, the host's pass (mesh, then splats), and on the last
// frame the copy of the colour image to the read-back buffer.
bool recordFrame(VkCommandBuffer cmd, const Scene& s, const glm::mat4& viewProjection, psplat::Renderer& splats,
                 bool last) {
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  if (!gpu::ok(vkBeginCommandBuffer(cmd, &begin), "vkBeginCommandBuffer") || !ok(splats.recordUpload(cmd), "recordUpload"))
    return false;
  // After the previous frame's writes (earlier in submission order), in any layout.
  gpu::imageBarrier(cmd, s.color.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                    VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                    VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                    VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                    VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT);
  gpu::imageBarrier(cmd, s.depth.image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                    VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);
  VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  color.imageView = s.color.view;
  color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  color.clearValue.color = {{0.0f, 0.0f, 0.0f, 1.0f}};
  VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  depth.imageView = s.depth.view;
  depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  depth.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  depth.clearValue.depthStencil = {1.0f, 0};
  VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
  rendering.renderArea = {{0, 0}, kExtent};
  rendering.layerCount = 1;
  rendering.colorAttachmentCount = 1;
  rendering.pColorAttachments = &color;
  rendering.pDepthAttachment = &depth;
  vkCmdBeginRendering(cmd, &rendering);
  const VkViewport viewport{0.0f, 0.0f, float(kExtent.width), float(kExtent.height), 0.0f, 1.0f};
  const VkRect2D scissor{{0, 0}, kExtent};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, s.mesh.pipeline);
  vkCmdPushConstants(cmd, s.mesh.layout, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(viewProjection), &viewProjection);
  const VkDeviceSize offset = 0;
  vkCmdBindVertexBuffers(cmd, 0, 1, &s.vertices.buffer, &offset);
  vkCmdDraw(cmd, 12, 1, 0, 0);
  const bool drawn = ok(splats.recordDraws(cmd), "recordDraws");
  vkCmdEndRendering(cmd);
  if (!drawn) return false;
  if (last) {
    gpu::imageBarrier(cmd, s.color.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                      VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                      VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {kExtent.width, kExtent.height, 1};
    vkCmdCopyImageToBuffer(cmd, s.color.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, s.readback.buffer, 1, &region);
    VkMemoryBarrier2 toHost{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
    toHost.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
    toHost.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
    toHost.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
    toHost.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.memoryBarrierCount = 1;
    dep.pMemoryBarriers = &toHost;
    vkCmdPipelineBarrier2(cmd, &dep);
  }
  return gpu::ok(vkEndCommandBuffer(cmd), "vkEndCommandBuffer");
}

// psplat on the host's device, loader and allocator; kFrames jittered frames; false on the
// first failure. The renderer and the engine go once every submission has completed.
bool drawFrames(const gpu::Device& d, Scene& s, const psplat::Scene& band) {
  psplat::HostDevice host{vkGetInstanceProcAddr, d.instance, d.physical, d.device, d.queue, d.family};
  host.allocator = d.allocator;
  host.memoryBudgetEnabled = d.memoryBudget;
  psplat::Result<psplat::Engine> engine = psplat::Engine::create(host);
  if (!ok(engine.status(), "Engine::create")) return false;
  psplat::RendererOptions options;
  options.colorFormat = kColorFormat;
  options.depthFormat = kDepthFormat;
  options.depthCompare = VK_COMPARE_OP_LESS_OR_EQUAL;
  options.framesInFlight = kFramesInFlight;
  psplat::Result<psplat::Renderer> splats = psplat::Renderer::create(*engine, options);
  if (!ok(splats.status(), "Renderer::create")) return false;
  const psplat::RenderSettings settings;
  if (!ok(splats->warmUp(settings), "warmUp") || !ok(splats->setScene(band), "setScene")) return false;
  std::printf("psplat on \"%s\" through volk, the host's VMA allocator (%llu bytes of device-local memory in it)\n",
              engine->deviceName().c_str(), static_cast<unsigned long long>(engine->memory().deviceLocalBytes));

  const glm::dmat4 view = glm::lookAtRH(glm::dvec3(0, 0, 10), glm::dvec3(0, 0, 0), glm::dvec3(0, 1, 0));
  Frames& f = s.frames;
  bool good = true;
  for (std::uint32_t frame = 0; frame < kFrames && good; ++frame) {
    const std::uint32_t slot = frame % kFramesInFlight;
    if (f.submitted[slot]) {  // the slot's last submission has completed before it is reused
      good = gpu::ok(vkWaitForFences(d.device, 1, &f.fences[slot], VK_TRUE, UINT64_MAX), "vkWaitForFences") &&
             gpu::ok(vkResetFences(d.device, 1, &f.fences[slot]), "vkResetFences");
      f.submitted[slot] = false;
      if (!good) break;
    }
    if (!(good = ok(splats->beginFrame(slot), "beginFrame"))) break;
    const glm::dmat4 projection = jitteredProjection(frame);
    const psplat::Result<psplat::FrameStats> stats = splats->prepare({view, projection, kExtent}, settings);
    good = ok(stats.status(), "prepare") && gpu::ok(vkResetCommandBuffer(f.cmds[slot], 0), "vkResetCommandBuffer") &&
           recordFrame(f.cmds[slot], s, glm::mat4(projection * view), *splats, frame + 1 == kFrames);
    if (!good) break;
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &f.cmds[slot];
    good = gpu::ok(vkQueueSubmit(d.queue, 1, &submit, f.fences[slot]), "vkQueueSubmit");
    f.submitted[slot] = good;
  }
  for (std::uint32_t slot = 0; slot < kFramesInFlight; ++slot)
    if (f.submitted[slot]) good = gpu::ok(vkWaitForFences(d.device, 1, &f.fences[slot], VK_TRUE, UINT64_MAX), "vkWaitForFences") && good;
  return good;
}

}  // namespace

int main() {
  gpu::Device d;
  Scene s;
  const psplat::Scene band = splatBand();  // outlives the renderer, which keeps it by reference
  int failures = 0;
  if (!d.create() || !createScene(d, s) || !drawFrames(d, s, band)) {
    failures = 1;
  } else if (vmaInvalidateAllocation(d.allocator, s.readback.allocation, 0, VK_WHOLE_SIZE) != VK_SUCCESS) {
    failures = 1;
  } else {
    failures = checkFrame(static_cast<const std::uint8_t*>(s.readback.mapped));
  }
  if (d.device) destroyScene(d, s);
  d.destroy();
  if (gpu::validationMessages() > 0) {
    std::fprintf(stderr, "the validation layer reported %d message(s)\n", gpu::validationMessages());
    ++failures;
  }
  std::printf("%u frames in %u slots, jittered: %s\n", kFrames, kFramesInFlight, failures ? "the last frame is wrong" : "last frame checked");
  return failures ? 1 : 0;
}

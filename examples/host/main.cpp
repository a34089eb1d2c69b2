// A host engine in miniature, on psplat's public API (<psplat/psplat.h>) alone: it creates its
// own Vulkan instance and device through libvulkan (vulkan_host.cpp; any device psplat accepts,
// lavapipe included), hands them to psplat with its loader's vkGetInstanceProcAddr
// (Engine::create), and draws frames in two frame slots: an opaque mesh with depth writes, then
// psplat's splats in the same dynamic-rendering pass, depth-tested against the mesh
// (Renderer::recordUpload outside the pass, recordDraws inside). It writes the last frame to a
// PNG and prints four pixels:
//   left    a near red quad in front of the band of splats: red, the splats hidden
//   middle  the splats over the black background: green
//   right   the splats in front of a far blue quad: green, the quad hidden (blue above and
//           below the band)
// Usage: psplat_host_example OUT.png     (exit 0 when the frame was written; 1 with a sentence)
// PSPLAT_VALIDATION=1: the Khronos validation layer is on, any message fails the run; PSPLAT_DEVICE=NAME: that device.
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <png.h>

#include <psplat/psplat.h>

#include "vulkan_host.h"

namespace {

constexpr VkExtent2D kExtent{256, 192};
constexpr VkFormat kColorFormat = VK_FORMAT_R8G8B8A8_UNORM;
constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;
constexpr std::uint32_t kFramesInFlight = 2;  // the host's frame slots: a command buffer and a fence each
constexpr std::uint32_t kFrames = 3;          // frames drawn; the last one is read back

// The host's errors are its own exceptions; psplat's come back as a Status.
void check(const psplat::Status& status, const char* what) {
  if (!status) throw std::runtime_error(std::string("psplat ") + what + ": " + status.message());
}

void writePng(const char* path, const std::uint8_t* rgba) {
  FILE* file = std::fopen(path, "wb");
  if (!file) throw std::runtime_error(std::string("cannot open ") + path + " for writing");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(file);
    throw std::runtime_error(std::string("libpng failed writing ") + path);
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, kExtent.width, kExtent.height, 8, PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (std::uint32_t y = 0; y < kExtent.height; ++y) png_write_row(png, rgba + std::size_t(y) * kExtent.width * 4);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fclose(file) != 0) throw std::runtime_error(std::string("cannot finish writing ") + path);
}

// The splat cloud: a band of green splats at z = 0, across the whole width of the view.
psplat::Scene splatPlane() {
  psplat::Scene scene;
  scene.name = "host example plane";
  scene.spacing = 0.25;
  scene.kernel = {psplat::KernelType::Gaussian, 0.5};
  for (double y = -3.0; y <= 3.0; y += scene.spacing)
    for (double x = -10.0; x <= 10.0; x += scene.spacing) {
      psplat::Splat s;
      s.position = {x, y, 0.0};
      s.color = {0.0f, 1.0f, 0.0f};
      s.alpha = 1.0f;
      scene.splats.push_back(s);
    }
  return scene;
}

// The host's opaque pass and psplat's splats in one dynamic-rendering pass.
void recordPass(VkCommandBuffer cmd, const host::Image& color, const host::Image& depth, const host::MeshPipeline& mesh,
                VkBuffer vertices, const glm::mat4& viewProjection, psplat::Renderer& splats) {
  check(splats.recordUpload(cmd), "recordUpload");  // outside rendering; a no-op when nothing changed
  // The images' last writes (the previous frame's, in submission order) before this frame's.
  host::imageBarrier(cmd, color.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                     VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                     VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                     VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                     VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT);
  host::imageBarrier(cmd, depth.image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                     VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                     VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                     VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);

  VkRenderingAttachmentInfo colorAttachment{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  colorAttachment.imageView = color.view;
  colorAttachment.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  colorAttachment.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  colorAttachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  colorAttachment.clearValue.color = {{0.0f, 0.0f, 0.0f, 1.0f}};
  VkRenderingAttachmentInfo depthAttachment{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  depthAttachment.imageView = depth.view;
  depthAttachment.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  depthAttachment.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  depthAttachment.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  depthAttachment.clearValue.depthStencil = {1.0f, 0};
  VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
  rendering.renderArea = {{0, 0}, kExtent};
  rendering.layerCount = 1;
  rendering.colorAttachmentCount = 1;
  rendering.pColorAttachments = &colorAttachment;
  rendering.pDepthAttachment = &depthAttachment;
  vkCmdBeginRendering(cmd, &rendering);
  const VkViewport viewport{0.0f, 0.0f, float(kExtent.width), float(kExtent.height), 0.0f, 1.0f};
  const VkRect2D scissor{{0, 0}, kExtent};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, mesh.pipeline);
  vkCmdPushConstants(cmd, mesh.layout, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(viewProjection), &viewProjection);
  const VkDeviceSize offset = 0;
  vkCmdBindVertexBuffers(cmd, 0, 1, &vertices, &offset);
  vkCmdDraw(cmd, 12, 1, 0, 0);
  check(splats.recordDraws(cmd), "recordDraws");  // sets its own pipelines, viewport, scissor and push constants
  vkCmdEndRendering(cmd);
}

void run(const char* outPath) {
  host::Device d;
  // The host's camera: a right-handed look-at and a Vulkan depth-0..1 perspective, y flipped
  // for Vulkan's framebuffer, exactly what it draws its own mesh with.
  const glm::dmat4 view = glm::lookAtRH(glm::dvec3(0, 0, 10), glm::dvec3(0, 0, 0), glm::dvec3(0, 1, 0));
  glm::dmat4 projection = glm::perspectiveRH_ZO(glm::radians(60.0), double(kExtent.width) / kExtent.height, 0.1, 100.0);
  projection[1][1] *= -1.0;
  const glm::mat4 viewProjection = glm::mat4(projection * view);

  // The mesh: a red quad at z = 4 (nearer than the splats) on the left, a blue one at z = -5
  // (farther) on the right.
  const host::Vertex mesh[12] = {
      {{-6, -5, 4}, {1, 0, 0}}, {{-2, -5, 4}, {1, 0, 0}}, {{-2, 5, 4}, {1, 0, 0}},
      {{-6, -5, 4}, {1, 0, 0}}, {{-2, 5, 4}, {1, 0, 0}},  {{-6, 5, 4}, {1, 0, 0}},
      {{3, -9, -5}, {0, 0, 1}}, {{15, -9, -5}, {0, 0, 1}}, {{15, 9, -5}, {0, 0, 1}},
      {{3, -9, -5}, {0, 0, 1}}, {{15, 9, -5}, {0, 0, 1}},  {{3, 9, -5}, {0, 0, 1}}};
  host::Image color = host::createImage(d, kColorFormat, kExtent,
                                        VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                        VK_IMAGE_ASPECT_COLOR_BIT);
  host::Image depth = host::createImage(d, kDepthFormat, kExtent, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                                        VK_IMAGE_ASPECT_DEPTH_BIT);
  host::Buffer vertices = host::createHostBuffer(d, sizeof(mesh), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
  std::memcpy(vertices.mapped, mesh, sizeof(mesh));
  host::Buffer readback =
      host::createHostBuffer(d, VkDeviceSize(kExtent.width) * kExtent.height * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
  host::MeshPipeline meshPipeline = host::createMeshPipeline(d, kColorFormat, kDepthFormat);
  VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  poolInfo.queueFamilyIndex = d.family;
  VkCommandPool pool = VK_NULL_HANDLE;
  host::check(vkCreateCommandPool(d.device, &poolInfo, nullptr, &pool), "vkCreateCommandPool");
  VkCommandBufferAllocateInfo allocInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  allocInfo.commandPool = pool;
  allocInfo.commandBufferCount = kFramesInFlight;
  VkCommandBuffer cmds[kFramesInFlight]{};
  host::check(vkAllocateCommandBuffers(d.device, &allocInfo, cmds), "vkAllocateCommandBuffers");
  VkFence fences[kFramesInFlight]{};
  bool submitted[kFramesInFlight]{};
  for (VkFence& fence : fences) {
    VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    host::check(vkCreateFence(d.device, &fenceInfo, nullptr, &fence), "vkCreateFence");
  }

  const psplat::Scene scene = splatPlane();  // outlives the renderer, which keeps it by reference
  {
    // psplat on the host's device, through the host's loader: it owns nothing of the host's and
    // destroys none of it.
    psplat::HostDevice hostDevice{vkGetInstanceProcAddr, d.instance, d.physical, d.device, d.queue, d.family};
    psplat::Result<psplat::Engine> engine = psplat::Engine::create(hostDevice);
    check(engine.status(), "Engine::create");
    psplat::RendererOptions options;
    options.colorFormat = kColorFormat;
    options.depthFormat = kDepthFormat;
    options.depthCompare = VK_COMPARE_OP_LESS_OR_EQUAL;  // the host's depth grows away from the eye
    options.framesInFlight = kFramesInFlight;
    psplat::Result<psplat::Renderer> splats = psplat::Renderer::create(*engine, options);
    check(splats.status(), "Renderer::create");
    const psplat::RenderSettings settings;        // the paper's anti-aliasing, Gaussian kernel
    check(splats->warmUp(settings), "warmUp");    // every pipeline now, none while recording
    check(splats->setScene(scene), "setScene");   // uploaded in the first recorded frame

    for (std::uint32_t frame = 0; frame < kFrames; ++frame) {
      const std::uint32_t slot = frame % kFramesInFlight;
      if (submitted[slot]) {  // the slot's last submission is done before it is reused
        host::check(vkWaitForFences(d.device, 1, &fences[slot], VK_TRUE, UINT64_MAX), "vkWaitForFences");
        host::check(vkResetFences(d.device, 1, &fences[slot]), "vkResetFences");
      }
      check(splats->beginFrame(slot), "beginFrame");
      psplat::Result<psplat::FrameStats> stats = splats->prepare({view, projection, kExtent}, settings);
      check(stats.status(), "prepare");
      if (frame == 0)
        std::printf("psplat drew %zu of %zu splats on \"%s\" (k = %.2f, focal length %.2f px)\n", stats->splatsDrawn,
                    stats->splatsInput, engine->deviceName().c_str(), stats->k, stats->focalPx);

      VkCommandBuffer cmd = cmds[slot];
      host::check(vkResetCommandBuffer(cmd, 0), "vkResetCommandBuffer");
      VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
      begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
      host::check(vkBeginCommandBuffer(cmd, &begin), "vkBeginCommandBuffer");
      recordPass(cmd, color, depth, meshPipeline, vertices.buffer, viewProjection, *splats);
      if (frame + 1 == kFrames) host::recordReadback(cmd, color.image, kExtent, readback.buffer);
      host::check(vkEndCommandBuffer(cmd), "vkEndCommandBuffer");
      VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
      submit.commandBufferCount = 1;
      submit.pCommandBuffers = &cmd;
      host::check(vkQueueSubmit(d.queue, 1, &submit, fences[slot]), "vkQueueSubmit");
      submitted[slot] = true;
    }
    // The host waits for its own fences; psplat waited for nothing, and is destroyed after.
    for (std::uint32_t slot = 0; slot < kFramesInFlight; ++slot)
      if (submitted[slot])
        host::check(vkWaitForFences(d.device, 1, &fences[slot], VK_TRUE, UINT64_MAX), "vkWaitForFences");
  }  // the renderer, then the engine, go before the host's objects

  const auto* pixels = static_cast<const std::uint8_t*>(readback.mapped);
  writePng(outPath, pixels);
  const struct {
    const char* name;
    std::uint32_t x, y;
  } probes[4] = {{"left", 30, 96}, {"middle", 118, 96}, {"right", 210, 96}, {"right, above the band", 210, 20}};
  for (const auto& p : probes) {
    const std::uint8_t* px = pixels + (std::size_t(p.y) * kExtent.width + p.x) * 4;
    std::printf("%s (%u, %u): %u %u %u %u\n", p.name, p.x, p.y, px[0], px[1], px[2], px[3]);
  }
  std::printf("wrote %s\n", outPath);

  for (VkFence fence : fences) vkDestroyFence(d.device, fence, nullptr);
  vkDestroyCommandPool(d.device, pool, nullptr);
  host::destroy(d, meshPipeline);
  host::destroy(d, readback);
  host::destroy(d, vertices);
  host::destroy(d, depth);
  host::destroy(d, color);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT.png\n", argv[0]);
    return 2;
  }
  try {
    run(argv[1]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "host: %s\n", e.what());
    return 1;
  }
  if (host::validationMessages() > 0) {
    std::fprintf(stderr, "the validation layer reported %d message(s)\n", host::validationMessages());
    return 1;
  }
  return 0;
}

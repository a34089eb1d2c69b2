// A program that links psplat::engine alone and includes only <psplat/psplat.h>: a headless
// engine (psplat's own instance and device, Engine::createHeadless), a Renderer, and one green
// splat drawn into a 64x64 image of its own, read back and checked. It calls Vulkan only through
// the loader the engine hands it (Engine::handles().getInstanceProcAddr), loading the few
// functions it needs itself: like psplat, it does not link libvulkan. The device and validation
// come from the environment as for the psplat program (PSPLAT_DEVICE=NAME, PSPLAT_VALIDATION=1;
// a validation message fails the check). Exit 0 when the frame holds: the splat's centre green,
// its surroundings and the corners transparent black; 1 otherwise, with a sentence.
// The same file is the program of the sub-project consumers (tests/install/add_subdirectory,
// tests/install/fetch_content).
#define VK_NO_PROTOTYPES  // no Vulkan prototypes: every call goes through a loaded pointer
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <psplat/psplat.h>

namespace {

constexpr VkFormat kFormat = VK_FORMAT_R8G8B8A8_UNORM;
constexpr VkExtent2D kExtent{64, 64};

// The Vulkan functions this program calls, loaded through the engine's vkGetInstanceProcAddr.
#define EXAMPLE_INSTANCE_FUNCTIONS(X) X(GetDeviceProcAddr) X(GetPhysicalDeviceMemoryProperties)
#define EXAMPLE_DEVICE_FUNCTIONS(X)                                                                  \
  X(CreateImage) X(DestroyImage) X(GetImageMemoryRequirements) X(BindImageMemory) X(CreateImageView) \
  X(DestroyImageView) X(CreateBuffer) X(DestroyBuffer) X(GetBufferMemoryRequirements)                \
  X(BindBufferMemory) X(AllocateMemory) X(FreeMemory) X(MapMemory) X(CreateCommandPool)               \
  X(DestroyCommandPool) X(AllocateCommandBuffers) X(BeginCommandBuffer) X(EndCommandBuffer)           \
  X(CmdPipelineBarrier2) X(CmdCopyImageToBuffer) X(CreateFence) X(DestroyFence) X(QueueSubmit)       \
  X(WaitForFences)

struct Vk {
#define EXAMPLE_DECLARE(name) PFN_vk##name name = nullptr;
  EXAMPLE_INSTANCE_FUNCTIONS(EXAMPLE_DECLARE)
  EXAMPLE_DEVICE_FUNCTIONS(EXAMPLE_DECLARE)
#undef EXAMPLE_DECLARE

  // False with a sentence on stderr when a function is missing.
  bool load(const psplat::HostDevice& h) {
    bool ok = true;
    auto found = [&](void (*fn)(), const char* name) {
      if (!fn) std::fprintf(stderr, "the Vulkan loader has no %s\n", name);
      ok = ok && fn;
    };
#define EXAMPLE_LOAD_INSTANCE(name) \
  name = reinterpret_cast<PFN_vk##name>(h.getInstanceProcAddr(h.instance, "vk" #name)); found(PFN_vkVoidFunction(name), "vk" #name);
    EXAMPLE_INSTANCE_FUNCTIONS(EXAMPLE_LOAD_INSTANCE)
#undef EXAMPLE_LOAD_INSTANCE
    if (!ok) return false;
#define EXAMPLE_LOAD_DEVICE(name) \
  name = reinterpret_cast<PFN_vk##name>(GetDeviceProcAddr(h.device, "vk" #name)); found(PFN_vkVoidFunction(name), "vk" #name);
    EXAMPLE_DEVICE_FUNCTIONS(EXAMPLE_LOAD_DEVICE)
#undef EXAMPLE_LOAD_DEVICE
    return ok;
  }
};

// False with a sentence naming the call when it failed.
bool succeeded(VkResult result, const char* call) {
  if (result == VK_SUCCESS) return true;
  std::fprintf(stderr, "%s failed with VkResult %d\n", call, int(result));
  return false;
}

// The program's own Vulkan objects: the target image, the read-back buffer, a command buffer and
// a fence, destroyed (on the engine's device, before the engine) when this goes.
struct Frame {
  const Vk& vk;
  psplat::HostDevice h;
  VkImage image = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory imageMemory = VK_NULL_HANDLE, bufferMemory = VK_NULL_HANDLE;
  void* mapped = nullptr;
  VkCommandPool pool = VK_NULL_HANDLE;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  VkFence fence = VK_NULL_HANDLE;

  ~Frame() {
    if (fence) vk.DestroyFence(h.device, fence, nullptr);
    if (pool) vk.DestroyCommandPool(h.device, pool, nullptr);
    if (view) vk.DestroyImageView(h.device, view, nullptr);
    if (image) vk.DestroyImage(h.device, image, nullptr);
    if (buffer) vk.DestroyBuffer(h.device, buffer, nullptr);
    if (imageMemory) vk.FreeMemory(h.device, imageMemory, nullptr);
    if (bufferMemory) vk.FreeMemory(h.device, bufferMemory, nullptr);
  }

  // Memory of one of `bits`' types with `flags`, or false with a sentence.
  bool allocate(const VkMemoryRequirements& req, VkMemoryPropertyFlags flags, VkDeviceMemory& memory) {
    VkPhysicalDeviceMemoryProperties props;
    vk.GetPhysicalDeviceMemoryProperties(h.physicalDevice, &props);
    for (std::uint32_t i = 0; i < props.memoryTypeCount; ++i)
      if ((req.memoryTypeBits & (1u << i)) && (props.memoryTypes[i].propertyFlags & flags) == flags) {
        VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
        info.allocationSize = req.size;
        info.memoryTypeIndex = i;
        return succeeded(vk.AllocateMemory(h.device, &info, nullptr, &memory), "vkAllocateMemory");
      }
    std::fprintf(stderr, "the device has no memory type with properties %u for the frame\n", unsigned(flags));
    return false;
  }

  bool create() {
    VkImageCreateInfo imageInfo{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    imageInfo.imageType = VK_IMAGE_TYPE_2D;
    imageInfo.format = kFormat;
    imageInfo.extent = {kExtent.width, kExtent.height, 1};
    imageInfo.mipLevels = imageInfo.arrayLayers = 1;
    imageInfo.samples = VK_SAMPLE_COUNT_1_BIT;
    imageInfo.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    if (!succeeded(vk.CreateImage(h.device, &imageInfo, nullptr, &image), "vkCreateImage")) return false;
    VkMemoryRequirements req;
    vk.GetImageMemoryRequirements(h.device, image, &req);
    if (!allocate(req, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, imageMemory) ||
        !succeeded(vk.BindImageMemory(h.device, image, imageMemory, 0), "vkBindImageMemory"))
      return false;
    VkImageViewCreateInfo viewInfo{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    viewInfo.image = image;
    viewInfo.viewType = VK_IMAGE_VIEW_TYPE_2D;
    viewInfo.format = kFormat;
    viewInfo.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    if (!succeeded(vk.CreateImageView(h.device, &viewInfo, nullptr, &view), "vkCreateImageView")) return false;

    VkBufferCreateInfo bufferInfo{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    bufferInfo.size = VkDeviceSize(kExtent.width) * kExtent.height * 4;
    bufferInfo.usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    if (!succeeded(vk.CreateBuffer(h.device, &bufferInfo, nullptr, &buffer), "vkCreateBuffer")) return false;
    vk.GetBufferMemoryRequirements(h.device, buffer, &req);
    if (!allocate(req, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT, bufferMemory) ||
        !succeeded(vk.BindBufferMemory(h.device, buffer, bufferMemory, 0), "vkBindBufferMemory") ||
        !succeeded(vk.MapMemory(h.device, bufferMemory, 0, VK_WHOLE_SIZE, 0, &mapped), "vkMapMemory"))
      return false;

    VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    poolInfo.queueFamilyIndex = h.queueFamily;
    if (!succeeded(vk.CreateCommandPool(h.device, &poolInfo, nullptr, &pool), "vkCreateCommandPool")) return false;
    VkCommandBufferAllocateInfo allocInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    allocInfo.commandPool = pool;
    allocInfo.commandBufferCount = 1;
    if (!succeeded(vk.AllocateCommandBuffers(h.device, &allocInfo, &cmd), "vkAllocateCommandBuffers")) return false;
    VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    return succeeded(vk.CreateFence(h.device, &fenceInfo, nullptr, &fence), "vkCreateFence");
  }

  void barrier(VkImageLayout from, VkImageLayout to, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
               VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) {
    VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    b.srcStageMask = srcStage;
    b.srcAccessMask = srcAccess;
    b.dstStageMask = dstStage;
    b.dstAccessMask = dstAccess;
    b.oldLayout = from;
    b.newLayout = to;
    b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = image;
    b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.imageMemoryBarrierCount = 1;
    dep.pImageMemoryBarriers = &b;
    vk.CmdPipelineBarrier2(cmd, &dep);
  }

  // After psplat's record(): the image to the read-back buffer, visible to the host.
  void recordReadback() {
    barrier(VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
            VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
            VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {kExtent.width, kExtent.height, 1};
    vk.CmdCopyImageToBuffer(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer, 1, &region);
    VkMemoryBarrier2 toHost{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
    toHost.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
    toHost.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
    toHost.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
    toHost.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.memoryBarrierCount = 1;
    dep.pMemoryBarriers = &toHost;
    vk.CmdPipelineBarrier2(cmd, &dep);
  }
};

// One splat at the origin seen from 10 units away (the scene's default camera): about 5.5
// pixels in radius, centred between pixels (31, 31) and (32, 32).
psplat::Scene oneSplat() {
  psplat::Scene scene;
  scene.name = "one splat";
  scene.image = {kExtent.width, kExtent.height};
  scene.kernel.radius = 1.0;
  psplat::Splat splat;
  splat.color = {0.0f, 1.0f, 0.0f};
  scene.splats.push_back(splat);
  return scene;
}

// The frame's failures, each printed; 0 when it holds.
int checkFrame(const std::uint8_t* rgba) {
  int failures = 0;
  auto check = [&](std::uint32_t x, std::uint32_t y, bool (*holds)(const std::uint8_t*), const char* meaning) {
    const std::uint8_t* p = rgba + 4 * (std::size_t(y) * kExtent.width + x);
    if (holds(p)) return;
    std::fprintf(stderr, "pixel (%u, %u) is %d %d %d %d: %s\n", x, y, p[0], p[1], p[2], p[3], meaning);
    ++failures;
  };
  auto green = [](const std::uint8_t* p) { return p[0] == 0 && p[1] >= 200 && p[2] == 0 && p[3] >= 200; };
  auto empty = [](const std::uint8_t* p) { return p[0] == 0 && p[1] == 0 && p[2] == 0 && p[3] == 0; };
  for (std::uint32_t y = 31; y <= 32; ++y)
    for (std::uint32_t x = 31; x <= 32; ++x) check(x, y, green, "the splat's centre must be green");
  const std::uint32_t outside[][2] = {{0, 0}, {63, 0}, {0, 63}, {63, 63}, {20, 32}, {44, 32}, {32, 20}, {32, 44}};
  for (const auto& xy : outside) check(xy[0], xy[1], empty, "beyond the splat's radius the frame must stay transparent black");
  return failures;
}

int fail(const psplat::Status& status) {
  std::fprintf(stderr, "psplat: %s\n", status.message().c_str());
  return 1;
}

}  // namespace

int main() {
  psplat::HeadlessOptions options;
  if (const char* device = std::getenv("PSPLAT_DEVICE")) options.deviceName = device;
  const char* validation = std::getenv("PSPLAT_VALIDATION");
  options.validation = validation && std::string(validation) == "1";
  psplat::Result<psplat::Engine> engine = psplat::Engine::createHeadless(options);
  if (!engine) return fail(engine.status());
  const psplat::HostDevice h = engine->handles();
  Vk vk;
  if (!vk.load(h)) return 1;

  const psplat::Scene scene = oneSplat();  // outlives the renderer, which keeps it by reference
  int failures = 0;
  psplat::FrameStats stats;
  {
    Frame frame{vk, h};
    if (!frame.create()) return 1;
    psplat::RendererOptions rendererOptions;
    rendererOptions.colorFormat = kFormat;
    rendererOptions.framesInFlight = 1;
    psplat::Result<psplat::Renderer> renderer = psplat::Renderer::create(*engine, rendererOptions);
    if (!renderer) return fail(renderer.status());
    if (psplat::Status s = renderer->setScene(scene); !s) return fail(s);
    if (psplat::Status s = renderer->beginFrame(0); !s) return fail(s);
    psplat::Result<psplat::FrameStats> prepared = renderer->prepare(psplat::RenderSettings{});  // the scene's camera
    if (!prepared) return fail(prepared.status());
    stats = *prepared;

    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    if (!succeeded(vk.BeginCommandBuffer(frame.cmd, &begin), "vkBeginCommandBuffer")) return 1;
    frame.barrier(VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_NONE,
                  VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                  VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT);
    if (psplat::Status s = renderer->record(frame.cmd, {frame.image, frame.view, kExtent, VK_NULL_HANDLE, true}); !s)
      return fail(s);
    frame.recordReadback();
    if (!succeeded(vk.EndCommandBuffer(frame.cmd), "vkEndCommandBuffer")) return 1;
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &frame.cmd;
    if (!succeeded(vk.QueueSubmit(h.queue, 1, &submit, frame.fence), "vkQueueSubmit") ||
        !succeeded(vk.WaitForFences(h.device, 1, &frame.fence, VK_TRUE, UINT64_MAX), "vkWaitForFences"))
      return 1;
    failures += checkFrame(static_cast<const std::uint8_t*>(frame.mapped));
  }  // the renderer, then the frame's objects, once the fence has signalled; the engine last

  if (stats.splatsDrawn != 1) {
    std::fprintf(stderr, "the renderer drew %zu splats, not the scene's one\n", stats.splatsDrawn);
    ++failures;
  }
  for (const std::string& message : engine->validationMessages()) {
    std::fprintf(stderr, "validation: %s\n", message.c_str());
    ++failures;
  }
  std::printf("%s: one splat drawn, %s\n", engine->deviceName().c_str(), failures ? "the frame is wrong" : "frame checked");
  return failures ? 1 : 0;
}

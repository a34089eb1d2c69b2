// psplat/psplat.h as a host uses it: requirements as data, an Engine over the host's device and
// loader, one Renderer interface for both backends, statuses instead of exceptions, splats
// uploaded once and edits told with update(), a target of another extent refused, movable
// handles, and a Vulkan failure injected at every checked call returning a status and leaking
// nothing. Lavapipe, validation on (RenderTest checks the layer said nothing).
#include <psplat/psplat.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "app/api_errors.h"
#include "app/headless.h"
#include "engine/commands.h"
#include "engine/api_access.h"
#include "engine/vk_check.h"
#include "engine_fixture.h"
#include "model/error.h"

namespace psplat::test {
namespace {

// The host's objects as a host passes them: the test's own device, the system loader's
// vkGetInstanceProcAddr (the test links libvulkan, as a host may).
psplat::HostDevice hostObjects(const HostDevice& device) {
  psplat::HostDevice h;
  h.getInstanceProcAddr = vkGetInstanceProcAddr;
  h.instance = sharedContext().instance();
  h.physicalDevice = sharedContext().physicalDevice();
  h.device = device.device();
  h.queue = device.queue();
  h.queueFamily = device.queueFamily();
  return h;
}

Scene smallScene(int count) {
  Scene scene = axisScene(32, 24);
  for (int i = 0; i < count; ++i) {
    Splat s;
    s.position = {-1.0 + 2.0 * i / std::max(count - 1, 1), 0.3 * (i % 3 - 1), 4.0 + 0.1 * i};
    s.color = {1.0f, 0.5f, 0.25f};
    s.alpha = 0.6f;
    scene.splats.push_back(s);
  }
  scene.kernel.radius = 0.3;
  return scene;
}

// One frame drawn by `renderer` into a fresh target on `ctx`, read back.
ImageData drawFrame(Context& ctx, Renderer& renderer, const Scene& scene) {
  HeadlessTarget target(ctx, TargetFormat::Rgba32f, {scene.image.width, scene.image.height});
  target.draw(renderer);
  return target.readback();
}

double maxDifference(const ImageData& a, const ImageData& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < a.rgba.size(); ++i) d = std::max(d, double(std::abs(a.rgba[i] - b.rgba[i])));
  return d;
}

RendererOptions optionsFor(Backend backend) {
  RendererOptions o;
  o.colorFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
  o.backend = backend;
  o.framesInFlight = 1;
  return o;
}

TEST(PublicApi, RequirementsAreDataAHostMergesIntoItsOwnChain) {
  const DeviceRequirements r = deviceRequirements();
  EXPECT_EQ(r.apiVersion, VK_API_VERSION_1_3);
  EXPECT_TRUE(r.features.largePoints);
  EXPECT_TRUE(r.vulkan13.dynamicRendering);
  EXPECT_TRUE(r.vulkan13.synchronization2);
  EXPECT_EQ(r.minPushConstantsSize, 128u);
  EXPECT_TRUE(r.requiredDeviceExtensions.empty());
  // The host's chain keeps its own features and gains psplat's.
  VkPhysicalDeviceVulkan13Features host13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  host13.maintenance4 = VK_TRUE;
  VkPhysicalDeviceFeatures2 host{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &host13};
  host.features.samplerAnisotropy = VK_TRUE;
  r.mergeInto(host, host13);
  EXPECT_TRUE(host.features.samplerAnisotropy);
  EXPECT_TRUE(host.features.largePoints);
  EXPECT_FALSE(host.features.geometryShader);
  EXPECT_TRUE(host13.maintenance4);
  EXPECT_TRUE(host13.dynamicRendering);
  EXPECT_TRUE(host13.synchronization2);
  EXPECT_EQ(host.pNext, &host13);  // the chain is the host's, untouched
  EXPECT_EQ(host13.sType, VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES);
}

TEST_F(RenderTest, CheckPhysicalDeviceAcceptsTheTestDeviceAndRefusesNullsWithASentence) {
  const Status ok = checkPhysicalDevice(vkGetInstanceProcAddr, sharedContext().instance(), sharedContext().physicalDevice());
  EXPECT_TRUE(ok.ok()) << ok.message();
  const Status none = checkPhysicalDevice(vkGetInstanceProcAddr, sharedContext().instance(), VK_NULL_HANDLE);
  EXPECT_EQ(none.code(), StatusCode::InvalidArgument);
  EXPECT_NE(none.message().find("null"), std::string::npos) << none.message();
}

TEST_F(RenderTest, AnEngineOverTheHostsDeviceRefusesMissingObjectsWithAStatus) {
  HostDevice device;
  psplat::HostDevice host = hostObjects(device);
  host.getInstanceProcAddr = nullptr;
  Result<Engine> noLoader = Engine::create(host);
  ASSERT_FALSE(noLoader.ok());
  EXPECT_EQ(noLoader.status().code(), StatusCode::InvalidArgument);
  EXPECT_NE(noLoader.status().message().find("HostDevice::getInstanceProcAddr is null"), std::string::npos);
  host = hostObjects(device);
  host.queueFamily = 99;
  Result<Engine> badFamily = Engine::create(host);
  ASSERT_FALSE(badFamily.ok());
  EXPECT_NE(badFamily.status().message().find("queue family 99 has no graphics queue"), std::string::npos);
  Result<Engine> good = Engine::create(hostObjects(device));
  ASSERT_TRUE(good.ok()) << good.status().message();
  EXPECT_EQ(good->deviceName(), sharedContext().deviceName());
  const psplat::HostDevice handles = good->handles();
  EXPECT_EQ(handles.device, device.device());
  EXPECT_NE(handles.allocator, nullptr);  // psplat's own VMA allocator on the host's device
}

// Both backends through the one interface draw the same splats (to the compute backend's
// documented float32 agreement), and the raster one draws what the internal renderer draws.
TEST_F(RenderTest, OneRendererInterfaceDrawsTheSameSceneWithEitherBackend) {
  Context& ctx = sharedContext();
  Engine engine = borrowEngine(ctx);
  const Scene scene = smallScene(12);
  ImageData images[2];
  for (Backend backend : {Backend::Raster, Backend::Compute}) {
    Renderer renderer = orThrow(Renderer::create(engine, optionsFor(backend)));
    ASSERT_TRUE(renderer.setScene(scene).ok());
    RenderSettings settings;
    settings.backend = backend;
    Result<FrameStats> stats = renderer.prepare(settings);
    ASSERT_TRUE(stats.ok()) << stats.status().message();
    EXPECT_EQ(stats->splatsDrawn, 12u);
    images[int(backend)] = drawFrame(ctx, renderer, scene);
  }
  EXPECT_GT(channelSum(images[0], 3), 1.0);
  EXPECT_LE(maxDifference(images[0], images[1]), 1e-3);
  RenderOptions options;
  options.format = TargetFormat::Rgba32f;
  EXPECT_EQ(maxDifference(images[0], renderImage(scene, options)), 0.0);
}

// Upload once: the first frame writes the scene's order (4 bytes a splat); an unchanged view
// writes nothing and reuses the prepare; a moved view writes only its order again.
TEST_F(RenderTest, AStaticViewUploadsNothingAndAMovedViewOnlyItsDrawOrder) {
  Context& ctx = sharedContext();
  Engine engine = borrowEngine(ctx);
  Scene scene = smallScene(40);
  Renderer renderer = orThrow(Renderer::create(engine, optionsFor(Backend::Raster)));
  ASSERT_TRUE(renderer.setScene(scene).ok());
  const RenderSettings settings;
  const FrameStats first = orThrow(renderer.prepare(settings));
  EXPECT_EQ(first.bytesUploaded, 4u * first.splatsDrawn);
  EXPECT_FALSE(first.reusedPrepare);
  const ImageData drawn = drawFrame(ctx, renderer, scene);
  const FrameStats still = orThrow(renderer.prepare(settings));
  EXPECT_EQ(still.bytesUploaded, 0u);
  EXPECT_TRUE(still.reusedPrepare);
  EXPECT_EQ(maxDifference(drawFrame(ctx, renderer, scene), drawn), 0.0);
  scene.camera.eye.x += 0.05;  // the camera is read every frame: no update() needed
  const FrameStats moved = orThrow(renderer.prepare(settings));
  EXPECT_FALSE(moved.reusedPrepare);
  EXPECT_EQ(moved.bytesUploaded, 4u * moved.splatsDrawn);
  EXPECT_GT(maxDifference(drawFrame(ctx, renderer, scene), drawn), 1e-3);
}

// An edit in place is drawn once it is told (update), and not before: the device keeps the
// splats it was given. For both backends, and for the raster backend's staged upload too (which
// copies only the updated range), the view unchanged.
TEST_F(RenderTest, AnEditInPlaceIsDrawnAfterUpdateAndNotBefore) {
  Context& ctx = sharedContext();
  Engine engine = borrowEngine(ctx);
  for (int variant = 0; variant < 3; ++variant) {
    const Backend backend = variant == 2 ? Backend::Compute : Backend::Raster;
    const bool staged = variant == 1;
    SCOPED_TRACE(std::string(toString(backend)) + (staged ? ", staged" : ""));
    Scene scene = smallScene(20);
    RendererOptions options = optionsFor(backend);
    options.forceStaging = staged;
    Renderer renderer = orThrow(Renderer::create(engine, options));
    ASSERT_TRUE(renderer.setScene(scene).ok());
    RenderSettings settings;
    settings.backend = backend;
    ASSERT_TRUE(renderer.prepare(settings).ok());
    const ImageData before = drawFrame(ctx, renderer, scene);
    for (int i = 5; i < 9; ++i) scene.splats[i].color = {0.0f, 0.2f, 1.0f};
    ASSERT_TRUE(renderer.prepare(settings).ok());
    EXPECT_EQ(maxDifference(drawFrame(ctx, renderer, scene), before), 0.0) << "an edit not told is not drawn";
    ASSERT_TRUE(renderer.update(5, 4).ok());
    const FrameStats stats = orThrow(renderer.prepare(settings));
    EXPECT_FALSE(stats.reusedPrepare);
    const ImageData after = drawFrame(ctx, renderer, scene);
    Renderer fresh = orThrow(Renderer::create(engine, optionsFor(backend)));
    ASSERT_TRUE(fresh.setScene(scene).ok());
    ASSERT_TRUE(fresh.prepare(settings).ok());
    EXPECT_EQ(maxDifference(after, drawFrame(ctx, fresh, scene)), 0.0);
    EXPECT_GT(maxDifference(after, before), 1e-2);
    const Status outside = renderer.update(18, 5);
    EXPECT_EQ(outside.code(), StatusCode::InvalidArgument);
    EXPECT_NE(outside.message().find("[18, 23) lies outside the scene's 20 splats"), std::string::npos)
        << outside.message();
  }
}

TEST_F(RenderTest, RecordRefusesATargetOfAnotherExtentWithEitherBackend) {
  Context& ctx = sharedContext();
  Engine engine = borrowEngine(ctx);
  const Scene scene = smallScene(4);
  for (Backend backend : {Backend::Raster, Backend::Compute}) {
    SCOPED_TRACE(toString(backend));
    Renderer renderer = orThrow(Renderer::create(engine, optionsFor(backend)));
    ASSERT_TRUE(renderer.setScene(scene).ok());
    ASSERT_TRUE(renderer.prepare(RenderSettings{}).ok());
    HeadlessTarget target(ctx, TargetFormat::Rgba32f, {16, 16});  // the scene is 32x24
    FrameTarget frame;
    frame.image = VkImage(reinterpret_cast<void*>(1));  // never reached: refused first
    frame.view = VkImageView(reinterpret_cast<void*>(1));
    frame.extent = {16, 16};
    const Status status = renderer.record(reinterpret_cast<VkCommandBuffer>(1), frame);
    EXPECT_EQ(status.code(), StatusCode::InvalidArgument);
    EXPECT_NE(status.message().find("16x16"), std::string::npos) << status.message();
    EXPECT_NE(status.message().find("32x24"), std::string::npos) << status.message();
  }
}

TEST_F(RenderTest, RenderersMoveAndAMovedFromOneSaysSo) {
  Context& ctx = sharedContext();
  Engine engine = borrowEngine(ctx);
  const Scene scene = smallScene(6);
  Renderer first = orThrow(Renderer::create(engine, optionsFor(Backend::Raster)));
  ASSERT_TRUE(first.setScene(scene).ok());
  Renderer second = std::move(first);
  ASSERT_TRUE(second.prepare(RenderSettings{}).ok());
  EXPECT_GT(channelSum(drawFrame(ctx, second, scene), 3), 1.0);
  const Status moved = first.prepare(RenderSettings{}).status();  // NOLINT(bugprone-use-after-move): the point
  EXPECT_EQ(moved.code(), StatusCode::InvalidArgument);
  EXPECT_NE(moved.message().find("moved from"), std::string::npos) << moved.message();
  Result<Renderer> bad = Renderer::create(engine, RendererOptions{});
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("cannot blend into"), std::string::npos) << bad.status().message();
  RendererOptions depthCompute = optionsFor(Backend::Compute);
  depthCompute.depthFormat = VK_FORMAT_D32_SFLOAT;
  EXPECT_FALSE(Renderer::create(engine, depthCompute).ok());
}

// Each checked Vulkan call of a whole frame through the public API (an Engine over the host's
// device, a renderer, its scene, a prepare, a record) made to fail in turn: the call that meets it
// returns a Status with the Vulkan result, nothing throws, and once the host has destroyed
// everything the validation layer reports no object left on its device.
TEST_F(RenderTest, AFailureAtEveryCheckedCallOfTheStatusApiReturnsAStatusAndLeaksNothing) {
  const Scene scene = smallScene(8);
  // One frame; the first failed status ends it.
  auto frame = [&](const HostDevice& device) -> Status {
    Result<Engine> engine = Engine::create(hostObjects(device));
    if (!engine) return engine.status();
    Result<Renderer> renderer = Renderer::create(*engine, optionsFor(Backend::Raster));
    if (!renderer) return renderer.status();
    if (Status s = renderer->setScene(scene); !s) return s;
    Result<FrameStats> stats = renderer->prepare(RenderSettings{});
    if (!stats) return stats.status();
    // The host's command buffer and target, made with psplat's internal helpers: their own
    // failures are caught here as the host would catch its own.
    try {
    Context& ctx = contextOf(*engine);
    const UniqueCommandPool pool = createCommandPool(ctx);
    const VkCommandBuffer cmd = allocateCommandBuffer(ctx, pool.get());
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    vkBeginCommandBuffer(cmd, &begin);
    const Image target = createColorTarget(ctx, VK_FORMAT_R32G32B32A32_SFLOAT, {32, 24});
    imageBarrier(ctx, cmd, target.image.get(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                 VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                 VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    Status recorded = renderer->record(cmd, FrameTarget{target.image.get(), target.view.get(), {32, 24}});
    vkEndCommandBuffer(cmd);  // never submitted: destroying it all at once is the host's right
    return recorded;
    } catch (const Error&) {
      return currentStatus();
    }
  };
  std::uint64_t checks = 0;
  {
    HostDevice device;
    const std::uint64_t before = vulkanChecksMade;
    const Status ok = frame(device);
    ASSERT_TRUE(ok.ok()) << ok.message();
    checks = vulkanChecksMade - before;
  }
  ASSERT_GE(checks, 5u);
  for (std::uint64_t n = 1; n <= checks; ++n) {
    const std::size_t messagesBefore = sharedContext().validationMessages().size();
    Status status;
    {
      HostDevice device;
      injectVulkanFailure(int(n));
      status = frame(device);
      injectVulkanFailure(0);
      device.destroy();
    }
    EXPECT_FALSE(status.ok()) << "checked call " << n << " of " << checks;
    EXPECT_EQ(status.code(), StatusCode::OutOfDeviceMemory) << n << ": " << status.message();
    EXPECT_EQ(status.vkResult(), VK_ERROR_OUT_OF_DEVICE_MEMORY) << n;
    EXPECT_NE(status.message().find("VK_ERROR_OUT_OF_DEVICE_MEMORY"), std::string::npos) << status.message();
    const auto messages = sharedContext().validationMessages();
    EXPECT_EQ(messages.size(), messagesBefore) << "the failure of checked call " << n << " left objects behind: "
                                               << (messages.empty() ? "" : messages.back());
  }
}

}  // namespace
}  // namespace psplat::test

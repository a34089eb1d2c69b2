// A scene too large for the device, refused cleanly by both backends (engine/device_memory.h):
// before anything is allocated, with a Status that says how much it needs (in all and a splat),
// how much the device has and what to change; the renderer keeps what it had and draws a later,
// smaller scene as a fresh renderer does. The device's memory is capped for the test with
// Context::setDeviceMemoryLimit (the seam ContextOptions::deviceMemoryLimit and
// PSPLAT_DEVICE_MEMORY_LIMIT_MB set), so no scene has to be large. Lavapipe, validation on.
#include <psplat/psplat.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "app/api_errors.h"
#include "app/bench.h"
#include "app/headless.h"
#include "engine/api_access.h"
#include "engine/vma.h"
#include "engine_fixture.h"
#include "model/error.h"

namespace psplat::test {
namespace {

// What the context's allocator holds: a refusal must leave it as it was.
struct Allocations {
  std::uint32_t count = 0;
  std::uint64_t bytes = 0;
  bool operator==(const Allocations&) const = default;
};
Allocations allocations(const Context& ctx) {
  VmaTotalStatistics stats{};
  vmaCalculateStatistics(ctx.allocator(), &stats);
  return {stats.total.statistics.allocationCount, stats.total.statistics.allocationBytes};
}

// The shared context believes it has `bytes` of device memory while this lives.
class DeviceMemoryLimit {
 public:
  DeviceMemoryLimit(Context& ctx, std::uint64_t bytes) : ctx_(ctx) { ctx_.setDeviceMemoryLimit(bytes); }
  ~DeviceMemoryLimit() { ctx_.setDeviceMemoryLimit(0); }

 private:
  Context& ctx_;
};

RendererOptions optionsFor(Backend backend, bool forceStaging = false) {
  RendererOptions o;
  o.colorFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
  o.backend = backend;
  o.framesInFlight = 1;
  o.forceStaging = forceStaging;
  return o;
}

ImageData drawFrame(Context& ctx, Renderer& renderer, const Scene& scene, const RenderSettings& settings) {
  orThrow(renderer.prepare(settings));
  HeadlessTarget target(ctx, TargetFormat::Rgba32f, {scene.image.width, scene.image.height});
  target.draw(renderer);
  return target.readback();
}

// `scene` drawn by a renderer of its own: what any renderer must draw for it.
ImageData freshFrame(Context& ctx, Engine& engine, const Scene& scene, const RenderSettings& settings) {
  Renderer renderer = orThrow(Renderer::create(engine, optionsFor(settings.backend)));
  orThrow(renderer.setScene(scene));
  return drawFrame(ctx, renderer, scene, settings);
}

void expectContains(const std::string& text, const std::string& part) {
  EXPECT_NE(text.find(part), std::string::npos) << "expected \"" << part << "\" in: " << text;
}

// The raster backend uploads the whole scene at setScene: a scene of 100,000 splats (32 bytes
// each, and 4 for the draw order of its one frame slot) on a device of 2 MB is refused there,
// and the renderer goes on drawing the scene it had, byte for byte; with the staged upload the
// staging copy counts too.
TEST_F(RenderTest, TheRasterBackendRefusesASceneTheDeviceCannotHoldAndKeepsTheOne) {
  Context& ctx = sharedContext();
  Engine engine = borrowEngine(ctx);
  const RenderSettings settings;
  for (const bool staged : {false, true}) {
    SCOPED_TRACE(staged ? "staged" : "written in place");
    const Scene small = makeBenchScene(200, 4.0, {48, 32}, 3);
    Renderer renderer = orThrow(Renderer::create(engine, optionsFor(Backend::Raster, staged)));
    ASSERT_TRUE(renderer.setScene(small).ok());
    const ImageData before = drawFrame(ctx, renderer, small, settings);
    ASSERT_GT(channelSum(before, 3), 1.0);

    const Scene large = makeBenchScene(100000, 4.0, {48, 32}, 4);
    Status refused;
    Allocations held;
    {
      DeviceMemoryLimit limit(ctx, 2000000);
      held = allocations(ctx);
      refused = renderer.setScene(large);
      EXPECT_EQ(allocations(ctx), held) << "nothing allocated";
    }
    EXPECT_EQ(refused.code(), StatusCode::OutOfDeviceMemory) << refused.message();
    EXPECT_EQ(refused.vkResult(), VK_SUCCESS) << "refused by psplat, not by a failed allocation";
    const std::string& m = refused.message();
    // 32 + 4 bytes a splat, 32 more staged, and the previous scene's 200 splats, kept while a
    // frame may read them (under 1% of the whole: not listed).
    expectContains(m, staged ? "the raster backend's scene needs 6.8 MB of device memory, 68.1 bytes a splat for its "
                               "100,000 splats (splat buffer 3.2 MB, its staging copy 3.2 MB, draw order 0.4 MB)"
                             : "the raster backend's scene needs 3.6 MB of device memory, 36.1 bytes a splat for its "
                               "100,000 splats (splat buffer 3.2 MB, draw order 0.4 MB)");
    expectContains(m, "and device \"" + ctx.deviceName() + "\" has 2.0 MB for them");
    expectContains(m, "capped at 2.0 MB by ContextOptions::deviceMemoryLimit; draw fewer splats, or on a device with "
                      "more memory");

    // Nothing half-written: the scene it had is still the one drawn, and still on the device.
    EXPECT_EQ(drawFrame(ctx, renderer, small, settings).rgba, before.rgba);
    // A later, smaller scene draws as a fresh renderer draws it.
    const Scene other = makeBenchScene(300, 6.0, {48, 32}, 5);
    ASSERT_TRUE(renderer.setScene(other).ok());
    EXPECT_EQ(drawFrame(ctx, renderer, other, settings).rgba, freshFrame(ctx, engine, other, settings).rgba);
  }
}

}  // namespace
}  // namespace psplat::test

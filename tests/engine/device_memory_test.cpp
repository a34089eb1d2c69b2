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
#include "engine/compute_renderer.h"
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

// The compute backend's buffers are per frame: its prepare counts the frame's records and list
// entries and refuses one the device cannot hold before any buffer grows. Two frames too large:
// many small splats (their set-up records), and a few that cover the whole image (their bin
// lists, which the binner has counted before it asks for the records' storage). Afterwards the
// slot holds no frame (record refuses: nothing half-drawn), and a smaller scene draws as a fresh
// renderer draws it.
TEST_F(RenderTest, TheComputeBackendRefusesAFrameTheDeviceCannotHoldBeforeAnyBufferGrows) {
  Context& ctx = sharedContext();
  Engine engine = borrowEngine(ctx);
  RenderSettings settings;
  settings.backend = Backend::Compute;
  struct Case {
    Scene scene;
    const char* needs;  // the start of the sentence
  };
  // The parts: the footprint tables (4096 entries x 2 kernels x 8 bytes), 32 bytes a record, 4
  // an entry (about 1.8 a 2-px splat; 8192, every bin, a splat that covers the image), the
  // ranges (8 bytes a bin), the float32 pixels (16 bytes each) and the layers' two 32-byte stand-ins.
  const Case cases[] = {
      {makeBenchScene(100000, 2.0, {64, 64}, 6),
       "the compute backend's frame needs 4.1 MB of device memory, 40.7 bytes a splat for its 100,000 splats drawn "
       "(footprint tables 0.1 MB, splat set-up buffer 3.2 MB, bin lists 0.7 MB, compute pixels 0.1 MB)"},
      {makeBenchScene(50, 600.0, {256, 256}, 7),
       "the compute backend's frame needs 2.8 MB of device memory, 56491.5 bytes a splat for its 50 splats drawn "
       "(footprint tables 0.1 MB, bin ranges 0.1 MB, bin lists 1.6 MB, compute pixels 1.0 MB)"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.scene.splats.size());
    const Scene small = makeBenchScene(200, 4.0, {c.scene.image.width, c.scene.image.height}, 8);
    Renderer renderer = orThrow(Renderer::create(engine, optionsFor(Backend::Compute)));
    ASSERT_TRUE(renderer.setScene(small).ok());
    ASSERT_GT(channelSum(drawFrame(ctx, renderer, small, settings), 3), 1.0);

    ASSERT_TRUE(renderer.setScene(c.scene).ok()) << "the compute backend allocates nothing at setScene";
    Result<FrameStats> refused = Status{};
    {
      DeviceMemoryLimit limit(ctx, 2000000);
      const Allocations held = allocations(ctx);
      refused = renderer.prepare(settings).status();
      EXPECT_EQ(allocations(ctx), held) << "nothing allocated";
    }
    ASSERT_FALSE(refused.ok());
    const Status& s = refused.status();
    EXPECT_EQ(s.code(), StatusCode::OutOfDeviceMemory) << s.message();
    EXPECT_EQ(s.vkResult(), VK_SUCCESS);
    expectContains(s.message(), c.needs);
    expectContains(s.message(), "has 2.0 MB for them");
    expectContains(s.message(), "; draw fewer or smaller splats, a smaller image, or with the raster backend "
                                "(RenderSettings::backend = Backend::Raster), which keeps 32 bytes a splat on the device");

    // A refused frame is never recorded.
    try {
      HeadlessTarget target(ctx, TargetFormat::Rgba32f, {c.scene.image.width, c.scene.image.height});
      target.draw(renderer);
      ADD_FAILURE() << "the refused frame was recorded";
    } catch (const Error& e) {
      expectContains(e.what(), "Renderer::record was called with no prepared frame");
    }

    const Scene other = makeBenchScene(300, 6.0, {c.scene.image.width, c.scene.image.height}, 9);
    ASSERT_TRUE(renderer.setScene(other).ok());
    EXPECT_EQ(drawFrame(ctx, renderer, other, settings).rgba, freshFrame(ctx, engine, other, settings).rgba);
  }
}

// What the bins can name, at the limits and one beyond: 2^26 records a frame
// (PSPLAT_LIST_SLOT_BITS) and 2^32 - 1 list entries; beyond either, Unsupported with the counts
// and what to change. (A frame of 67 million covering splats is not drawn to show it.)
TEST(ComputeBinLimits, AFrameBeyondWhatTheBinsCanNameIsUnsupportedWithItsCounts) {
  const std::uint64_t slots = std::uint64_t(1) << PSPLAT_LIST_SLOT_BITS;
  EXPECT_NO_THROW(ComputeSplatRenderer::checkBinLimits(slots, 0xffffffffull, 70000000));
  try {
    ComputeSplatRenderer::checkBinLimits(slots + 1, 1000, 70000000);
    ADD_FAILURE() << "no refusal";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), Error::Kind::Unsupported);
    EXPECT_EQ(std::string(e.what()),
              "the compute backend's bin lists name at most 67,108,864 splats that cover pixels in one frame (2^26, "
              "PSPLAT_LIST_SLOT_BITS), and this frame has 67,108,865 of its 70,000,000 splats drawn; draw fewer or "
              "smaller splats, a smaller image, or with the raster backend (RenderSettings::backend = "
              "Backend::Raster), which has no such limit");
  }
  try {
    ComputeSplatRenderer::checkBinLimits(1000000, 0x100000000ull, 1000000);
    ADD_FAILURE() << "no refusal";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), Error::Kind::Unsupported);
    EXPECT_EQ(std::string(e.what()),
              "the compute backend's bin lists would hold 4,294,967,296 entries in one frame (4294 bins a splat for "
              "1,000,000 splats that cover pixels), more than 2^32 - 1; draw fewer or smaller splats, a smaller "
              "image, or with the raster backend (RenderSettings::backend = Backend::Raster), which has no such "
              "limit");
  }
}

}  // namespace
}  // namespace psplat::test

namespace psplat::test {
namespace {

// The raster backend's layers pass (64 bytes a pixel, 16 a splat, per frame slot; one slot here) is sized at
// the first frame that asks for layers: one the device cannot hold is refused there, in one
// sentence, before anything grows, and the renderer goes on drawing frames without layers.
TEST_F(RenderTest, TheRasterBackendRefusesLayersTheDeviceCannotHoldBeforeTheyGrow) {
  Context& ctx = sharedContext();
  Engine engine = borrowEngine(ctx);
  const Scene scene = makeBenchScene(200, 4.0, {512, 512}, 3);
  Renderer renderer = orThrow(Renderer::create(engine, optionsFor(Backend::Raster)));
  ASSERT_TRUE(renderer.setScene(scene).ok());
  RenderSettings settings;
  const ImageData before = drawFrame(ctx, renderer, scene, settings);
  settings.layers = true;
  Status refused;
  {
    DeviceMemoryLimit limit(ctx, 8000000);  // the scene's 200 splats fit; 512 x 512 x 64 bytes do not
    const Allocations held = allocations(ctx);
    refused = renderer.prepare(settings).status();
    EXPECT_EQ(allocations(ctx), held) << "nothing allocated";
  }
  EXPECT_EQ(refused.code(), StatusCode::OutOfDeviceMemory) << refused.message();
  expectContains(refused.message(), "the raster backend's layers pass needs 16.8 MB of device memory (depth, normal and id images 8.4 MB, "
                                     "their read-back buffers 8.4 MB)");
  expectContains(refused.message(), "draw the layers at a smaller image size, with the compute backend, or not at all");
  settings.layers = false;
  EXPECT_EQ(drawFrame(ctx, renderer, scene, settings).rgba, before.rgba);
}

}  // namespace
}  // namespace psplat::test

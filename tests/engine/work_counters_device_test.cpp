// The hardware model's work counters (hwmodel/work_counters.h) against what the device itself
// counts, with the validation layer on:
// - the compute policy's fragments_generated (pixel x bin-list entry) and fragments_killed_et
//   against the compute backend's own pixel_evaluations and skipped_evaluations, exactly, on the
//   small checkerboard, random spheres and ellipsoids and the head CT (`under`);
// - the raster policy's fragments_generated against the fragment-shader invocations a Vulkan
//   pipeline statistics query counts around the raster backend's draws.
// Bit for bit only on lavapipe (coverage is lavapipe's rules), so both skip elsewhere.
#include <string>

#include "engine/compute_renderer.h"
#include "engine_fixture.h"
#include "host_frame.h"
#include "hwmodel/compute_model.h"
#include "hwmodel/work_counters.h"
#include "scenes/scene_loader.h"
#include "tests/common/lavapipe.h"
#include "tests/common/random_scenes.h"
#include "tests/common/scene_data.h"
#include "tests/common/small_checkerboard.h"

namespace psplat::test {
namespace {

hw::SplatUnitConfig modelConfig(Context& ctx) {
  hw::SplatUnitConfig config;
  config.maxPointSize = ctx.maxPointSize();
  config.subpixelBits = int(ctx.properties().limits.subPixelPrecisionBits);
  config.reference = false;
  return config;
}

// The compute policy's counters for `scene` against the compute backend's, in 4x2 bins.
void expectComputeCountersMatch(const Scene& scene, const std::string& what) {
  const hw::SplatUnitConfig config = modelConfig(sharedContext());
  const hw::DrawList list = hw::prepareDrawList(scene, false, config.maxPointSize);
  hw::ComputeCounters device;
  const hw::SimulationResult result = hw::simulateCompute(list, scene.kernel.type, hw::binary32Format(), config, &device);
  hw::WorkCounterOptions options;
  options.compute = true;
  const hw::WorkCounters counters = hw::countWork(list, config, options, {result.modelFragments, device.skippedEvaluations});
  RenderOptions render;
  render.format = TargetFormat::Rgba32f;
  render.backend = Backend::Compute;
  render.binPixels = int(PSPLAT_BIN_PIXELS);
  render.binWidth = int(PSPLAT_BIN_WIDTH);
  const RenderResult drawn = renderScene(sharedContext(), scene, render);
  EXPECT_GT(counters.fragmentsGenerated, 0u) << what;
  EXPECT_EQ(counters.fragmentsGenerated, drawn.stats.pixelEvaluations) << what;
  EXPECT_EQ(counters.fragmentsKilledEt, drawn.stats.skippedEvaluations) << what;
  EXPECT_EQ(counters.fragmentsShaded, drawn.stats.pixelEvaluations - drawn.stats.skippedEvaluations) << what;
  if (scene.composite == Composite::Under) {
    EXPECT_GT(counters.fragmentsKilledEt, 0u) << what;
  }
}

TEST_F(RenderTest, ComputeCountersAreTheComputeBackendsOwn) {
  PSPLAT_SKIP_UNLESS_LAVAPIPE();
  for (Composite composite : {Composite::Under, Composite::Over, Composite::Xray}) {
    Scene board = smallCheckerboard();
    board.composite = composite;
    expectComputeCountersMatch(board, std::string("small checkerboard, ") + toString(composite));
  }
  RandomSplats spheres;
  spheres.count = 1500;
  spheres.seed = 5;
  Scene random = randomSplats(spheres);
  for (auto& s : random.splats) s.alpha = std::min(1.0f, s.alpha * 40.0f);  // opaque enough to terminate
  random.composite = Composite::Under;
  expectComputeCountersMatch(random, "random spheres, under");
  expectComputeCountersMatch(withRandomShapes(random, 9), "random ellipsoids, under");
}

TEST_F(RenderTest, ComputeCountersMatchOnTheHeadCt) {
  PSPLAT_SKIP_UNLESS_LAVAPIPE();
  if (const std::string file = missingSceneData("head_ct.json"); !file.empty())
    GTEST_SKIP() << "the head CT reads " << file << ", which is not there (./setup.sh --data installs it)";
  Scene scene = loadScene(std::string(PSPLAT_SOURCE_DIR) + "/scenes/head_ct.json");
  scene.image = {96, 96};
  scene.composite = Composite::Under;
  expectComputeCountersMatch(scene, "head CT, under");
}

// A host frame whose raster draws two queries bracket: the fragment-shader invocations
// (pipeline statistics) and the samples that left the fragment shader (a precise occlusion
// query; no depth or stencil test, so every fragment not discarded).
struct GpuCounts {
  std::uint64_t invocations = 0, samples = 0;
};

class CountedFrame : public HostSubmission {
 public:
  CountedFrame(Context& ctx, VkExtent2D extent) : HostSubmission(ctx, VK_FORMAT_R8G8B8A8_UNORM, extent) {
    VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    info.queryType = VK_QUERY_TYPE_PIPELINE_STATISTICS;
    info.queryCount = 1;
    info.pipelineStatistics = VK_QUERY_PIPELINE_STATISTIC_FRAGMENT_SHADER_INVOCATIONS_BIT;
    PSPLAT_VK_CHECK(vkCreateQueryPool(ctx.device(), &info, nullptr, &statistics_));
    info.queryType = VK_QUERY_TYPE_OCCLUSION;
    info.pipelineStatistics = 0;
    PSPLAT_VK_CHECK(vkCreateQueryPool(ctx.device(), &info, nullptr, &occlusion_));
  }
  ~CountedFrame() {
    vkDeviceWaitIdle(ctx_.device());
    vkDestroyQueryPool(ctx_.device(), statistics_, nullptr);
    vkDestroyQueryPool(ctx_.device(), occlusion_, nullptr);
  }
  GpuCounts draw(SplatRenderer& renderer) {
    submitWith([&](VkCommandBuffer cmd) {
      vkCmdResetQueryPool(cmd, statistics_, 0, 1);
      vkCmdResetQueryPool(cmd, occlusion_, 0, 1);
      imageBarrier(ctx_, cmd, color_.image.get(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                   VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                   VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT);
      vkCmdBeginQuery(cmd, statistics_, 0, 0);
      vkCmdBeginQuery(cmd, occlusion_, 0, VK_QUERY_CONTROL_PRECISE_BIT);
      renderer.record(cmd, color_.view.get(), extent_, /*clear=*/true);
      vkCmdEndQuery(cmd, occlusion_, 0);
      vkCmdEndQuery(cmd, statistics_, 0);
      imageBarrier(ctx_, cmd, color_.image.get(), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                   VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                   VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
    });
    wait();
    GpuCounts counts;
    const VkQueryResultFlags flags = VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT;
    PSPLAT_VK_CHECK(vkGetQueryPoolResults(ctx_.device(), statistics_, 0, 1, 8, &counts.invocations, 8, flags));
    PSPLAT_VK_CHECK(vkGetQueryPoolResults(ctx_.device(), occlusion_, 0, 1, 8, &counts.samples, 8, flags));
    return counts;
  }

 private:
  VkQueryPool statistics_ = VK_NULL_HANDLE, occlusion_ = VK_NULL_HANDLE;
};

Context& statisticsContext() {
  static std::unique_ptr<Context> ctx = [] {
    ContextOptions options = contextOptionsFromEnvironment();
    options.validation = true;
    options.pipelineStatistics = true;
    return Context::create(options);
  }();
  return *ctx;
}

struct RasterCounts {
  hw::WorkCounters model;
  std::uint64_t blocks = 0;  // 4x4-aligned pixel blocks each splat's coverage touches, summed
  bool pointsOnly = true;
  GpuCounts gpu;
};

RasterCounts rasterCounts(const Scene& scene) {
  Context& ctx = statisticsContext();
  const hw::SplatUnitConfig config = modelConfig(ctx);
  const hw::DrawList list = hw::prepareDrawList(scene, false, config.maxPointSize);
  const hw::SimulationResult result = hw::simulate(list, scene.kernel.type, hw::blendOperatorFor(scene.composite), config);
  RasterCounts c;
  c.model = hw::countWork(list, config, hw::WorkCounterOptions{}, {result.modelFragments, 0});
  const hw::FrameConstants frame = hw::frameConstants(list, config.lutEntries);
  for (const hw::DrawItem& item : list.items) {
    c.pointsOnly = c.pointsOnly && item.path == hw::DrawPath::Point;
    const hw::VertexOutput v = hw::shadeVertex(item, frame, config);
    std::int64_t x0, x1, y0, y1;
    coveredRange(v.loX, v.hiX, config.subpixelBits, x0, x1);
    coveredRange(v.loY, v.hiY, config.subpixelBits, y0, y1);
    x0 = std::max<std::int64_t>(x0, 0), y0 = std::max<std::int64_t>(y0, 0);
    x1 = std::min<std::int64_t>(x1, scene.image.width - 1), y1 = std::min<std::int64_t>(y1, scene.image.height - 1);
    if (x0 <= x1 && y0 <= y1) c.blocks += std::uint64_t(x1 / 4 - x0 / 4 + 1) * std::uint64_t(y1 / 4 - y0 / 4 + 1);
  }
  SplatRenderer renderer(ctx, VK_FORMAT_R8G8B8A8_UNORM);
  RenderSettings settings;
  settings.aa = scene.aa;
  settings.footprint = scene.footprint;
  settings.composite = scene.composite;
  settings.kernel = scene.kernel.type;
  renderer.prepare(scene, settings);
  CountedFrame target(ctx, {scene.image.width, scene.image.height});
  c.gpu = target.draw(renderer);
  return c;
}

// fragments_blended is what left the fragment shader on the GPU, exactly. fragments_generated
// cannot be checked pixel by pixel against lavapipe's pipeline statistics: Mesa 22.3's llvmpipe
// counts 16 fragment-shader invocations for every 4x4 block a primitive touches (measured: one
// point covering 4x4 pixels counts 16 when block-aligned, 32 across two blocks, 64 across
// four), so the invocations bound it from above and, where every splat is a point sprite,
// equal 16 times the 4x4 blocks of the model's coverage.
TEST(RasterCounters, FragmentsBlendedAreTheSamplesTheGpuCountedAndInvocationsBoundTheGenerated) {
  PSPLAT_SKIP_UNLESS_LAVAPIPE();
  if (!statisticsContext().pipelineStatistics())
    GTEST_SKIP() << statisticsContext().deviceName() << " lacks pipelineStatisticsQuery or occlusionQueryPrecise";
  RandomSplats spheres;
  spheres.count = 1500;
  spheres.seed = 3;
  const Scene random = randomSplats(spheres);
  Scene xray = smallCheckerboard();
  xray.composite = Composite::Xray;
  RandomSplats small = spheres;  // centres inside the image, radii under the largest point: points only
  small.offAxis = {0.5, 0.4};
  small.smallFraction = 1.0;
  small.log10Radius = {-1.3, 1.0};
  const Scene points = randomSplats(small);
  bool pointsChecked = false;
  for (const auto& [scene, what] : {std::pair{smallCheckerboard(), "small checkerboard"}, std::pair{xray, "xray"},
                                    std::pair{random, "random spheres"},
                                    std::pair{withRandomShapes(random, 4), "random ellipsoids"},
                                    std::pair{points, "random point sprites"}}) {
    const RasterCounts c = rasterCounts(scene);
    EXPECT_GT(c.model.fragmentsBlended, 0u) << what;
    EXPECT_LT(c.model.fragmentsBlended, c.model.fragmentsGenerated) << what;  // some are discarded
    EXPECT_EQ(c.model.fragmentsBlended, c.gpu.samples) << what;
    EXPECT_LE(c.model.fragmentsGenerated, c.gpu.invocations) << what;
    if (c.pointsOnly) {
      EXPECT_EQ(16 * c.blocks, c.gpu.invocations) << what;
      pointsChecked = true;
    }
  }
  EXPECT_TRUE(pointsChecked) << "no scene drew point sprites only";
  const auto messages = statisticsContext().validationMessages();
  EXPECT_TRUE(messages.empty()) << messages.size() << " validation message(s); the first: "
                                << (messages.empty() ? "" : messages.front());
}

}  // namespace
}  // namespace psplat::test

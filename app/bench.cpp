#include "app/bench.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>

#include <fcntl.h>
#include <unistd.h>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "engine/resources.h"
#include "engine/compute_renderer.h"
#include "engine/splat_renderer.h"
#include "engine/vk_check.h"
#include "fill_frag_spv.h"
#include "fill_vert_spv.h"

namespace psplat {

Scene makeBenchScene(std::size_t count, double diameterPx, ImageSize image, std::uint32_t seed) {
  Scene scene;
  scene.name = "bench";
  scene.image = image;
  scene.camera.eye = {0, 0, 0};
  scene.camera.target = {0, 0, 1};
  scene.camera.up = {0, -1, 0};
  scene.camera.fovYDeg = 90.0;
  const double focal = 0.5 * image.height;
  const double depth = 0.5 * focal;  // k = focal * spacing = focal: this depth is before k
  scene.spacing = 1.0;
  scene.kernel = {KernelType::Gaussian, 0.5 * diameterPx * depth / focal};
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> x(0.0, image.width), y(0.0, image.height), unit(0.0, 1.0);
  scene.splats.resize(count);
  for (Splat& s : scene.splats) {
    s.position = {(x(random) - 0.5 * image.width) * depth / focal, (y(random) - 0.5 * image.height) * depth / focal,
                  depth * (1.0 + 1e-3 * unit(random))};
    s.color = glm::vec3(unit(random), unit(random), unit(random));
    s.alpha = 0.5f;
  }
  return scene;
}

namespace {
double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}
}  // namespace

// Both backends would skip the prepare of an unchanged view; the bench times a moving one.
template <class Renderer>
void forgetPrepared(Renderer& renderer) {
  renderer.invalidate();
}

template <class Renderer>
SplatThroughput measureWith(Context& ctx, const Scene& scene, const RenderSettings& settings, TargetFormat format,
                            int repeat) {
  HeadlessTarget target(ctx, format, {scene.image.width, scene.image.height});
  Renderer renderer(ctx, vkFormat(format));
  SplatThroughput out;
  // The scene is set once, as a host sets it (the raster backend uploads its splats then); each
  // timed frame prepares it again for a moving camera.
  renderer.setScene(scene);
  FrameStats stats = renderer.prepare(settings);
  target.draw(renderer);  // warm-up: the driver compiles pipelines on first use
  // One frame per submission, as a renderer submits (frames recorded back to back in one
  // submission overlap in llvmpipe and would report a rate no single frame reaches). Each
  // frame is prepared again, as a moving camera needs; the medians resist a noisy machine.
  std::vector<double> prepare, draw, frame, order, setup, bin;
  // The frame is timed on its own clock, from the start of its prepare to its fence: what a
  // moving camera pays, recording and submission included, which neither part counts.
  for (int i = 0; i < repeat; ++i) {
    forgetPrepared(renderer);
    const auto start = std::chrono::steady_clock::now();
    stats = renderer.prepare(settings);
    draw.push_back(target.draw(renderer).gpuMs);
    frame.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    prepare.push_back(stats.prepareMs);
    order.push_back(stats.orderMs);
    setup.push_back(stats.setupMs);
    bin.push_back(stats.binMs);
  }
  out.prepareMs = median(prepare);
  out.drawMs = median(draw);
  out.frameMs = median(frame);
  out.orderMs = median(order);
  out.setupMs = median(setup);
  out.binMs = median(bin);
  out.binWidth = stats.binWidth;
  out.binHeight = stats.binHeight;
  out.listEntries = stats.tileEntries;
  out.pixelEvaluations = stats.pixelEvaluations;
  const double diameter = 2.0 * scene.kernel.radius * (0.5 * scene.image.height) / scene.splats.front().position.z;
  const double side = std::max(1.0, diameter);
  out.splatsPerSecond = stats.splatsDrawn / (out.drawMs * 1e-3);
  out.fragmentsPerSecond = stats.splatsDrawn * side * side / (out.drawMs * 1e-3);
  return out;
}

SplatThroughput measureSplats(Context& ctx, const Scene& scene, const RenderSettings& settings, TargetFormat format,
                              int repeat) {
  if (settings.backend == Backend::Compute) return measureWith<ComputeSplatRenderer>(ctx, scene, settings, format, repeat);
  return measureWith<SplatRenderer>(ctx, scene, settings, format, repeat);
}

FillThroughput measureFill(Context& ctx, TargetFormat format, VkExtent2D extent, int layers) {
  VkDevice device = ctx.device();
  const UniqueShaderModule vert = createShaderModule(ctx, psplat_fill_vert_spv, sizeof(psplat_fill_vert_spv));
  const UniqueShaderModule frag = createShaderModule(ctx, psplat_fill_frag_spv, sizeof(psplat_fill_frag_spv));
  VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  VkPipelineLayout rawLayout = VK_NULL_HANDLE;
  PSPLAT_VK_CHECK(vkCreatePipelineLayout(device, &layoutInfo, nullptr, &rawLayout));
  const UniquePipelineLayout layout(ctx, rawLayout);
  PipelineDesc desc;
  desc.layout = layout.get();
  desc.vertex = vert.get();
  desc.fragment = frag.get();
  desc.colorFormat = vkFormat(format);
  desc.blend.blendEnable = VK_TRUE;  // the same "over" blend the splats use
  desc.blend.srcColorBlendFactor = desc.blend.srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
  desc.blend.dstColorBlendFactor = desc.blend.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
  desc.blend.colorWriteMask = 0xf;
  const UniquePipeline pipeline = createGraphicsPipeline(ctx, desc);

  FillThroughput out;
  {  // the target (and its wait for the device) goes before the pipeline
    HeadlessTarget target(ctx, format, extent);
    auto record = [&](int count) {
      return [&, count](VkCommandBuffer cmd) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline.get());  // viewport: set by beginRendering
        for (int i = 0; i < count; ++i) vkCmdDraw(cmd, 3, 1, 0, 0);
      };
    };
    target.drawCustom(record(1));  // warm-up
    out.drawMs = target.drawCustom(record(layers)) / layers;
    out.fragmentsPerSecond = double(extent.width) * extent.height / (out.drawMs * 1e-3);
  }
  return out;
}

bool PeakResidentMemory::reset() {
#if defined(__GLIBC__)
  malloc_trim(0);
#endif
  reset_ = false;
  const int fd = ::open("/proc/self/clear_refs", O_WRONLY | O_CLOEXEC);
  if (fd < 0) return false;
  reset_ = ::write(fd, "5", 1) == 1;
  ::close(fd);
  return reset_;
}

std::optional<std::uint64_t> PeakResidentMemory::bytes() const {
  if (!reset_) return std::nullopt;
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    unsigned long long kB = 0;
    if (std::sscanf(line.c_str(), "VmHWM: %llu kB", &kB) == 1) return std::uint64_t(kB) * 1024;
  }
  return std::nullopt;
}

}  // namespace psplat

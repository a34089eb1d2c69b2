// Per-frame CPU cost of the splats uploaded once (SplatRenderer::setScene, a frame writing only
// its 4-byte draw order) for a static and a moving view, on the raster and compute backends.
// bench/upload_once_compare.sh runs it beside the same program built against the engine before
// upload-once and prints the table of docs/performance.md ("Upload once").
//
//   psplat_upload_once [--splats N] [--frames N] [--placement]
//
// One line a case: `case=<backend>-<view> key=value ...`, medians over the timed frames (the
// first prepared frame, which uploads the scene and compiles, is not timed). `prepare_ms` is
// FrameStats::prepareMs, `call_ms` the prepare call on the program's own clock, `frame_ms` from
// the start of the prepare to the fence, `bytes` the host-written bytes a frame.
// --placement prints, for each MemoryUse, what VMA chose on this device (device-local, host-
// visible, mapped), and where the raster renderer's splats went.
//
// Built against the older engine (bench/upload_once_compare.sh says how), PSPLAT_BEFORE_SET_SCENE
// is defined: there is no setScene, every frame hands the scene to prepare(scene, settings), and
// FrameStats has no bytesUploaded, so `bytes` is computed from what that prepare wrote: a
// 32-byte GpuSplat a drawn splat (raster; the compute backend's reused frame writes nothing).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "app/bench.h"
#include "app/headless.h"
#include "engine/compute_renderer.h"
#include "engine/resources.h"
#include "engine/splat_renderer.h"

namespace psplat {
namespace {

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

template <class Renderer>
FrameStats prepareFrame(Renderer& renderer, Scene& scene, const RenderSettings& settings) {
#ifdef PSPLAT_BEFORE_SET_SCENE
  FrameStats stats = renderer.prepare(scene, settings);
  return stats;
#else
  (void)scene;  // set once; the renderer reads its camera by reference
  return renderer.prepare(settings);
#endif
}

std::uint64_t bytesOf(const FrameStats& stats, bool raster) {
#ifdef PSPLAT_BEFORE_SET_SCENE
  // The older raster prepare wrote every drawn splat's GpuSplat each frame (and a 48-byte
  // GpuShape for ellipsoids); its compute prepare of a reused frame wrote nothing.
  if (!raster) return 0;  // only its reused frames are timed (the reused column counts them)
  return stats.splatsDrawn * (sizeof(gpu::GpuSplat) + (stats.ellipsoids ? sizeof(gpu::GpuShape) : 0));
#else
  (void)raster;
  return stats.bytesUploaded;
#endif
}

template <class Renderer>
void measure(Context& ctx, Renderer& renderer, bool raster, bool moving, std::size_t splats, int frames) {
  Scene scene = makeBenchScene(splats, 4.0, {512, 512}, 1);
  RenderSettings settings;
  settings.aa = AAMode::None;
  settings.backend = raster ? Backend::Raster : Backend::Compute;
  HeadlessTarget target(ctx, TargetFormat::Rgba8, {scene.image.width, scene.image.height});
  double setSceneMs = 0.0;
#ifndef PSPLAT_BEFORE_SET_SCENE
  const auto setStart = std::chrono::steady_clock::now();
  renderer.setScene(scene);
  setSceneMs = msSince(setStart);
#endif
  prepareFrame(renderer, scene, settings);
  target.draw(renderer);  // the upload of the scene and the pipelines' compilation
  std::vector<double> prepare, call, frame, bytes;
  std::size_t reused = 0, drawn = 0;
  for (int i = 0; i < frames; ++i) {
    if (moving) {  // a small step sideways, the view direction kept: about 0.02 px a frame at the splats
      scene.camera.eye.x += 0.01;
      scene.camera.target.x += 0.01;
    }
    const auto start = std::chrono::steady_clock::now();
    const FrameStats stats = prepareFrame(renderer, scene, settings);
    call.push_back(msSince(start));
    target.draw(renderer);
    frame.push_back(msSince(start));
    prepare.push_back(stats.prepareMs);
    bytes.push_back(double(bytesOf(stats, raster)));
    reused += stats.reusedPrepare;
    drawn = stats.splatsDrawn;
  }
  std::printf("case=%s-%s splats=%zu drawn=%zu frames=%d reused=%zu prepare_ms=%.3f call_ms=%.3f frame_ms=%.3f "
              "bytes=%.0f set_scene_ms=%.3f\n",
              raster ? "raster" : "compute", moving ? "moving" : "static", splats, drawn, frames, reused,
              median(prepare), median(call), median(frame), median(bytes), setSceneMs);
  std::fflush(stdout);
}

void placement(Context& ctx, std::size_t splats) {
  std::printf("device=\"%s\"\n", ctx.deviceName().c_str());
#ifdef PSPLAT_BEFORE_SET_SCENE
  (void)splats;  // the older engine has no MemoryUse and no setScene
#else
  // Each use with the usage its buffers have (VMA's choice depends on whether the device reads
  // the buffer in a shader or only copies it).
  const VkBufferUsageFlags storage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  const struct {
    MemoryUse use;
    const char* name;
    VkBufferUsageFlags usage;
  } uses[] = {{MemoryUse::DeviceOnly, "DeviceOnly", storage | VK_BUFFER_USAGE_TRANSFER_SRC_BIT},
              {MemoryUse::Upload, "Upload", storage | VK_BUFFER_USAGE_TRANSFER_DST_BIT},
              {MemoryUse::HostWrite, "HostWrite", storage},
              {MemoryUse::Staging, "Staging", VK_BUFFER_USAGE_TRANSFER_SRC_BIT},
              {MemoryUse::Readback, "Readback", VK_BUFFER_USAGE_TRANSFER_DST_BIT}};
  for (const auto& [use, name, usage] : uses) {
    const Buffer b = createBuffer(ctx, 1 << 20, usage, use, "placement probe");
    std::printf("memory_use=%s device_local=%d host_visible=%d host_coherent=%d host_cached=%d mapped=%d\n", name,
                int(b.deviceLocal()), int(bool(b.memoryFlags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT)),
                int(bool(b.memoryFlags & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT)),
                int(bool(b.memoryFlags & VK_MEMORY_PROPERTY_HOST_CACHED_BIT)), int(b.mapped != nullptr));
  }
  for (bool forceStaging : {false, true}) {
    RendererOptions options;
    options.colorFormat = vkFormat(TargetFormat::Rgba8);
    options.forceStaging = forceStaging;
    SplatRenderer renderer(ctx, options);
    const Scene scene = makeBenchScene(splats, 4.0, {512, 512}, 1);
    renderer.setScene(scene);
    std::printf("raster_splats force_staging=%d staged=%d device_bytes=%llu device_local_bytes=%llu\n",
                int(forceStaging), int(renderer.staged()), (unsigned long long)renderer.deviceBytes(false),
                (unsigned long long)renderer.deviceBytes(true));
  }
#endif
}

int run(int argc, char** argv) {
  std::size_t splats = 1000000;
  int frames = 9;
  bool probe = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--splats" && i + 1 < argc)
      splats = std::strtoull(argv[++i], nullptr, 10);
    else if (arg == "--frames" && i + 1 < argc)
      frames = std::max(1, std::atoi(argv[++i]));
    else if (arg == "--placement")
      probe = true;
    else {
      std::fprintf(stderr, "usage: psplat_upload_once [--splats N] [--frames N] [--placement]; \"%s\" is none of them\n",
                   arg.c_str());
      return 2;
    }
  }
  auto ctx = Context::create(contextOptionsFromEnvironment());
  if (probe) {
    placement(*ctx, splats);
    return 0;
  }
  for (bool moving : {false, true}) {
    SplatRenderer renderer(*ctx, vkFormat(TargetFormat::Rgba8));
    measure(*ctx, renderer, true, moving, splats, frames);
  }
  {
    ComputeSplatRenderer renderer(*ctx, vkFormat(TargetFormat::Rgba8));
    measure(*ctx, renderer, false, false, splats, frames);
  }
  return 0;
}

}  // namespace
}  // namespace psplat

int main(int argc, char** argv) {
  try {
    return psplat::run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "psplat_upload_once: %s\n", e.what());
    return 1;
  }
}

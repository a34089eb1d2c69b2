#include "app/render.h"

#include "engine/compute_renderer.h"

namespace psplat {

RenderSettings resolveSettings(const Scene& scene, const RenderOptions& options) {
  RenderSettings s;
  s.aa = options.aa.value_or(scene.aa);
  s.footprint = options.footprint.value_or(scene.footprint);
  s.composite = options.composite.value_or(scene.composite);
  s.kernel = options.kernel.value_or(scene.kernel.type);
  s.lutEntries = options.lutEntries;
  s.showK = options.showK;
  s.filterScale = options.filterScale;
  s.spheres = options.spheres;
  s.backend = options.backend.value_or(scene.backend);
  s.tileSize = options.tileSize;
  s.binWidth = options.binWidth;
  return s;
}

RenderResult renderScene(Context& ctx, const Scene& scene, const RenderOptions& options) {
  RenderResult result;
  result.settings = resolveSettings(scene, options);
  result.device = ctx.deviceName();
  HeadlessTarget target(ctx, options.format, {scene.image.width, scene.image.height});
  if (result.settings.backend == Backend::Compute) {
    ComputeSplatRenderer renderer(ctx, vkFormat(options.format));
    result.stats = renderer.prepare(scene, result.settings);
    result.timings = target.draw(renderer);
    renderer.collectFrameStats(result.stats);
    result.image = target.readback(&result.timings);
    result.renderMs = result.stats.prepareMs + result.timings.gpuMs;
    return result;
  }
  SplatRenderer renderer(ctx, vkFormat(options.format));
  result.stats = renderer.prepare(scene, result.settings);
  result.timings = target.draw(renderer);
  result.image = target.readback(&result.timings);
  result.renderMs = result.stats.prepareMs + result.timings.gpuMs;
  return result;
}

}  // namespace psplat

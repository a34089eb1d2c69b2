#include "app/render.h"

#include "app/api_errors.h"
#include "engine/api_access.h"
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
  s.binPixels = options.binPixels;
  s.binWidth = options.binWidth;
  s.shDegree = int(scene.maxShDegree);
  s.layers = options.layers;
  return s;
}

RenderResult renderScene(Context& ctx, const Scene& scene, const RenderOptions& options) {
  RenderResult result;
  result.settings = resolveSettings(scene, options);
  result.device = ctx.deviceName();
  // Through the public API, as a host draws: one renderer of the chosen backend, one frame.
  Engine engine = borrowEngine(ctx);
  RendererOptions rendererOptions;
  rendererOptions.colorFormat = vkFormat(options.format);
  rendererOptions.framesInFlight = 1;
  rendererOptions.backend = result.settings.backend;
  Renderer renderer = orThrow(Renderer::create(engine, rendererOptions));
  // Made after the renderer, so gone before it: the target waits for the device as it goes.
  HeadlessTarget target(ctx, options.format, {scene.image.width, scene.image.height});
  orThrow(renderer.setScene(scene));
  result.stats = orThrow(renderer.prepare(result.settings));
  result.timings = target.draw(renderer);
  orThrow(renderer.collectFrameStats(result.stats));
  if (result.settings.layers) result.layers = orThrow(renderer.readLayers());
  result.image = target.readback(&result.timings);
  result.renderMs = result.stats.prepareMs + result.timings.gpuMs;
  return result;
}

}  // namespace psplat

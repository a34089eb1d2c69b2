#include "app/flythrough.h"

#include "core/metrics.h"
#include "engine/compute_renderer.h"

#include <cmath>
#include <string>
#include "model/error.h"

namespace psplat {

FlythroughResult renderFlythrough(Context& ctx, const Scene& scene, const RenderOptions& options,
                                  const FlythroughPath& givenPath, const std::function<void(int)>& progress) {
  FlythroughPath path = givenPath;
  if (!path.cameras.empty()) path.frames = int(path.cameras.size());
  if (path.frames < 2) throw Error("a fly-through needs at least 2 frames, not " + std::to_string(path.frames));
  if (path.column >= scene.image.width)
    throw Error("the fly-through column " + std::to_string(path.column) + " lies outside the " +
                std::to_string(scene.image.width) + "-pixel-wide image");
  if (path.rowBegin >= path.rowEnd || path.rowEnd > scene.image.height)
    throw Error("the fly-through rows " + std::to_string(path.rowBegin) + ":" + std::to_string(path.rowEnd) +
                " are not a non-empty range inside the " + std::to_string(scene.image.height) + "-pixel-high image");
  FlythroughResult result;
  result.device = ctx.deviceName();
  const std::uint32_t rows = path.rowEnd - path.rowBegin;
  result.strip.width = std::uint32_t(path.frames);
  result.strip.height = rows;
  result.strip.format = TargetFormat::Rgba32f;
  result.strip.rgba.assign(std::size_t(path.frames) * rows * 4, 0.0f);

  HeadlessTarget target(ctx, options.format, {scene.image.width, scene.image.height});
  const RenderSettings settings = resolveSettings(scene, options);
  Scene frame = scene;
  auto fly = [&](auto& renderer) {
    for (int f = 0; f < path.frames; ++f) {
      if (!path.cameras.empty()) {
        frame.camera = path.cameras[std::size_t(f)];
      } else {
        frame.camera.eye = scene.camera.eye + double(f) * path.step;
        frame.camera.target = scene.camera.target + double(f) * path.step;
      }
      renderer.prepare(frame, settings);
      target.draw(renderer);
      const ImageData image = target.readback();
      for (std::uint32_t r = 0; r < rows; ++r)
        for (int c = 0; c < 4; ++c)
          result.strip.rgba[(std::size_t(r) * path.frames + f) * 4 + c] =
              image.rgba[(std::size_t(path.rowBegin + r) * image.width + path.column) * 4 + c];
      if (progress) progress(f);
    }
  };
  if (settings.backend == Backend::Compute) {
    ComputeSplatRenderer renderer(ctx, vkFormat(options.format));
    fly(renderer);
  } else {
    SplatRenderer renderer(ctx, vkFormat(options.format));
    fly(renderer);
  }
  result.temporalVariation =
      metrics::temporalVariation(metrics::toDoubles(result.strip.rgba), std::uint32_t(path.frames), rows);
  return result;
}

ImageData enlarge(const ImageData& image, int scale) {
  ImageData out;
  out.width = image.width * scale;
  out.height = image.height * scale;
  out.format = image.format;
  out.rgba.resize(std::size_t(out.width) * out.height * 4);
  for (std::uint32_t y = 0; y < out.height; ++y)
    for (std::uint32_t x = 0; x < out.width; ++x)
      for (int c = 0; c < 4; ++c)
        out.rgba[(std::size_t(y) * out.width + x) * 4 + c] =
            image.rgba[(std::size_t(y / scale) * image.width + x / scale) * 4 + c];
  return out;
}

}  // namespace psplat

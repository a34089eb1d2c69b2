#include "app/frame_sequence.h"

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "app/image_io.h"
#include "engine/compute_renderer.h"
#include "model/error.h"

namespace psplat {

namespace {

// Where the pattern's number is: [begin, end) of its conversion, and its width and zero fill.
struct Conversion {
  std::size_t begin = 0, end = 0;
  int width = 0;
  bool zeros = false;
};

Conversion findConversion(const std::string& pattern) {
  std::vector<Conversion> found;
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    if (pattern[i] != '%') continue;
    if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
      ++i;
      continue;
    }
    Conversion c;
    c.begin = i;
    std::size_t j = i + 1;
    if (j < pattern.size() && pattern[j] == '0') c.zeros = true, ++j;
    while (j < pattern.size() && pattern[j] >= '0' && pattern[j] <= '9') c.width = c.width * 10 + (pattern[j++] - '0');
    if (j >= pattern.size() || pattern[j] != 'd' || c.width > 9)
      throw Error(pattern + ": the output pattern's \"" + pattern.substr(i, j + 1 - i) +
                  "\" is no frame number; write %d, %4d or %04d (and %% for a percent sign)");
    c.end = j + 1;
    found.push_back(c);
    i = j;
  }
  if (found.empty())
    throw Error(pattern + ": with --camera-path the output names every frame; give a pattern with a frame number, "
                "such as frames/%04d.exr");
  if (found.size() > 1)
    throw Error(pattern + ": the output pattern holds " + std::to_string(found.size()) +
                " frame numbers; give one (%% for a percent sign)");
  return found[0];
}

std::string literal(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    out += s[i];
    if (s[i] == '%' && i + 1 < s.size() && s[i + 1] == '%') ++i;
  }
  return out;
}

}  // namespace

std::string framePath(const std::string& pattern, std::size_t frame) {
  const Conversion c = findConversion(pattern);
  std::string number = std::to_string(frame);
  if (int(number.size()) < c.width) number.insert(0, std::size_t(c.width) - number.size(), c.zeros ? '0' : ' ');
  return literal(pattern.substr(0, c.begin)) + number + literal(pattern.substr(c.end));
}

void checkFramePattern(const std::string& pattern) {
  findConversion(pattern);
  checkImagePath(framePath(pattern, 0));
}

SequenceResult renderSequence(Context& ctx, const Scene& scene, const RenderOptions& options,
                              const std::vector<Camera>& cameras, const std::string& pattern, bool resume,
                              const std::function<void(const SequenceProgress&)>& progress, LayerSet layers) {
  checkFramePattern(pattern);
  checkLayersPath(framePath(pattern, 0), layers);
  if (layers.any() && !options.layers)
    throw Error("renderSequence was asked for the " + toString(layers) + " layers without RenderOptions::layers");
  SequenceResult result;
  result.device = ctx.deviceName();
  HeadlessTarget target(ctx, options.format, {scene.image.width, scene.image.height});
  const RenderSettings settings = resolveSettings(scene, options);
  Scene frame = scene;
  std::size_t toRender = cameras.size();
  if (resume)
    for (std::size_t f = 0; f < cameras.size(); ++f)
      if (std::filesystem::exists(framePath(pattern, f))) --toRender;
  double totalMs = 0.0;
  auto run = [&](auto& renderer) {
    for (std::size_t f = 0; f < cameras.size(); ++f) {
      SequenceProgress p;
      p.frame = f, p.frames = cameras.size(), p.path = framePath(pattern, f);
      if (resume && std::filesystem::exists(p.path)) {
        ++result.skipped;
        p.skipped = true;
      } else {
        const auto start = std::chrono::steady_clock::now();
        frame.camera = cameras[f];
        renderer.prepare(frame, settings);
        target.draw(renderer);
        if (layers.any()) {
          const PixelLayers drawn = renderer.readLayers();  // after the draw's fence
          writeImage(p.path, target.readback(), &drawn, layers);
        } else {
          writeImage(p.path, target.readback());
        }
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        result.frameMs.push_back(ms);
        totalMs += ms;
        ++result.written;
      }
      if (!result.frameMs.empty()) p.msPerFrame = totalMs / double(result.frameMs.size());
      p.secondsLeft = p.msPerFrame * double(toRender - result.written) / 1000.0;
      if (progress) progress(p);
    }
  };
  if (settings.backend == Backend::Compute) {
    ComputeSplatRenderer renderer(ctx, vkFormat(options.format));
    run(renderer);
  } else {
    SplatRenderer renderer(ctx, vkFormat(options.format));
    run(renderer);
  }
  return result;
}

}  // namespace psplat

// The paper's Fig. 9 and 11: a one-pixel-wide column cut from every frame of a fly-through and
// laid side by side, so that time runs left to right. Aliased frames flicker (neighbouring
// columns differ at random); anti-aliased ones vary smoothly.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "app/render.h"

namespace psplat {

struct FlythroughPath {
  int frames = 60;
  glm::dvec3 step{0.0, 0.0, 0.25};  // camera (eye and target) motion per frame, world units
  std::uint32_t column = 0;         // image column cut from each frame
  std::uint32_t rowBegin = 0, rowEnd = 50;  // rows [begin, end) of that column
  // When not empty: frame f's camera is cameras[f] (a camera path, app/viewer/camera_path.h),
  // and `frames` and `step` are not used.
  std::vector<Camera> cameras;
};

struct FlythroughResult {
  ImageData strip;  // width = frames, height = rowEnd - rowBegin, float RGBA
  // Mean absolute change of a strip pixel (RGB, 0..1) from one frame to the next: the
  // flicker the paper's figures show.
  double temporalVariation = 0.0;
  std::string device;
};

// `progress` (may be empty) is called after each frame with the frame index.
FlythroughResult renderFlythrough(Context& ctx, const Scene& scene, const RenderOptions& options,
                                  const FlythroughPath& path, const std::function<void(int)>& progress = {});

// Each pixel of `image` as a `scale` x `scale` block, as the paper enlarges its columns.
ImageData enlarge(const ImageData& image, int scale);

}  // namespace psplat

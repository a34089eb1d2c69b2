// A camera path rendered as a sequence of images: `psplat render SCENE --camera-path PATH.json
// -o frames/%04d.exr` writes one image per camera of the path (app/viewer/camera_path.h's JSON,
// which `psplat view --record` writes), frame i (from 0) under the pattern with i in place of its
// printf-style number. Each frame is written atomically (app/image_io.h), so a frame file that
// exists is complete: with `resume`, frames already on disk are skipped, and an interrupted
// sequence continues where it stopped. One renderer draws every frame (the scene is uploaded
// once). With `layers` (and RenderOptions::layers) every frame's EXR carries them beside colour.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "app/render.h"
#include "model/layer_names.h"

namespace psplat {

// Throws Error unless `pattern` holds exactly one frame number, `%d`, `%Nd` or `%0Nd` (N from 1
// to 9; `%%` is a literal percent sign), and names a .png or .exr file in a folder that exists.
void checkFramePattern(const std::string& pattern);

// The pattern with `frame` in place of its number.
std::string framePath(const std::string& pattern, std::size_t frame);

struct SequenceProgress {
  std::size_t frame = 0, frames = 0;  // the frame just written (or skipped), of all
  std::string path;
  bool skipped = false;               // already on disk (resume)
  double msPerFrame = 0.0;            // mean over the frames rendered so far
  double secondsLeft = 0.0;           // for the frames still to render, at that rate
};

struct SequenceResult {
  std::size_t written = 0, skipped = 0;
  std::vector<double> frameMs;  // per frame rendered: prepare, draw and read-back
  std::string device;
};

SequenceResult renderSequence(Context& ctx, const Scene& scene, const RenderOptions& options,
                              const std::vector<Camera>& cameras, const std::string& pattern, bool resume,
                              const std::function<void(const SequenceProgress&)>& progress = {}, LayerSet layers = {});

}  // namespace psplat

// Temporal error of the hardware model: popping over a camera path (psplat tradeoff
// --camera-path, docs/tradeoff.md "Popping"). Some stages of proposed splat hardware (a short
// depth key, early termination) change the image from one frame to the next in a way the float64
// reference does not: a splat crossing a key bucket jumps in the draw order, a pixel stops a
// fragment earlier or later. The metric is the frame-to-frame change of the model's image that
// the reference's image does not have,
//   popping = mean over frames f = 1..N-1, pixels and the four RGBA channels of
//             |(model_f - model_{f-1}) - (reference_f - reference_{f-1})|,
// which is the mean absolute change of the error image (model - reference) between consecutive
// frames; popping_max is the largest such change, in steps of an 8-bit output. The reference is
// the hardware model's own float64 reference of each frame (the same draw list, no knob), so a
// change both images share (the scene's own motion, aliasing both have) cancels.
#pragma once

#include <string>
#include <vector>

#include <psplat/scene.h>

#include "hwmodel/splat_unit.h"

namespace psplat::tradeoff {

// The built-in paths, frame 0 being the scene's camera:
// - "orbit": the eye turns about the target around the camera's up axis, 0.5 degree a frame;
// - "dolly": the eye moves toward the target by 1% of their first distance a frame.
// Throws Error for another name or fewer than 2 frames.
bool isBuiltinPath(const std::string& name);
std::vector<Camera> builtinPath(const std::string& name, const Camera& camera, int frames);

struct Popping {
  double mean = 0.0;    // in linear values, as rmse
  double maxLsb8 = 0.0;  // in steps of an 8-bit output
};

// Simulate `unit` (its reference turned on) at every camera of `path` and measure the popping.
// `maxPointSize` is the device's, as the row's simulation uses.
Popping measurePopping(const Scene& scene, const hw::SplatUnitConfig& unit, KernelType kernel,
                       const std::vector<Camera>& path, double maxPointSize);

}  // namespace psplat::tradeoff

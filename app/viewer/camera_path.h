// A camera path: one camera per frame, as JSON, written by `psplat view --record` and read by
// `psplat view --camera-path`, `psplat flythrough --camera-path` and `psplat render --camera-path`
// (docs/viewer.md, docs/cli.md):
//   {"cameras": [{"eye": [x,y,z], "target": [x,y,z], "up": [x,y,z], "fov_y_deg": 60}, ...]}
// The fields mean what the scene file's `camera` fields mean; `up` and `fov_y_deg` may be left
// out, and then are the scene's.
#pragma once

#include <string>
#include <vector>

#include <psplat/scene.h>

namespace psplat {

// Read `path`; missing fields come from `defaults` (the scene's camera, whose near depth every
// camera keeps). Throws Error naming the file, the camera's index and the field for a bad one.
std::vector<Camera> readCameraPath(const std::string& path, const Camera& defaults);

// The file's text: every number printed so that it reads back as the same double.
std::string cameraPathText(const std::vector<Camera>& cameras);

}  // namespace psplat

// The viewer's camera: a scene Camera moved and turned by the fly-through controls. Until the
// first move it is the scene's camera exactly, so the first frame is psplat render's.
#pragma once

#include <psplat/scene.h>

namespace psplat {

class FlyCamera {
 public:
  explicit FlyCamera(const Camera& camera);

  const Camera& camera() const { return camera_; }
  void set(const Camera& camera) { camera_ = camera; }

  // Move by `units` world units along the view's right, up and forward directions (up being
  // the camera's up vector made perpendicular to the view); eye and target move together.
  void move(double right, double up, double forward);
  // Turn the view: yaw about the up vector (positive turns right), pitch about the right
  // direction (positive looks up), in degrees. The view stays at least 1 degree from up.
  void turn(double yawDeg, double pitchDeg);

 private:
  Camera camera_;
};

}  // namespace psplat

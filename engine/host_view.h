// A host engine's camera as psplat sees it: the host's view and projection matrices and its
// target's size, turned into psplat's Camera and image size (the focal length, the sub-pixel
// centres and the depth k of Eq. 3 follow from those), and the host's depth of a point at eye
// depth d, z = depthScale + depthOffset / d, which the splats are depth-tested at.
#pragma once

#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

#include <psplat/psplat.h>
#include <psplat/scene.h>

namespace psplat {

// HostView (psplat/psplat.h): the host's view and projection matrices and its target extent.

struct HostCamera {
  // Eye, target, up, near depth, the vertical field of view and the principal point. The field
  // of view is the symmetric frustum's of the same focal length, 2 atan((height / 2) / f),
  // whatever the host's frustum's own top and bottom; principalOffset is where the host's view
  // axis meets the image, in pixels from its centre: ((W/2) [2][0], (H/2) [2][1]) / [2][3].
  Camera camera;
  ImageSize image;   // the extent
  double focalPx = 0.0;      // D/p: the projection's focal length in pixels
  // The host's depth-buffer value of a point at eye depth d > 0 (along the view direction):
  // z = depthScale + depthOffset / d (for a perspective, z is affine in 1/d); for an
  // orthographic projection (camera.projection) z = depthScale + depthOffset d, affine in d.
  // focalPx is then m, pixels a world unit.
  double depthScale = 0.0, depthOffset = 0.0;
};

// Throws Error, one sentence naming what is wrong, when psplat cannot represent the host's
// camera: a zero extent, a view matrix that is not rigid, a projection that is neither a
// perspective nor orthographic (last row 0 0 0 w: glm::ortho's, Vulkan or OpenGL depth, reverse-Z
// too), is skewed or oblique, adds a constant to clip x or y in a perspective ([3][0], [3][1]: a
// shift that depends on depth; in an orthographic projection they are the off-centre volume's
// principal point), has non-square pixels (its aspect is not the extent's), mirrors the image, or
// puts its whole depth range behind the eye.
HostCamera hostCamera(const HostView& view);

}  // namespace psplat

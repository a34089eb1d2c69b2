// A host engine's camera as psplat sees it: the host's view and projection matrices and its
// target's size, turned into psplat's Camera and image size (the focal length, the sub-pixel
// centres and the depth k of Eq. 3 follow from those), and the host's depth of a point at eye
// depth d, z = depthScale + depthOffset / d, which the splats are depth-tested at.
#pragma once

#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

#include "model/scene.h"

namespace psplat {

// What a host draws its own geometry with (docs/embedding.md):
//   view        world -> the host's eye space; a rigid transform (rotation and translation)
//   projection  the host's eye space -> Vulkan clip space (x right, y down the framebuffer, z the
//               depth buffer's value), a perspective with square pixels whose axis passes
//               through the target's centre: glm::perspectiveRH_ZO or _NO with [1][1] negated
//               for Vulkan's y, with a right-handed look-at, and reverse-Z or infinite-far
//               variants qualify. Framebuffer right, down and the view direction must be
//               right-handed (psplat's eye space is): a mirrored view is refused
//   extent      the target's size in pixels, which is also the viewport the host draws with
struct HostView {
  glm::dmat4 view{1.0};
  glm::dmat4 projection{1.0};
  VkExtent2D extent{0, 0};
};

struct HostCamera {
  Camera camera;     // eye, target, up, vertical field of view, near depth
  ImageSize image;   // the extent
  double focalPx = 0.0;      // D/p: the projection's focal length in pixels
  // The host's depth-buffer value of a point at eye depth d > 0 (along the view direction):
  // z = depthScale + depthOffset / d (for a perspective, z is affine in 1/d).
  double depthScale = 0.0, depthOffset = 0.0;
};

// Throws Error, one sentence naming what is wrong, when psplat cannot represent the host's
// camera: a zero extent, a view matrix that is not rigid, a projection that is not a
// perspective (orthographic), is skewed or off-centre (an asymmetric frustum), has non-square
// pixels (its aspect is not the extent's), or mirrors the image.
HostCamera hostCamera(const HostView& view);

}  // namespace psplat

// hostCamera() with the projections a Vulkan host really has, on the CPU: temporal anti-aliasing
// jitter and VR's asymmetric frusta, with Vulkan and reverse-Z depth and an infinite far plane.
// psplat's float64 projection of every splat centre (projectSplat: what the draw order culls,
// sorts and chooses paths with) must land where the host's own projection * view * p does.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "core/primitive.h"
#include "engine/host_view.h"
#include "tests/common/error_of.h"

namespace psplat::test {
namespace {

// The host's pixel of a world point: clip = P V p, then the viewport transform, and its depth.
glm::dvec3 hostPixel(const HostView& host, glm::dvec3 world) {
  const glm::dvec4 clip = host.projection * host.view * glm::dvec4(world, 1.0);
  const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
  return {(ndc.x + 1.0) * 0.5 * host.extent.width, (ndc.y + 1.0) * 0.5 * host.extent.height, ndc.z};
}

// Vulkan's y points down the framebuffer: flip the whole of clip y (glm builds y up).
glm::dmat4 flipY(const glm::dmat4& p) { return glm::scale(glm::dmat4(1.0), glm::dvec3(1.0, -1.0, 1.0)) * p; }

glm::dmat4 perspective(double fovYDeg, VkExtent2D extent, double nearZ, double farZ) {
  return flipY(glm::perspectiveRH_ZO(glm::radians(fovYDeg), double(extent.width) / extent.height, nearZ, farZ));
}

// Reverse-Z with the far plane at infinity: z = n / d.
glm::dmat4 infiniteReverseZ(double fovYDeg, VkExtent2D extent, double nearZ) {
  const double f = 1.0 / std::tan(0.5 * glm::radians(fovYDeg));
  glm::dmat4 p(0.0);
  p[0][0] = f * extent.height / extent.width;
  p[1][1] = -f;
  p[2][3] = -1.0;
  p[3][2] = nearZ;
  return p;
}

// The usual TAA recipe: the projection offset by (jx, jy) pixels in the framebuffer.
glm::dmat4 jittered(const glm::dmat4& p, glm::dvec2 jitter, VkExtent2D extent) {
  return glm::translate(glm::dmat4(1.0), glm::dvec3(2.0 * jitter.x / extent.width, 2.0 * jitter.y / extent.height, 0.0)) * p;
}

const VkExtent2D kExtent{320, 200};
const glm::dmat4 kView = glm::lookAtRH(glm::dvec3(1.0, 2.0, -3.0), glm::dvec3(0.5, 0.3, 4.0), glm::dvec3(0, 1, 0));

struct Case {
  std::string name;
  glm::dmat4 projection;
  glm::dvec2 offset;  // the principal point's offset the host's projection has, px
};

std::vector<Case> hostCases() {
  std::vector<Case> cases;
  const glm::dvec2 jitters[] = {{0.5, -0.5}, {-0.5, 0.5}, {0.37, -0.21}};
  for (const glm::dvec2 j : jitters) {
    const std::string name = " jittered by " + std::to_string(j.x) + ", " + std::to_string(j.y);
    cases.push_back({"vulkan" + name, jittered(perspective(50.0, kExtent, 0.5, 50.0), j, kExtent), j});
    cases.push_back({"reverse z" + name, jittered(perspective(50.0, kExtent, 50.0, 0.5), j, kExtent), j});
    cases.push_back({"infinite reverse z" + name, jittered(infiniteReverseZ(50.0, kExtent, 0.5), j, kExtent), j});
  }
  // A VR eye's frustum: more to the left than the right, more below than above, square pixels
  // on the 320 x 200 target (width / height of the near rectangle 1.4 / 0.875 = 320 / 200).
  const double n = 0.5;
  const glm::dmat4 vr = flipY(glm::frustumRH_ZO(-0.9 * n, 0.5 * n, -0.3 * n, 0.575 * n, n, 80.0));
  // The axis meets the near rectangle 0.9 n of 1.4 n from its left and 0.575 n of 0.875 n from
  // its top.
  const glm::dvec2 vrOffset{320.0 * (0.9 / 1.4 - 0.5), 200.0 * (0.575 / 0.875 - 0.5)};
  cases.push_back({"asymmetric vr frustum", vr, vrOffset});
  cases.push_back({"asymmetric vr frustum jittered", jittered(vr, {0.37, -0.21}, kExtent), vrOffset + glm::dvec2(0.37, -0.21)});
  return cases;
}

TEST(HostCamera, AJitteredOrAsymmetricProjectionPutsEveryCentreWhereTheHostPutsIt) {
  for (const Case& c : hostCases()) {
    SCOPED_TRACE(c.name);
    const HostView host{kView, c.projection, kExtent};
    const HostCamera camera = hostCamera(host);
    EXPECT_NEAR(camera.camera.principalOffset.x, c.offset.x, 1e-9);
    EXPECT_NEAR(camera.camera.principalOffset.y, c.offset.y, 1e-9);
    Scene scene;
    scene.camera = camera.camera;
    scene.image = camera.image;
    std::mt19937 random(3);
    std::uniform_real_distribution<double> unit(-1.0, 1.0), depth(1.0, 40.0);
    const View eye = makeView(scene.camera, scene.image);
    for (int i = 0; i < 200; ++i) {  // random centres inside the view, 1 to 40 units deep
      const double d = depth(random);
      Splat s;
      s.position = eye.eye + d * (eye.forward + 0.6 * unit(random) * eye.right + 0.4 * unit(random) * eye.down);
      scene.splats.push_back(s);
    }
    const PrimitiveFrame frame = makePrimitiveFrame(scene, {});
    // The field of view is the symmetric frustum's of the same focal length.
    EXPECT_NEAR(0.5 * kExtent.height / std::tan(0.5 * glm::radians(scene.camera.fovYDeg)), frame.view.focalPx, 1e-9);
    double worst = 0.0;
    for (std::size_t i = 0; i < scene.splats.size(); ++i) {
      const ProjectedSplat projected = projectSplat(frame, scene, i);
      const glm::dvec3 expected = hostPixel(host, scene.splats[i].position);
      worst = std::max({worst, std::abs(projected.centerPx.x - expected.x), std::abs(projected.centerPx.y - expected.y)});
      // The depth the splats are tested at is still the host's depth of the centre.
      EXPECT_NEAR(camera.depthScale + camera.depthOffset / projected.depth, expected.z, 1e-12);
    }
    EXPECT_LT(worst, 1e-6);
  }
}

TEST(HostCamera, ADepthDependentShiftIsRefusedSayingWhy) {
  // [3][0] adds a constant to clip x: a shift of [3][0] / w, larger the nearer the point.
  glm::dmat4 shifted = perspective(50.0, kExtent, 0.5, 50.0);
  shifted[3][0] = 0.01;
  const std::string error = errorOf([&] { hostCamera({kView, shifted, kExtent}); });
  EXPECT_NE(error.find("adds a constant to clip x or y"), std::string::npos) << error;
  EXPECT_NE(error.find("depends on its depth"), std::string::npos) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
}

}  // namespace
}  // namespace psplat::test

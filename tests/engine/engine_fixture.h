// Shared set-up for render tests: one Vulkan context with the Khronos validation layer on for
// the whole test program, and a check after every test that the layer said nothing.
#pragma once

#include <gtest/gtest.h>

#include <memory>

#include "engine/context.h"
#include "engine/render.h"
#include "core/footprint.h"
#include "core/primitive.h"

namespace psplat::test {

inline Context& sharedContext() {
  static std::unique_ptr<Context> ctx = [] {
    ContextOptions options;
    options.validation = true;
    return Context::create(options);
  }();
  return *ctx;
}

class RenderTest : public ::testing::Test {
 protected:
  void TearDown() override {
    const auto messages = sharedContext().validationMessages();
    EXPECT_TRUE(messages.empty()) << messages.size() << " validation message(s); the first: "
                                  << (messages.empty() ? "" : messages.front());
  }
  RenderResult render(const Scene& scene, const RenderOptions& options) {
    return renderScene(sharedContext(), scene, options);
  }

 public:
  ImageData renderImage(const Scene& scene, const RenderOptions& options) { return render(scene, options).image; }
};

// A camera at the origin looking down +z with a 90-degree field of view: the focal length is
// half the image height, so k = (height / 2) * spacing.
inline Scene axisScene(std::uint32_t width, std::uint32_t height) {
  Scene scene;
  scene.name = "test";
  scene.camera.eye = {0, 0, 0};
  scene.camera.target = {0, 0, 1};
  scene.camera.up = {0, -1, 0};  // image +y is world +y
  scene.camera.fovYDeg = 90.0;
  scene.camera.nearDepth = 0.01;
  scene.image = {width, height};
  scene.spacing = 1.0;
  return scene;
}

// Sum of one channel over the image.
inline double channelSum(const ImageData& image, int channel) {
  double sum = 0.0;
  for (std::size_t i = channel; i < image.rgba.size(); i += 4) sum += image.rgba[i];
  return sum;
}

inline float pixel(const ImageData& image, std::uint32_t x, std::uint32_t y, int channel) {
  return image.rgba[(std::size_t(y) * image.width + x) * 4 + channel];
}

}  // namespace psplat::test

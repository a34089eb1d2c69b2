// The frame key both backends cache a prepared frame under (core/draw_order_cache.h): equal for
// the same inputs, and different after an edit in place of any input that changes the image,
// whichever splat or shape it touches.
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "core/draw_order_cache.h"

namespace psplat {
namespace {

Scene sceneWithShapes(std::size_t count) {
  Scene scene;
  scene.camera.eye = {0, 0, -20};
  for (std::size_t i = 0; i < count; ++i) {
    Splat s;
    s.position = {double(i % 17) - 8.0, double(i % 13) - 6.0, double(i % 7)};
    s.color = {0.1f * float(i % 10), 0.5f, 0.25f};
    s.alpha = 0.5f;
    s.radius = 1.0f;
    scene.splats.push_back(s);
    scene.shapes.push_back(SplatShape{});
  }
  return scene;
}

const PrimitiveSettings kSettings{AAMode::Swan, FootprintMode::Plane, KernelType::Gaussian};

FrameKey keyOf(const Scene& scene, std::vector<std::uint64_t> extra = {}) {
  return FrameKey(scene, kSettings, Composite::Over, false, 255.0, extra);
}

TEST(FrameKey, IsTheSameForTheSameInputsAndAnEmptyKeyMatchesNone) {
  const Scene scene = sceneWithShapes(1000);
  EXPECT_EQ(keyOf(scene), keyOf(scene));
  const Scene copy = scene;  // other arrays, the same contents
  EXPECT_EQ(keyOf(copy), keyOf(scene));
  EXPECT_NE(FrameKey{}, keyOf(scene));
  EXPECT_NE(FrameKey{}, keyOf(Scene{}));
}

TEST(FrameKey, ChangesWithEveryInputEditedInPlaceAtAnySplat) {
  const std::vector<std::pair<std::string, std::function<void(Scene&, std::size_t)>>> edits = {
      {"position", [](Scene& s, std::size_t i) { s.splats[i].position.z += 1e-9; }},
      {"colour", [](Scene& s, std::size_t i) { s.splats[i].color.g = 0.5001f; }},
      {"alpha", [](Scene& s, std::size_t i) { s.splats[i].alpha = 0.25f; }},
      {"radius", [](Scene& s, std::size_t i) { s.splats[i].radius = 1.5f; }},
      {"normal", [](Scene& s, std::size_t i) { s.splats[i].normal = {0, 0, 1}; }},
      {"shape radii", [](Scene& s, std::size_t i) { s.shapes[i].radii.y = 2.0f; }},
      {"shape axes", [](Scene& s, std::size_t i) { s.shapes[i].axes[0] = {0, 1, 0}, s.shapes[i].axes[1] = {1, 0, 0}; }},
  };
  const Scene original = sceneWithShapes(1000);
  const FrameKey before = keyOf(original);
  for (const auto& [what, edit] : edits)
    for (std::size_t index : {std::size_t(0), std::size_t(1), std::size_t(500), std::size_t(999)}) {
      Scene scene = original;
      const Splat* splats = scene.splats.data();
      edit(scene, index);
      ASSERT_EQ(scene.splats.data(), splats);
      EXPECT_NE(keyOf(scene), before) << what << " of splat " << index;
    }
  const std::vector<std::pair<std::string, std::function<void(Scene&)>>> sceneEdits = {
      {"spacing", [](Scene& s) { s.spacing = 0.5; }},
      {"kernel radius", [](Scene& s) { s.kernel.radius = 2.5; }},
      {"kernel type", [](Scene& s) { s.kernel.type = KernelType::Cubic; }},
      {"camera eye", [](Scene& s) { s.camera.eye.x += 1e-12; }},
      {"camera up", [](Scene& s) { s.camera.up = {0, 0, 1}; }},
      {"near depth", [](Scene& s) { s.camera.nearDepth = 0.02; }},
      {"principal point", [](Scene& s) { s.camera.principalOffset.x = 0.25; }},
      {"image", [](Scene& s) { s.image.height = 257; }},
      {"a splat fewer", [](Scene& s) { s.splats.pop_back(), s.shapes.pop_back(); }},
      {"no shapes", [](Scene& s) { s.shapes.clear(); }},
  };
  for (const auto& [what, edit] : sceneEdits) {
    Scene scene = original;
    edit(scene);
    EXPECT_NE(keyOf(scene), before) << what;
  }
  EXPECT_NE(keyOf(original, {4096}), keyOf(original, {16})) << "the caller's own settings";
  EXPECT_NE(FrameKey(original, kSettings, Composite::Under, false, 255.0), before) << "composite";
  EXPECT_NE(FrameKey(original, kSettings, Composite::Over, true, 255.0), before) << "show k";
  EXPECT_NE(FrameKey(original, kSettings, Composite::Over, false, 2047.0), before) << "point-size limit";
  PrimitiveSettings spheres = kSettings;
  spheres.spheres = true;
  EXPECT_NE(FrameKey(original, spheres, Composite::Over, false, 255.0), before) << "spheres";
}

TEST(FrameKey, HashesEveryByteAndTheLength) {
  std::vector<unsigned char> bytes(1000);
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<unsigned char>(i * 7);
  const std::uint64_t whole = hashBytes(bytes.data(), bytes.size());
  EXPECT_EQ(hashBytes(bytes.data(), bytes.size()), whole);
  for (std::size_t n : {0, 1, 7, 8, 31, 32, 33, 999}) EXPECT_NE(hashBytes(bytes.data(), n), whole) << n << " bytes";
  for (std::size_t at : {0, 5, 31, 32, 500, 991, 999}) {
    bytes[at] ^= 1;
    EXPECT_NE(hashBytes(bytes.data(), bytes.size()), whole) << "byte " << at;
    bytes[at] ^= 1;
  }
}

}  // namespace
}  // namespace psplat

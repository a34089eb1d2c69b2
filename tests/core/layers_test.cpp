// The layers' per-splat definitions (core/layers.h): the depth along the view axis, the normal
// (the splat's own, an ellipsoid's shortest axis, zero) facing the eye, and the --layers list.
#include <gtest/gtest.h>

#include "core/layers.h"
#include "core/primitive.h"
#include "model/error.h"

namespace psplat {
namespace {

Scene sceneWith(std::vector<Splat> splats) {
  Scene scene;
  scene.camera.eye = {0, 0, -10};
  scene.camera.target = {0, 0, 0};
  scene.splats = std::move(splats);
  return scene;
}

TEST(Layers, DepthIsAlongTheViewAxisNotTheDistance) {
  Scene scene = sceneWith({});
  const View view = makeView(scene.camera, scene.image);
  EXPECT_DOUBLE_EQ(layerDepth(view, {0, 0, 2}), 12.0);
  EXPECT_DOUBLE_EQ(layerDepth(view, {3, -4, 2}), 12.0);  // off axis: the same depth, a longer distance
}

TEST(Layers, NormalIsTheSplatsOwnFacingTheEye) {
  Splat away, toward;
  away.normal = {0, 0, 2};      // points away from the eye, not unit
  toward.normal = {0, 0.6f, -0.8f};
  const Scene scene = sceneWith({away, toward});
  const glm::dvec3 n0 = layerNormal(scene, 0, scene.camera.eye), n1 = layerNormal(scene, 1, scene.camera.eye);
  EXPECT_DOUBLE_EQ(n0.z, -1.0);
  EXPECT_DOUBLE_EQ(n0.x, 0.0);
  EXPECT_NEAR(n1.y, 0.6, 1e-7);
  EXPECT_NEAR(n1.z, -0.8, 1e-7);
}

TEST(Layers, NormalOfAnEllipsoidIsItsShortestAxisAndOfASphereZero) {
  Splat s;
  s.position = {0, 0, 0};
  Scene scene = sceneWith({s});
  EXPECT_EQ(layerNormal(scene, 0, scene.camera.eye), glm::dvec3(0.0));  // a sphere without a normal
  SplatShape shape;
  shape.axes[0] = {0, 0, 1};  // the shortest, pointing away from the eye
  shape.axes[1] = {1, 0, 0};
  shape.axes[2] = {0, 1, 0};
  shape.radii = {0.1f, 2.0f, 1.0f};
  scene.shapes = {shape};
  EXPECT_EQ(layerNormal(scene, 0, scene.camera.eye), glm::dvec3(0, 0, -1));
  scene.splats[0].normal = {1, 0, 0};  // the splat's own normal wins over the shape
  EXPECT_EQ(layerNormal(scene, 0, scene.camera.eye), glm::dvec3(1, 0, 0));
}

TEST(Layers, ListParsesAndBadNamesAreRefusedWithASentence) {
  const LayerSet all = parseLayers("depth,normal,id", "--layers");
  EXPECT_TRUE(all.depth && all.normal && all.id);
  EXPECT_EQ(toString(all), "depth,normal,id");
  const LayerSet one = parseLayers("id", "--layers");
  EXPECT_TRUE(one.id && !one.depth && !one.normal);
  auto message = [](const std::string& list) {
    try {
      parseLayers(list, "--layers");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message("depth,colour"),
            "--layers names the layer \"colour\" in \"depth,colour\"; the layers are depth, normal and id, separated by commas");
  EXPECT_EQ(message("id,id"), "--layers names the layer \"id\" twice in \"id,id\"");
  EXPECT_EQ(message(""), "--layers is \"\"; give one or more of depth, normal and id, separated by commas");
  EXPECT_EQ(message("depth,"), "--layers is \"depth,\"; give one or more of depth, normal and id, separated by commas");
}

}  // namespace
}  // namespace psplat

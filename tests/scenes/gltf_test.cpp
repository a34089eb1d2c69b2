#include "scenes/loaders/gltf.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/primitive.h"
#include "model/ellipsoid.h"
#include "scenes/loaders/ply.h"
#include "scenes/sources.h"
#include "tests/common/gltf_documents.h"
#include "tests/common/test_files.h"

using namespace psplat;
using namespace psplat::test;
using nlohmann::json;

namespace {

Scene load(const json& doc, const std::string& name, GltfParams params = {}) {
  Scene scene;
  loadGltf(writeFile(name, doc.dump()), params, scene);
  return scene;
}

}  // namespace

TEST(Gltf, PointsWithColourAndNodeTranslation) {
  const std::vector<float> positions = {0, 0, 0, 1, 2, 3};
  const std::vector<std::uint8_t> colors = {255, 0, 0, 255, 0, 255, 0, 128};
  const json doc = document(bytesOf(positions) + bytesOf(colors),
                            {accessor(0, 2, "VEC3", 5126), accessor(24, 2, "VEC4", 5121, true)},
                            {{"mode", 0}, {"attributes", {{"POSITION", 0}, {"COLOR_0", 1}}}});
  const Scene scene = load(doc, "points.gltf");
  ASSERT_EQ(scene.splats.size(), 2u);
  EXPECT_EQ(scene.splats[1].position, glm::dvec3(11, 2, 3));
  EXPECT_EQ(scene.splats[0].color, glm::vec3(1, 0, 0));
  EXPECT_NEAR(scene.splats[1].alpha, 128.0 / 255.0, 1e-6);
}

TEST(Gltf, KhrGaussianSplattingUsesLinearScaleAndOpacity) {
  const std::vector<float> data = {0, 0, 0,          // POSITION
                                   0.1f, 0.2f, 0.4f,  // SCALE (linear, as ratified)
                                   0.75f,             // OPACITY (linear)
                                   1.0f, 0.0f, -1.0f, // SH_DEGREE_0_COEF_0
                                   0, 0, 0, 1};       // ROTATION
  const json doc = document(bytesOf(data),
                            {accessor(0, 1, "VEC3", 5126), accessor(12, 1, "VEC3", 5126), accessor(24, 1, "SCALAR", 5126),
                             accessor(28, 1, "VEC3", 5126), accessor(40, 1, "VEC4", 5126)},
                            {{"mode", 0},
                             {"attributes",
                              {{"POSITION", 0},
                               {"KHR_gaussian_splatting:SCALE", 1},
                               {"KHR_gaussian_splatting:OPACITY", 2},
                               {"KHR_gaussian_splatting:SH_DEGREE_0_COEF_0", 3},
                               {"KHR_gaussian_splatting:ROTATION", 4}}},
                             {"extensions", {{"KHR_gaussian_splatting", {{"kernel", "ellipse"}}}}}});
  const Scene scene = load(doc, "gs.gltf");
  ASSERT_EQ(scene.splats.size(), 1u);
  EXPECT_NEAR(scene.splats[0].radius, 1.2, 1e-5);  // the largest semi-axis, 3 * 0.4
  ASSERT_EQ(scene.shapes.size(), 1u);
  EXPECT_NEAR(scene.shapes[0].radii.x, 0.3, 1e-6);
  EXPECT_NEAR(scene.splats[0].alpha, 0.75, 1e-6);
  EXPECT_NEAR(scene.splats[0].color.x, 0.5 + kShC0, 1e-6);
  EXPECT_NEAR(scene.splats[0].color.z, 0.5 - kShC0, 1e-6);
  EXPECT_EQ(scene.kernel.type, KernelType::Gaussian);
}

namespace {

// Gaussians at the origin with SCALE (0.1, 0.2, 0.4) and the given ROTATIONs (x, y, z, w; none:
// no ROTATION attribute), under a node that scales x by 2.
json gaussians(const std::vector<glm::vec4>& rotations, std::size_t count = 1) {
  std::vector<float> data;
  for (std::size_t i = 0; i < count; ++i) data.insert(data.end(), {float(i), 0, 0});
  for (std::size_t i = 0; i < count; ++i) data.insert(data.end(), {0.1f, 0.2f, 0.4f});
  for (std::size_t i = 0; i < count; ++i) data.push_back(0.5f);
  for (const glm::vec4& q : rotations) data.insert(data.end(), {q.x, q.y, q.z, q.w});
  const std::size_t n = count;
  std::vector<json> accessors = {accessor(0, n, "VEC3", 5126), accessor(12 * n, n, "VEC3", 5126),
                                 accessor(24 * n, n, "SCALAR", 5126)};
  json attributes = {{"POSITION", 0}, {"KHR_gaussian_splatting:SCALE", 1}, {"KHR_gaussian_splatting:OPACITY", 2}};
  if (!rotations.empty()) {
    accessors.push_back(accessor(28 * n, n, "VEC4", 5126));
    attributes["KHR_gaussian_splatting:ROTATION"] = 3;
  }
  json doc = document(bytesOf(data), accessors,
                      {{"mode", 0}, {"attributes", attributes}, {"extensions", {{"KHR_gaussian_splatting", json::object()}}}});
  doc["nodes"][0]["scale"] = {2.0, 1.0, 1.0};
  return doc;
}

glm::dmat3 diagonal(double x, double y, double z) { return glm::dmat3(x, 0, 0, 0, y, 0, 0, 0, z); }

}  // namespace

TEST(Gltf, GaussianRotationAndNodeScaleShapeTheEllipsoid) {
  // A quarter turn about z (x, y, z, w): the 0.1 axis turns onto y, the 0.2 axis onto x, where
  // the node's scale doubles it: the covariance is diag(0.4^2, 0.1^2, 0.4^2).
  const float h = float(std::sqrt(0.5));
  const Scene turned = load(gaussians({{0, 0, h, h}}), "turned.gltf");
  ASSERT_EQ(turned.shapes.size(), 1u);
  EXPECT_LT(largestDifference(gaussianCovariance(turned.shapes[0]), diagonal(0.16, 0.01, 0.16)), 1e-6);
  EXPECT_NEAR(turned.splats[0].radius, 1.2, 1e-6);
  // Without ROTATION: identity, so the node's scale doubles the 0.1 axis: diag(0.2^2, 0.2^2, 0.4^2).
  const Scene plain = load(gaussians({}), "plain.gltf");
  ASSERT_EQ(plain.shapes.size(), 1u);
  EXPECT_LT(largestDifference(gaussianCovariance(plain.shapes[0]), diagonal(0.04, 0.04, 0.16)), 1e-6);
  EXPECT_TRUE(plain.warnings.empty());
}

TEST(Gltf, GaussiansWithAZeroRotationAreSkippedWithOneWarning) {
  const Scene scene = load(gaussians({{0, 0, 0, 1}, {0, 0, 0, 0}, {0, 0, 0, 0}}, 3), "zero.gltf");
  ASSERT_EQ(scene.splats.size(), 1u);
  EXPECT_EQ(scene.shapes.size(), 1u);
  ASSERT_EQ(scene.warnings.size(), 1u);
  EXPECT_TRUE(contains(scene.warnings[0], "zero.gltf: mesh 0 primitive 0: 2 of 3 Gaussian records were skipped; the "
                                          "first, element 1, has a zero ROTATION quaternion"));
  const std::string message = errorOf([&] { load(gaussians({{0, 0, 0, 0}}), "allzero.gltf"); });
  EXPECT_TRUE(contains(message, "allzero.gltf: mesh 0 primitive 0: none of its 1 Gaussian records makes a usable Gaussian"));
}

TEST(Gltf, TrianglesBecomeAreaWeightedSurfaceSplatsWithTheirTexture) {
  // Two triangles of areas 1 and 3 in the z = 0 plane; a 1x1 texture, pure green.
  const std::vector<float> positions = {0, 0, 0, 1, 0, 0, 0, 2, 0,   //
                                        5, 0, 0, 8, 0, 0, 5, 2, 0};
  const std::vector<float> uvs(12, 0.5f);
  const std::string bmp = [] {
    // A 1x1 24-bit BMP: BGR 0, 255, 0 and one pad byte.
    std::string b = "BM";
    auto u32 = [&](std::uint32_t v) { for (int i = 0; i < 4; ++i) b += char((v >> (8 * i)) & 0xff); };
    auto u16 = [&](std::uint16_t v) { b += char(v & 0xff), b += char(v >> 8); };
    u32(58), u32(0), u32(54), u32(40), u32(1), u32(1), u16(1), u16(24), u32(0), u32(4), u32(2835), u32(2835), u32(0), u32(0);
    b += std::string("\x00\xff\x00\x00", 4);
    return b;
  }();
  json doc = document(bytesOf(positions) + bytesOf(uvs), {accessor(0, 6, "VEC3", 5126), accessor(72, 6, "VEC2", 5126)},
                      {{"mode", 4}, {"material", 0}, {"attributes", {{"POSITION", 0}, {"TEXCOORD_0", 1}}}});
  doc["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
  doc["textures"] = {{{"source", 0}}};
  doc["images"] = {{{"uri", "data:image/bmp;base64," + base64(bmp)}}};
  GltfParams params;
  params.surfaceSamples = 4000;
  params.shading.ambient = 1.0;
  params.shading.diffuse = 0.0;
  const Scene scene = load(doc, "mesh.gltf", params);
  ASSERT_EQ(scene.splats.size(), 4000u);
  std::size_t onSecond = 0;
  for (const Splat& s : scene.splats) {
    onSecond += s.position.x >= 15.0;
    EXPECT_EQ(s.color, glm::vec3(0, 1, 0));
    EXPECT_NEAR(std::fabs(s.normal.z), 1.0, 1e-6);
  }
  EXPECT_NEAR(double(onSecond) / 4000.0, 0.75, 0.03);  // area-weighted: 3 of the 4 units of area
  EXPECT_NEAR(scene.spacing, std::sqrt(4.0 / 4000.0), 1e-9);
}

TEST(Gltf, MissingBufferIsAnErrorNamingIt) {
  json doc = document(std::string(12, '\0'), {accessor(0, 1, "VEC3", 5126)}, {{"mode", 0}, {"attributes", {{"POSITION", 0}}}});
  doc["buffers"][0]["uri"] = "missing.bin";
  const std::string message = errorOf([&] { load(doc, "nobuffer.gltf"); });
  EXPECT_TRUE(contains(message, "nobuffer.gltf"));
  EXPECT_TRUE(contains(message, "missing.bin"));
}

TEST(Gltf, AccessorPastItsBufferIsRefused) {
  const std::vector<float> positions = {0, 0, 0};
  const json doc = document(bytesOf(positions), {accessor(0, 1000, "VEC3", 5126)},
                            {{"mode", 0}, {"attributes", {{"POSITION", 0}}}});
  const std::string message = errorOf([&] { load(doc, "past.gltf"); });
  // The file, the attribute, and why: 1000 VEC3 floats are 12000 bytes, the view holds 12.
  EXPECT_TRUE(contains(message, "past.gltf: mesh 0 primitive 0 POSITION"));
  EXPECT_TRUE(contains(message, "accessor of 1000 elements reaching past the end of its 12-byte buffer view"));
}

TEST(Gltf, ReadsBinaryGlbWithItsBinChunk) {
  const std::vector<float> positions = {1, 2, 3};
  json doc = document(bytesOf(positions), {accessor(0, 1, "VEC3", 5126)}, {{"mode", 0}, {"attributes", {{"POSITION", 0}}}});
  doc["buffers"][0].erase("uri");  // buffer 0 is the GLB's BIN chunk
  std::string text = doc.dump();
  while (text.size() % 4) text += ' ';
  std::string bin = bytesOf(positions);
  auto u32 = [](std::uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
  const std::string glb = "glTF" + u32(2) + u32(std::uint32_t(12 + 8 + text.size() + 8 + bin.size())) + u32(std::uint32_t(text.size())) +
                          "JSON" + text + u32(std::uint32_t(bin.size())) + std::string("BIN\0", 4) + bin;
  Scene scene;
  loadGltf(writeFile("points.glb", glb), {}, scene);
  ASSERT_EQ(scene.splats.size(), 1u);
  EXPECT_EQ(scene.splats[0].position, glm::dvec3(11, 2, 3));  // the node's translation applies
}

TEST(Gltf, DracoCompressedGeometryIsRefusedByName) {
  // As a Draco encoder writes it: the attributes' accessors have no bufferView; the data are
  // in the extension's own buffer view.
  const std::string bytes(16, '\0');
  json doc = document(bytes, {{{"count", 3}, {"type", "VEC3"}, {"componentType", 5126}},
                              {{"count", 3}, {"type", "SCALAR"}, {"componentType", 5125}}},
                      {{"mode", 4},
                       {"indices", 1},
                       {"attributes", {{"POSITION", 0}}},
                       {"extensions", {{"KHR_draco_mesh_compression", {{"bufferView", 0}, {"attributes", {{"POSITION", 0}}}}}}}});
  doc["extensionsUsed"] = {"KHR_draco_mesh_compression"};
  doc["extensionsRequired"] = {"KHR_draco_mesh_compression"};
  EXPECT_TRUE(contains(errorOf([&] { load(doc, "draco.gltf"); }),
                       "draco.gltf: uses KHR_draco_mesh_compression, which psplat does not decode"));
  // Only "used", but with nothing to fall back on: the same.
  doc.erase("extensionsRequired");
  EXPECT_TRUE(contains(errorOf([&] { load(doc, "used.gltf"); }),
                       "used.gltf: uses KHR_draco_mesh_compression, which psplat does not decode"));
  // meshopt, required.
  json meshopt = document(bytes, {accessor(0, 1, "VEC3", 5126)}, {{"mode", 0}, {"attributes", {{"POSITION", 0}}}});
  meshopt["extensionsRequired"] = {"EXT_meshopt_compression"};
  EXPECT_TRUE(contains(errorOf([&] { load(meshopt, "meshopt.gltf"); }), "uses EXT_meshopt_compression, which psplat does not decode"));
}

TEST(Gltf, Version1IsRefusedAsSuch) {
  // glTF 1.0: dictionaries keyed by id, a scene named by a string, with or without an asset.
  json doc = {{"asset", {{"version", "1.0"}}},
              {"scene", "defaultScene"},
              {"scenes", {{"defaultScene", {{"nodes", {"node_1"}}}}}},
              {"nodes", {{"node_1", {{"meshes", {"mesh_1"}}}}}},
              {"meshes", {{"mesh_1", {{"primitives", json::array()}}}}}};
  EXPECT_TRUE(contains(errorOf([&] { load(doc, "v1.gltf"); }), "v1.gltf: is glTF 1.0; psplat reads glTF 2.0"));
  doc.erase("asset");
  EXPECT_TRUE(contains(errorOf([&] { load(doc, "noasset.gltf"); }), "noasset.gltf: is glTF 1.0; psplat reads glTF 2.0"));
  // Binary glTF 1.0 (KHR_binary_glTF): the .glb header says version 1.
  auto u32 = [](std::uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
  const std::string content = R"({"asset": {"version": "1.0"}})";
  const std::string glb = "glTF" + u32(1) + u32(std::uint32_t(20 + content.size())) + u32(std::uint32_t(content.size())) + u32(0) + content;
  const std::string message = errorOf([&] { Scene s; loadGltf(writeFile("v1.glb", glb), {}, s); });
  EXPECT_TRUE(contains(message, "v1.glb: is glTF 1.0; psplat reads glTF 2.0"));
}

TEST(Gltf, MeshesWithoutASceneOrNodesAreDrawnUntransformed) {
  const std::vector<float> positions = {1, 2, 3, 4, 5, 6};
  json doc = document(bytesOf(positions), {accessor(0, 2, "VEC3", 5126)}, {{"mode", 0}, {"attributes", {{"POSITION", 0}}}});
  doc.erase("scene");
  doc.erase("scenes");
  doc.erase("nodes");
  const Scene scene = load(doc, "bare.gltf");
  ASSERT_EQ(scene.splats.size(), 2u);
  EXPECT_EQ(scene.splats[1].position, glm::dvec3(4, 5, 6));
  ASSERT_EQ(scene.warnings.size(), 1u);
  EXPECT_TRUE(contains(scene.warnings[0], "bare.gltf: has meshes but no scene and no nodes; its 1 mesh is drawn untransformed"));
}

TEST(Gltf, NodesWithoutASceneAreDrawnOnceFromTheirRoots) {
  // Node 0 (translated by 10 in x) has node 1 (translated by 1 in y) as its child.
  const std::vector<float> positions = {0, 0, 0};
  json doc = document(bytesOf(positions), {accessor(0, 1, "VEC3", 5126)}, {{"mode", 0}, {"attributes", {{"POSITION", 0}}}});
  doc.erase("scene");
  doc.erase("scenes");
  doc["nodes"] = {{{"mesh", 0}, {"translation", {10.0, 0.0, 0.0}}, {"children", {1}}},
                  {{"mesh", 0}, {"translation", {0.0, 1.0, 0.0}}}};
  const Scene scene = load(doc, "roots.gltf");
  ASSERT_EQ(scene.splats.size(), 2u);  // not three: node 1 is drawn as node 0's child only
  EXPECT_EQ(scene.splats[0].position, glm::dvec3(10, 0, 0));
  EXPECT_EQ(scene.splats[1].position, glm::dvec3(10, 1, 0));
}

TEST(Gltf, FarOutPointsAreLeftOutOfTheSpacingAndTheFraming) {
  std::vector<float> positions;
  for (int i = 0; i < 100; ++i) positions.insert(positions.end(), {float(i % 10), float(i / 10), 0.0f});
  positions.insert(positions.end(), {1e33f, 0.0f, 0.0f});
  json doc = document(bytesOf(positions), {accessor(0, 101, "VEC3", 5126)}, {{"mode", 0}, {"attributes", {{"POSITION", 0}}}});
  doc["nodes"][0].erase("translation");
  Scene scene;
  loadDataFile(writeFile("far.gltf", doc.dump()), scene);
  EXPECT_EQ(scene.splats.size(), 101u);
  EXPECT_NEAR(scene.spacing, std::sqrt(81.0 + 81.0) / 10.0, 1e-12);  // the 10 x 10 grid's diagonal over sqrt(100)
  EXPECT_NEAR(scene.camera.target.x, 4.5, 1e-12);
  ASSERT_EQ(scene.warnings.size(), 1u);
  EXPECT_TRUE(contains(scene.warnings[0], "far.gltf: 1 of 101 splats lie far outside the others"));
  EXPECT_TRUE(contains(scene.warnings[0], "the spacing of its 101 points leaves out the 1 that lie far outside"));
}

TEST(Gltf, TheDefaultCameraSeesTheFrontOfTheAssetFromPlusZ) {
  // glTF: +y up, an asset's front faces +z.
  const std::vector<float> positions = {0, 0, 0, 1, 1, 1};
  json doc = document(bytesOf(positions), {accessor(0, 2, "VEC3", 5126)}, {{"mode", 0}, {"attributes", {{"POSITION", 0}}}});
  Scene scene;
  loadDataFile(writeFile("front.gltf", doc.dump()), scene);
  EXPECT_EQ(scene.camera.up, glm::dvec3(0, 1, 0));
  const glm::dvec3 fromTarget = scene.camera.eye - scene.camera.target;
  EXPECT_NEAR(glm::dot(glm::normalize(fromTarget), glm::dvec3(0, 0, 1)), 1.0, 1e-12);
}

namespace {
// One Gaussian at the origin with view-dependent colour of degree 3 (coefficient i's channel c
// is 0.05 (i + 1) (c + 1) (-1)^i), under a node turned by `rotation` (x, y, z, w).
json shGaussian(const glm::dvec4& rotation) {
  std::vector<float> data = {0, 0, 0, 0.1f, 0.1f, 0.1f, 0.8f, 0.2f, 0.4f, -0.3f};
  std::vector<json> accessors = {accessor(0, 1, "VEC3", 5126), accessor(12, 1, "VEC3", 5126),
                                 accessor(24, 1, "SCALAR", 5126), accessor(28, 1, "VEC3", 5126)};
  json attributes = {{"POSITION", 0},
                     {"KHR_gaussian_splatting:SCALE", 1},
                     {"KHR_gaussian_splatting:OPACITY", 2},
                     {"KHR_gaussian_splatting:SH_DEGREE_0_COEF_0", 3}};
  int i = 0;
  for (int l = 1; l <= 3; ++l)
    for (int n = 0; n <= 2 * l; ++n, ++i) {
      for (int c = 0; c < 3; ++c) data.push_back(float(0.05 * (i + 1) * (c + 1) * (i % 2 ? -1 : 1)));
      accessors.push_back(accessor(40 + 12 * std::size_t(i), 1, "VEC3", 5126));
      attributes["KHR_gaussian_splatting:SH_DEGREE_" + std::to_string(l) + "_COEF_" + std::to_string(n)] =
          int(accessors.size()) - 1;
    }
  json doc = document(bytesOf(data), accessors,
                      {{"mode", 0}, {"attributes", attributes}, {"extensions", {{"KHR_gaussian_splatting", json::object()}}}});
  doc["nodes"][0]["rotation"] = {rotation.x, rotation.y, rotation.z, rotation.w};
  return doc;
}
}  // namespace

TEST(Gltf, KhrGaussianSplattingShCoefficientsTurnWithTheNode) {
  const Scene local = load(shGaussian({0, 0, 0, 1}), "sh.gltf");
  ASSERT_EQ(local.shDegree, 3u);
  ASSERT_EQ(local.sh.size(), 45u);
  EXPECT_FLOAT_EQ(local.sh[3 * 4 + 1], float(0.05 * 5 * 2));  // coefficient 4 (degree 2, n = 1), green
  // A node turned by 40 degrees about (1, 2, 3): seen from world eye e, the splat shows the
  // colour the unturned file shows from R^T e (both splats at their own centres).
  const glm::dvec3 axis = glm::normalize(glm::dvec3(1, 2, 3));
  const double angle = 40.0 * M_PI / 180.0;
  const glm::dquat q = glm::angleAxis(angle, axis);
  const Scene turned = load(shGaussian({q.x, q.y, q.z, q.w}), "turned_sh.gltf");
  ASSERT_EQ(turned.sh.size(), 45u);
  const glm::dmat3 r = glm::mat3_cast(q);
  for (const glm::dvec3& eye : {glm::dvec3(0, 0, -5), glm::dvec3(3, -1, 2), glm::dvec3(-2, 4, 1)}) {
    const glm::dvec3 world = viewColour64(turned, 0, turned.splats[0].position + eye, 3);
    const glm::dvec3 expected = viewColour64(local, 0, local.splats[0].position + glm::transpose(r) * eye, 3);
    EXPECT_LT(glm::length(world - expected), 1e-5) << eye.x << " " << eye.y << " " << eye.z;
  }
  // And the turn matters: from the same world eye the two differ.
  EXPECT_GT(glm::length(viewColour64(turned, 0, glm::dvec3(3, -1, 12), 3) - viewColour64(local, 0, glm::dvec3(3, -1, 12), 3)), 1e-2);
}

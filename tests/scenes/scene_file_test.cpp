// Scene files' explicit splats with a "covariance": ellipsoidal kernels in scene.shapes.
#include "scenes/scene_loader.h"

#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "model/ellipsoid.h"
#include "tests/common/test_files.h"

using namespace psplat;
using namespace psplat::test;
using nlohmann::json;

namespace {

}  // namespace

TEST(SceneFile, CovarianceGivesAnEllipsoidAndTheOtherSplatsSpheres) {
  const std::string path = writeFile("cov.json", R"({"kernel": {"radius": 0.5}, "splats": [
      {"position": [0, 0, 0], "covariance": [0.04, 0.01, 0.0, 0.09, -0.02, 0.16]},
      {"position": [1, 0, 0], "covariance": [[0.25, 0, 0], [0, 0.01, 0], [0, 0, 0.01]]},
      {"position": [2, 0, 0]},
      {"position": [3, 0, 0], "radius": 0.3}]})");
  const Scene scene = loadScene(path);
  ASSERT_EQ(scene.splats.size(), 4u);
  ASSERT_EQ(scene.shapes.size(), 4u);
  // [xx, xy, xz, yy, yz, zz]
  const glm::dmat3 first(0.04, 0.01, 0.0, 0.01, 0.09, -0.02, 0.0, -0.02, 0.16);
  EXPECT_LT(largestDifference(gaussianCovariance(scene.shapes[0]), first), 1e-6);
  EXPECT_FLOAT_EQ(scene.splats[0].radius, float(largestRadius(scene.shapes[0])));
  EXPECT_NEAR(scene.splats[1].radius, 3.0 * 0.5, 1e-6);  // 3 sigma along x
  EXPECT_NEAR(scene.shapes[1].radii[0] * scene.shapes[1].radii[1] * scene.shapes[1].radii[2], 27.0 * 0.5 * 0.1 * 0.1, 1e-6);
  EXPECT_EQ(scene.shapes[2].radii, glm::vec3(0.5f));  // the kernel's radius, made the splat's own
  EXPECT_FLOAT_EQ(scene.splats[2].radius, 0.5f);
  EXPECT_EQ(scene.shapes[3].radii, glm::vec3(0.3f));
}

TEST(SceneFile, SplatsWithoutCovarianceStaySpherical) {
  const Scene scene = loadScene(writeFile("plain.json", R"({"splats": [{"position": [0, 0, 0]}]})"));
  EXPECT_TRUE(scene.shapes.empty());
  EXPECT_EQ(scene.splats[0].radius, 0.0f);
}

TEST(SceneFile, SplatsAfterASourceWithShapesGetSpheres) {
  // A rotated Gaussian PLY, then an explicit splat: one shape per splat.
  std::vector<float> record = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, std::log(0.1f), std::log(0.2f), std::log(0.3f), 1, 0, 0, 0};
  std::string header = "ply\nformat binary_little_endian 1.0\nelement vertex 1\n";
  for (const char* name : {"x", "y", "z", "nx", "ny", "nz", "f_dc_0", "f_dc_1", "f_dc_2", "opacity", "scale_0", "scale_1",
                           "scale_2", "rot_0", "rot_1", "rot_2", "rot_3"})
    header += std::string("property float ") + name + "\n";
  writeFile("one.ply", header + "end_header\n" + bytesOf(record));
  const Scene scene =
      loadScene(writeFile("mixed.json", R"({"source": {"file": "one.ply"}, "splats": [{"position": [5, 0, 0]}]})"));
  ASSERT_EQ(scene.splats.size(), 2u);
  ASSERT_EQ(scene.shapes.size(), 2u);
  EXPECT_NEAR(scene.shapes[0].radii[2], 0.9, 1e-6);
  EXPECT_EQ(scene.shapes[1].radii, glm::vec3(float(scene.kernel.radius)));
  EXPECT_FLOAT_EQ(scene.splats[1].radius, float(scene.kernel.radius));
}

TEST(SceneFile, BadCovariancesAreErrorsNamingTheField) {
  auto message = [](const char* name, const std::string& splats) {
    return errorOf([&] { loadScene(writeFile(name, R"({"splats": [{"position": [0, 0, 0]}, )" + splats + "]}")); });
  };
  EXPECT_TRUE(contains(message("indefinite.json", R"({"position": [1, 0, 0], "covariance": [1, 0, 0, -1, 0, 1]})"),
                       "indefinite.json: field splats[1].covariance is not positive definite"));
  EXPECT_TRUE(contains(message("singular.json", R"({"position": [1, 0, 0], "covariance": [1, 1, 0, 1, 0, 1]})"),
                       "singular.json: field splats[1].covariance is not positive definite"));
  EXPECT_TRUE(contains(message("short.json", R"({"position": [1, 0, 0], "covariance": [1, 0, 0, 1, 0]})"),
                       "short.json: field splats[1].covariance must be 6 numbers [xx, xy, xz, yy, yz, zz] or a 3 x 3 array"));
  EXPECT_TRUE(contains(message("ragged.json", R"({"position": [1, 0, 0], "covariance": [[1, 0, 0], [0, 1], [0, 0, 1]]})"),
                       "ragged.json: field splats[1].covariance must be 6 numbers"));
  EXPECT_TRUE(contains(message("text.json", R"({"position": [1, 0, 0], "covariance": [1, 0, 0, 1, 0, "a"]})"),
                       "text.json: field splats[1].covariance must be 6 numbers"));
  EXPECT_TRUE(contains(message("asym.json", R"({"position": [1, 0, 0], "covariance": [[1, 0.5, 0], [0, 1, 0], [0, 0, 1]]})"),
                       "asym.json: field splats[1].covariance is not symmetric"));
  EXPECT_TRUE(contains(message("both.json", R"({"position": [1, 0, 0], "radius": 1, "covariance": [1, 0, 0, 1, 0, 1]})"),
                       "both.json: field splats[1].covariance is given together with radius"));
}

TEST(SceneFile, NonFiniteCovarianceIsAnError) {
  // NaN is not JSON; a document built in memory (as a host may hand one over) can hold it.
  const json document = {{"splats", {{{"position", {0, 0, 0}}, {"covariance", {1.0, 0.0, 0.0, NAN, 0.0, 1.0}}}}}};
  const std::string message = errorOf([&] { parseSceneJson(document, "nan.json", ""); });
  EXPECT_TRUE(contains(message, "nan.json: field splats[0].covariance is not finite"));
}

TEST(SceneFile, AnOrthographicCameraReadsItsHeight) {
  const Scene scene = loadScene(writeFile("ortho.json", R"({"splats": [{"position": [0, 0, 0]}],
    "camera": {"eye": [0, 0, -5], "target": [0, 0, 0], "projection": "orthographic", "ortho_height": 12.5}})"));
  EXPECT_EQ(scene.camera.projection, Projection::Orthographic);
  EXPECT_EQ(scene.camera.orthoHeight, 12.5);
  const Scene pinhole = loadScene(writeFile("pinhole.json", R"({"splats": [{"position": [0, 0, 0]}],
    "camera": {"eye": [0, 0, -5], "projection": "perspective", "fov_y_deg": 40}})"));
  EXPECT_EQ(pinhole.camera.projection, Projection::Perspective);
  EXPECT_EQ(pinhole.camera.fovYDeg, 40.0);
}

TEST(SceneFile, BadProjectionsAreErrorsNamingTheFieldAndValue) {
  auto message = [](const char* name, const std::string& camera) {
    return errorOf([&] { loadScene(writeFile(name, R"({"splats": [{"position": [0, 0, 0]}], "camera": )" + camera + "}")); });
  };
  EXPECT_TRUE(contains(message("fisheye.json", R"({"projection": "fisheye"})"),
                       "fisheye.json: field camera.projection is \"fisheye\"; psplat does not draw fisheye projections "
                       "yet, only perspective or orthographic"));
  EXPECT_TRUE(contains(message("panorama.json", R"({"projection": "equirectangular"})"),
                       "field camera.projection is \"equirectangular\"; psplat does not draw equirectangular"));
  EXPECT_TRUE(contains(message("pinhole.json", R"({"projection": "pinhole"})"),
                       "field camera.projection is \"pinhole\"; it must be perspective or orthographic"));
  EXPECT_TRUE(contains(message("noheight.json", R"({"projection": "orthographic"})"),
                       "field camera.ortho_height is missing; an orthographic camera needs the world height its image covers"));
  EXPECT_TRUE(contains(message("zero.json", R"({"projection": "orthographic", "ortho_height": 0})"),
                       "field camera.ortho_height is 0.000000; it must be a positive finite number of world units"));
  EXPECT_TRUE(contains(message("fov.json", R"({"projection": "orthographic", "ortho_height": 3, "fov_y_deg": 30})"),
                       "field camera.fov_y_deg is given for an orthographic camera"));
  EXPECT_TRUE(contains(message("stray.json", R"({"ortho_height": 3})"),
                       "field camera.ortho_height is given for a perspective camera"));
}

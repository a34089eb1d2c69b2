// Scene files naming a "source", data files named alone, the terrain, and the shared data sets.
#include "scenes/sources.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "model/ellipsoid.h"
#include "scenes/loaders/classification.h"
#include "scenes/scene_loader.h"
#include "tests/common/test_files.h"

using namespace psplat;
using namespace psplat::test;

namespace {

std::string nrrdHeader(const std::string& type, const std::string& sizes, int dimension) {
  return "NRRD0004\ntype: " + type + "\ndimension: " + std::to_string(dimension) + "\nsizes: " + sizes +
         "\nencoding: raw\nendian: little\n\n";
}

// A 3x3 height field, spacing 10 x 20 m, one 50 m peak in the middle.
std::string peakTerrain() {
  std::vector<std::int16_t> h(9, 0);
  h[4] = 50;
  return "NRRD0004\ntype: int16\ndimension: 2\nsizes: 3 3\nspacings: 10 20\nencoding: raw\nendian: little\n\n" + bytesOf(h);
}

bool haveSharedData() { return std::filesystem::exists(sharedData("ct_head.nrrd")); }

}  // namespace

TEST(Sources, RecognisesDataFilesByExtension) {
  for (const char* name : {"a.nrrd", "a.nhdr", "a.nii", "A.NII.GZ", "a.inv3", "a.npz", "a.ply", "a.gltf", "a.glb"})
    EXPECT_TRUE(isDataFile(name)) << name;
  for (const char* name : {"a.json", "checkerboard", "a.gz", "a.png"}) EXPECT_FALSE(isDataFile(name)) << name;
}

TEST(Sources, TerrainFillsTheHolesBesideTallColumns) {
  const std::string path = writeFile("peak.nrrd", peakTerrain());
  Scene scene = loadScene(path);
  // 9 columns, plus the peak's column stacked down toward its lowest neighbour at 0 m, one
  // vertical step (the smaller spacing, 10 m) apart: 40, 30, 20, 10.
  EXPECT_EQ(scene.splats.size(), 9u + 4u);
  std::size_t atPeakColumn = 0;
  for (const Splat& s : scene.splats) atPeakColumn += s.position.x == 10.0 && s.position.z == 20.0;
  EXPECT_EQ(atPeakColumn, 5u);
  EXPECT_DOUBLE_EQ(scene.spacing, 20.0);
  EXPECT_LT(scene.camera.eye.z, 0.0);  // the fly-over camera starts before the near edge
}

TEST(Sources, SceneFileSourceWithTerrainOptions) {
  writeFile("peak.nrrd", peakTerrain());
  const std::string path = writeFile("terrain.json", R"({"source": {"file": "peak.nrrd",
      "terrain": {"fill_holes": false, "height_scale": 2}},
      "camera": {"eye": [0, 500, -100], "target": [10, 0, 20]}})");
  const Scene scene = loadScene(path);
  EXPECT_EQ(scene.splats.size(), 9u);
  double top = 0.0;
  for (const Splat& s : scene.splats) top = std::max(top, s.position.y);
  EXPECT_DOUBLE_EQ(top, 100.0);
  EXPECT_EQ(scene.camera.eye, glm::dvec3(0, 500, -100));  // the scene file's camera wins
  EXPECT_EQ(scene.name, path);
}

TEST(Sources, TerrainColouredByAnImageOfTheSameGrid) {
  writeFile("peak.nrrd", peakTerrain());
  std::vector<std::uint8_t> rgb;
  for (int n = 0; n < 9; ++n) rgb.insert(rgb.end(), {std::uint8_t(n * 10), 255, 0});
  writeFile("photo.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 3 3 3\nkinds: RGB-color domain domain\n"
                          "encoding: raw\n\n" + bytesOf(rgb));
  const Scene scene = loadScene(writeFile("photo.json", R"({"source": {"file": "peak.nrrd", "terrain": {
      "color_file": "photo.nrrd", "fill_holes": false, "shading": {"ambient": 1, "diffuse": 0}}}})"));
  ASSERT_EQ(scene.splats.size(), 9u);
  EXPECT_NEAR(scene.splats[5].color.x, 50.0 / 255.0, 1e-6);  // sample (2, 1): the sixth pixel
  EXPECT_FLOAT_EQ(scene.splats[5].color.y, 1.0f);
  writeFile("small.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 3 2 2\nkinds: RGB-color domain domain\n"
                          "encoding: raw\n\n" + std::string(12, '\0'));
  EXPECT_TRUE(contains(errorOf([&] {
                         loadScene(writeFile("bad.json", R"({"source": {"file": "peak.nrrd", "terrain": {"color_file": "small.nrrd"}}})"));
                       }),
                       "small.nrrd: the terrain colour image must be 3 x 3 x 3 to match the height field"));
}

TEST(Sources, VolumeWithATransferFunctionFromTheSceneFile) {
  std::vector<std::uint8_t> v(4 * 4 * 4, 0);
  v[1 + 4 * (1 + 4 * 1)] = 200;
  writeFile("dot.nrrd", nrrdHeader("uchar", "4 4 4", 3) + bytesOf(v));
  const std::string path = writeFile("dot.json", R"({"source": {"file": "dot.nrrd", "transfer_function": {
      "opacity": [[0, 0], [100, 1]], "gradient_opacity": [[0, 1]], "color": [[0, [0, 1, 0]]], "threshold": 0.5},
      "shading": {"ambient": 1, "diffuse": 0}}})");
  const Scene scene = loadScene(path);
  ASSERT_EQ(scene.splats.size(), 1u);
  EXPECT_EQ(scene.splats[0].position, glm::dvec3(1, 1, 1));
  EXPECT_EQ(scene.splats[0].color, glm::vec3(0, 1, 0));
  EXPECT_TRUE(scene.warnings.empty());
  EXPECT_TRUE(scene.shapes.empty());  // isotropic: spherical kernels, as before
  EXPECT_EQ(scene.splats[0].radius, 0.0f);
  EXPECT_DOUBLE_EQ(scene.spacing, 1.0);
}

namespace {

// A 4^3 volume with one bright voxel at (1, 1, 1), and a scene file that classifies it alone.
std::string dotVolume(const std::string& geometry) {
  std::vector<std::uint8_t> v(4 * 4 * 4, 0);
  v[1 + 4 * (1 + 4 * 1)] = 200;
  return "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 4 4 4\n" + geometry + "encoding: raw\n\n" + bytesOf(v);
}

std::string dotScene(const std::string& file, const std::string& extra = "") {
  return R"({"source": {"file": ")" + file + R"(", "transfer_function": {
      "opacity": [[0, 0], [100, 1]], "gradient_opacity": [[0, 1]], "threshold": 0.5}})" + extra + "}";
}

}  // namespace

TEST(Sources, AnisotropicVolumeGetsEllipsoidsOfTwoSpacingsPerAxis) {
  writeFile("aniso.nrrd", dotVolume("spacings: 0.5 1 1.5\n"));
  const Scene scene = loadScene(writeFile("aniso.json", dotScene("aniso.nrrd")));
  ASSERT_EQ(scene.splats.size(), 1u);
  ASSERT_EQ(scene.shapes.size(), 1u);
  EXPECT_EQ(scene.splats[0].position, glm::dvec3(0.5, 1.0, 1.5));
  const SplatShape& shape = scene.shapes[0];
  const double spacings[3] = {0.5, 1.0, 1.5};
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(shape.radii[a], 2.0 * spacings[a], 1e-6) << a;
    EXPECT_NEAR(std::abs(shape.axes[a][a]), 1.0, 1e-6) << a;  // along the volume's axes
  }
  EXPECT_FLOAT_EQ(scene.splats[0].radius, 3.0f);  // the largest semi-axis
  EXPECT_DOUBLE_EQ(scene.spacing, 0.5);           // the smallest spacing
  EXPECT_DOUBLE_EQ(scene.kernel.radius, 1.0);
}

TEST(Sources, SpaceDirectionsThatAreNotOrthogonalGiveEllipsoids) {
  writeFile("skew.nrrd", dotVolume("space dimension: 3\nspace directions: (1,0,0) (0.6,0.8,0) (0,0,1)\n"));
  const Scene scene = loadScene(writeFile("skew.json", dotScene("skew.nrrd")));
  ASSERT_EQ(scene.shapes.size(), 1u);
  EXPECT_GT(largestRadius(scene.shapes[0]), 2.0 + 0.1);  // the sheared pair spans more than a sphere
  EXPECT_LT(smallestRadius(scene.shapes[0]), 2.0 - 0.1);
  EXPECT_DOUBLE_EQ(scene.spacing, 1.0);
}

TEST(Sources, SceneKernelRadiusResizesAVolumesEllipsoids) {
  writeFile("aniso.nrrd", dotVolume("spacings: 0.5 1 1.5\n"));
  const Scene scene = loadScene(writeFile("wide.json", dotScene("aniso.nrrd", R"(, "kernel": {"radius": 2})")));
  ASSERT_EQ(scene.shapes.size(), 1u);
  // Radius 2 is four of the finest spacing: every axis's support doubles.
  EXPECT_NEAR(scene.shapes[0].radii[0], 2.0, 1e-6);
  EXPECT_NEAR(scene.shapes[0].radii[2], 6.0, 1e-6);
  EXPECT_FLOAT_EQ(scene.splats[0].radius, 6.0f);
  EXPECT_DOUBLE_EQ(scene.kernel.radius, 2.0);
}

TEST(Sources, APatientSpaceIsSeenFromAnteriorWithSuperiorUp) {
  // LPS: anterior is -y, superior +z; RAS: anterior +y. The dot is at (1, 1, 1).
  const std::string directions = "space directions: (1,0,0) (0,1,0) (0,0,1)\n";
  struct Case {
    const char* space;
    glm::dvec3 anterior;
  };
  for (const Case& c : {Case{"left-posterior-superior", {0, -1, 0}}, Case{"RAS", {0, 1, 0}}, Case{"left-anterior-superior", {0, 1, 0}}}) {
    writeFile("patient.nrrd", dotVolume(std::string("space: ") + c.space + "\n" + directions));
    const Scene scene = loadScene(writeFile("patient.json", dotScene("patient.nrrd")));
    ASSERT_EQ(scene.splats.size(), 1u) << c.space;
    EXPECT_EQ(scene.camera.up, glm::dvec3(0, 0, 1)) << c.space;
    EXPECT_EQ(scene.camera.target, glm::dvec3(1, 1, 1)) << c.space;
    // The eye is on the anterior side, looking toward posterior.
    const glm::dvec3 fromTarget = scene.camera.eye - scene.camera.target;
    EXPECT_NEAR(glm::dot(glm::normalize(fromTarget), c.anterior), 1.0, 1e-12) << c.space;
  }
  // No space, or one with no anatomy (scanner-xyz): today's default, along +z with +y up.
  for (const char* geometry : {"spacings: 1 1 1\n", "space: scanner-xyz\nspace directions: (1,0,0) (0,1,0) (0,0,1)\n"}) {
    writeFile("plain.nrrd", dotVolume(geometry));
    const Scene scene = loadScene(writeFile("plain.json", dotScene("plain.nrrd")));
    EXPECT_EQ(scene.camera.up, glm::dvec3(0, 1, 0)) << geometry;
    const glm::dvec3 fromTarget = scene.camera.eye - scene.camera.target;
    EXPECT_NEAR(glm::dot(glm::normalize(fromTarget), glm::dvec3(0, 0, -1)), 1.0, 1e-12) << geometry;
  }
}

TEST(Sources, TheDefaultLightTurnsWithAPatientView) {
  // Density rising along z (normals -z, facing the default viewer at -z), and, in LPS, along y
  // (normals -y, facing the anterior viewer): each surface faces its viewer alike, and with the
  // default light turned with the view it is shaded alike (|n . light| = 0.8 / |light| in both;
  // the light unturned would give 0.5 / |light| in LPS).
  auto ramp = [](int axis) {
    std::vector<std::uint8_t> v(27);
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) v[std::size_t(i + 3 * (j + 3 * k))] = std::uint8_t(100 * (axis == 1 ? j : k));
    return bytesOf(v);
  };
  const std::string tf = R"(, "transfer_function": {"opacity": [[0, 0], [100, 1]], "gradient_opacity": [[0, 1]],
      "color": [[0, [1, 1, 1]]], "threshold": 0.5}}})";
  auto load = [&](const std::string& name, const std::string& geometry, int axis) {
    writeFile(name + ".nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 3 3 3\n" + geometry + "encoding: raw\n\n" + ramp(axis));
    return loadScene(writeFile(name + ".json", R"({"source": {"file": ")" + name + R"(.nrrd")" + tf));
  };
  const Scene patient = load("lps", "space: LPS\nspace directions: (1,0,0) (0,1,0) (0,0,1)\n", 1);
  const Scene plain = load("xyz", "spacings: 1 1 1\n", 2);
  ASSERT_FALSE(patient.splats.empty());
  ASSERT_FALSE(plain.splats.empty());
  EXPECT_EQ(patient.splats[0].normal, glm::vec3(0, -1, 0));
  EXPECT_EQ(plain.splats[0].normal, glm::vec3(0, 0, -1));
  const Shading defaults;
  const float expected = float(defaults.ambient + defaults.diffuse * 0.8 / glm::length(defaults.light));
  EXPECT_NEAR(plain.splats[0].color.x, expected, 1e-6);
  EXPECT_NEAR(patient.splats[0].color.x, expected, 1e-6);
}

TEST(Sources, EmptyClassificationLoadsWithAWarning) {
  std::vector<std::uint8_t> v(8, 7);  // constant: nothing to separate
  const std::string path = writeFile("flat.nrrd", nrrdHeader("uchar", "2 2 2", 3) + bytesOf(v));
  const Scene scene = loadScene(path);
  EXPECT_TRUE(scene.splats.empty());
  ASSERT_EQ(scene.warnings.size(), 1u);
  EXPECT_TRUE(contains(scene.warnings[0], "flat.nrrd: no voxel has t"));
  EXPECT_TRUE(contains(scene.warnings[0], "renders empty"));
}

TEST(Sources, SourceFieldsAreCheckedWithTheirPath) {
  writeFile("p.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
                     "end_header\n0 0 0\n");
  EXPECT_TRUE(contains(errorOf([&] { loadScene(writeFile("a.json", R"({"source": {"file": "p.ply", "terrain": {}}})")); }),
              "field source.terrain applies to volumes, height fields and glTF meshes only"));
  EXPECT_TRUE(contains(errorOf([&] { loadScene(writeFile("b.json", R"({"source": {"file": "nothere.nrrd"}})")); }),
              "which does not exist"));
  EXPECT_TRUE(contains(
      errorOf([&] {
        loadScene(writeFile("e.json", R"({"source": {"file": "/usr/share/matplotlib/mpl-data/sample_data/none.npz"}})"));
      }),
      "e.json: field source.file names \"/usr/share/matplotlib/mpl-data/sample_data/none.npz\", which does not exist "
      "(Debian package python-matplotlib-data holds it; ./setup.sh --data installs it)"));
  EXPECT_TRUE(contains(errorOf([&] { loadScene(writeFile("c.json", R"({"source": {"file": "p.ply", "colour": 1}})")); }),
              "unknown field source.colour"));
  EXPECT_TRUE(contains(errorOf([&] { loadScene(writeFile("d.json", R"({"source": {"file": "p.txt"}})")); }),
              "not a data file psplat reads"));
}

TEST(SharedData, HeadCtLoadsWithItsSpacingAndAFewHundredThousandSplats) {
  if (!haveSharedData()) GTEST_SKIP() << "shared data not found at " << sharedData("");
  const Scene scene = loadScene(sharedData("ct_head.nrrd"));
  EXPECT_DOUBLE_EQ(scene.spacing, 0.9570312);  // the smallest of 0.957, 0.957, 1.5: kernels are ellipsoids
  ASSERT_EQ(scene.shapes.size(), scene.splats.size());
  EXPECT_NEAR(scene.shapes.front().radii.z, 2.0 * 1.5, 1e-5);
  EXPECT_GT(scene.splats.size(), 50000u);
  EXPECT_LE(scene.splats.size(), 300000u);
  glm::dvec3 hi(-INFINITY);
  for (const Splat& s : scene.splats) hi = glm::max(hi, s.position);
  EXPECT_LE(hi.z, 107 * 1.5 + 1e-9);  // positions follow the anisotropic spacing
  EXPECT_GT(hi.z, 100.0);
}

TEST(SharedData, ConfocalStackAndTerrainLoad) {
  if (!haveSharedData()) GTEST_SKIP() << "shared data not found at " << sharedData("");
  const Scene nuclei = loadScene(sharedData("confocal_nuclei.nrrd"));
  EXPECT_GT(nuclei.splats.size(), 10000u);
  EXPECT_LE(nuclei.splats.size(), 300000u);
  EXPECT_DOUBLE_EQ(nuclei.spacing, 0.26);  // the smallest of 0.26, 0.26, 0.29
  EXPECT_EQ(nuclei.shapes.size(), nuclei.splats.size());
  const Scene terrain = loadScene(sharedData("terrain_jacksboro_dem.nrrd"));
  EXPECT_GT(terrain.splats.size(), 403u * 344u);  // every column, plus the hole fillers
  EXPECT_DOUBLE_EQ(terrain.spacing, 92.5);
}

TEST(Sources, TheCheckerboardSceneFileLoadsWithoutSharedData) {
  // The paper's Fig. 7 is generated: it needs no data, so it runs in every clone.
  const Scene scene = loadScene(std::string(PSPLAT_SOURCE_DIR) + "/scenes/checkerboard.json");
  EXPECT_EQ(scene.splats.size(), 498u * 398u);
  EXPECT_EQ(scene.image.width, 256u);
}

TEST(SharedData, ConfocalSceneFileLoads) {
  if (!haveSharedData()) GTEST_SKIP() << "shared data not found at " << sharedData("");
  const Scene scene = loadScene(std::string(PSPLAT_SOURCE_DIR) + "/scenes/confocal_nuclei.json");
  EXPECT_FALSE(scene.splats.empty());
  EXPECT_LE(scene.splats.size(), 400000u);
}

namespace {

const char* const kCranium = "/usr/share/doc/invesalius-examples/examples/Cranium.inv3";
const char* const kJacksboro = "/usr/share/matplotlib/mpl-data/sample_data/jacksboro_fault_dem.npz";

nlohmann::json sceneDocument(const std::string& name) {
  std::ifstream in(std::string(PSPLAT_SOURCE_DIR) + "/scenes/" + name);
  return nlohmann::json::parse(in);
}

// The scene file as it was when it read the shared NRRD: its source file replaced, and the
// fields only the package's file needs removed.
Scene asSharedNrrd(nlohmann::json document, const std::string& nrrd) {
  nlohmann::json& source = document["source"];
  source["file"] = sharedData(nrrd);
  source.erase("array");
  if (source.contains("terrain")) source["terrain"].erase("spacing");
  return parseSceneJson(document, nrrd + " scene", "");
}

void expectSameScene(const Scene& a, const Scene& b) {
  ASSERT_EQ(a.splats.size(), b.splats.size());
  std::size_t different = 0;
  for (std::size_t i = 0; i < a.splats.size(); ++i)
    different += a.splats[i].position != b.splats[i].position || a.splats[i].color != b.splats[i].color ||
                 a.splats[i].alpha != b.splats[i].alpha || a.splats[i].radius != b.splats[i].radius ||
                 a.splats[i].normal != b.splats[i].normal;
  EXPECT_EQ(different, 0u) << "splats differ";
  ASSERT_EQ(a.shapes.size(), b.shapes.size());
  for (std::size_t i = 0; i < a.shapes.size(); ++i) {
    EXPECT_EQ(a.shapes[i].radii, b.shapes[i].radii);
    if (a.shapes[i].radii != b.shapes[i].radii) break;
  }
  EXPECT_EQ(a.spacing, b.spacing);
  EXPECT_EQ(a.kernel.radius, b.kernel.radius);
  EXPECT_EQ(a.camera.eye, b.camera.eye);
  EXPECT_EQ(a.camera.target, b.camera.target);
  EXPECT_EQ(a.image.width, b.image.width);
  EXPECT_EQ(a.warnings.size(), b.warnings.size());  // they name different files
}

}  // namespace

TEST(DebianData, HeadCtSceneFileReadsTheInVesaliusSample) {
  if (!std::filesystem::exists(kCranium))
    GTEST_SKIP() << kCranium << " is not installed (Debian package invesalius-examples; ./setup.sh --data)";
  const Scene scene = loadScene(std::string(PSPLAT_SOURCE_DIR) + "/scenes/head_ct.json");
  EXPECT_EQ(scene.splats.size(), 250000u);  // max_splats
  EXPECT_DOUBLE_EQ(scene.spacing, 0.9570312);
  if (!haveSharedData()) GTEST_SKIP() << "shared data not found at " << sharedData("") << ", nothing to compare with";
  expectSameScene(scene, asSharedNrrd(sceneDocument("head_ct.json"), "ct_head.nrrd"));
}

TEST(DebianData, TerrainSceneFileReadsMatplotlibsSampleDem) {
  if (!std::filesystem::exists(kJacksboro))
    GTEST_SKIP() << kJacksboro << " is not installed (Debian package python-matplotlib-data; ./setup.sh --data)";
  const Scene scene = loadScene(std::string(PSPLAT_SOURCE_DIR) + "/scenes/terrain.json");
  EXPECT_EQ(scene.splats.size(), 182821u);  // scenes/README.md's count
  EXPECT_DOUBLE_EQ(scene.spacing, 92.5);    // terrain.spacing [74.5, 92.5], as the NRRD's spacings
  if (!haveSharedData()) GTEST_SKIP() << "shared data not found at " << sharedData("") << ", nothing to compare with";
  expectSameScene(scene, asSharedNrrd(sceneDocument("terrain.json"), "terrain_jacksboro_dem.nrrd"));
}

#include "scenes/loaders/ply.h"

#include <algorithm>
#include <cmath>

#include "model/ellipsoid.h"
#include "scenes/scene_loader.h"

#include <gtest/gtest.h>

#include "tests/common/gaussian_files.h"
#include "tests/common/test_files.h"

using namespace psplat;
using namespace psplat::test;

namespace {
// The sentence loadPly throws for `text`, written to the file `name`.
std::string plyError(const std::string& name, const std::string& text) {
  return errorOf([&] {
    Scene s;
    loadPly(writeFile(name, text), s);
  });
}
}  // namespace

TEST(Ply, ReadsAsciiWithColourNormalsAndRadius) {
  const std::string path = writeFile("a.ply",
                                     "ply\nformat ascii 1.0\ncomment test\nelement vertex 2\nproperty float x\n"
                                     "property float y\nproperty float z\nproperty uchar red\nproperty uchar green\n"
                                     "property uchar blue\nproperty float nx\nproperty float ny\nproperty float nz\n"
                                     "property float radius\nelement face 1\nproperty list uchar int vertex_indices\n"
                                     "end_header\n1 2 3 255 0 51 0 0 2 0.5\n-1 0 0 0 255 0 1 0 0 0.25\n3 0 1 1\n");
  Scene scene;
  loadPly(path, scene);
  ASSERT_EQ(scene.splats.size(), 2u);
  EXPECT_EQ(scene.splats[0].position, glm::dvec3(1, 2, 3));
  EXPECT_FLOAT_EQ(scene.splats[0].color.z, 0.2f);
  EXPECT_EQ(scene.splats[0].normal, glm::vec3(0, 0, 1));
  EXPECT_FLOAT_EQ(scene.splats[1].radius, 0.25f);
}

TEST(Ply, ReadsBinaryBigEndian) {
  std::string body;
  auto putBig = [&](float f) {
    std::uint32_t u;
    std::memcpy(&u, &f, 4);
    for (int s = 24; s >= 0; s -= 8) body += char((u >> s) & 0xff);
  };
  putBig(1.0f), putBig(-2.0f), putBig(4.5f);
  const std::string path = writeFile("b.ply", "ply\nformat binary_big_endian 1.0\nelement vertex 1\nproperty float x\n"
                                              "property float y\nproperty float z\nend_header\n" + body);
  Scene scene;
  loadPly(path, scene);
  ASSERT_EQ(scene.splats.size(), 1u);
  EXPECT_EQ(scene.splats[0].position, glm::dvec3(1.0, -2.0, 4.5));
}

namespace {

glm::vec3 logOf(const glm::dvec3& sigma) { return glm::vec3(glm::log(sigma)); }

}  // namespace

TEST(Ply, MapsGaussianSplattingColourOpacityAndKernel) {
  // f_dc = (1, 0, 0), opacity logit 0 (alpha 0.5), scales 0.1, 0.2, 0.4, no rotation.
  GaussianPoint r;
  r.dc = {1, 0, 0};
  r.logScale = logOf({0.1, 0.2, 0.4});
  Scene scene;
  scene.kernel.type = KernelType::Cubic;
  loadPly(writeFile("gs.ply", gaussianPly({r})), scene);
  ASSERT_EQ(scene.splats.size(), 1u);
  const Splat& s = scene.splats[0];
  EXPECT_NEAR(s.color.x, 0.5 + kShC0 * 1.0, 1e-6);
  EXPECT_NEAR(s.color.y, 0.5, 1e-6);
  EXPECT_NEAR(s.alpha, 0.5, 1e-6);
  EXPECT_NEAR(s.radius, 3.0 * 0.4, 1e-5);  // the largest semi-axis: 3 sigma along the widest axis
  EXPECT_EQ(scene.kernel.type, KernelType::Gaussian);
  ASSERT_EQ(scene.shapes.size(), 1u);
  EXPECT_NEAR(scene.shapes[0].radii.x, 0.3, 1e-6);
  EXPECT_NEAR(scene.shapes[0].radii.z, 1.2, 1e-6);
}

TEST(Ply, RotatedAnisotropicGaussianBecomesItsEllipsoid) {
  // sigma (0.1, 0.2, 0.4) turned by 50 degrees about (1, 2, 2) / 3, the quaternion stored at
  // twice unit length (3DGS files hold them unnormalised).
  const glm::dvec3 sigma(0.1, 0.2, 0.4), axis = glm::dvec3(1, 2, 2) / 3.0;
  const double angle = 50.0 * M_PI / 180.0;
  GaussianPoint record;
  record.position = {1, 2, 3};
  record.logScale = logOf(sigma);
  const glm::dvec3 xyz = 2.0 * std::sin(0.5 * angle) * axis;
  record.rotation = glm::vec4(float(2.0 * std::cos(0.5 * angle)), float(xyz.x), float(xyz.y), float(xyz.z));
  Scene scene;
  loadPly(writeFile("rotated.ply", gaussianPly({record})), scene);
  ASSERT_EQ(scene.splats.size(), 1u);
  ASSERT_EQ(scene.shapes.size(), 1u);
  // Rodrigues' rotation, independent of the quaternion code.
  const glm::dmat3 k(0, axis.z, -axis.y, -axis.z, 0, axis.x, axis.y, -axis.x, 0);
  const glm::dmat3 rotation = glm::dmat3(1.0) + std::sin(angle) * k + (1.0 - std::cos(angle)) * (k * k);
  const glm::dmat3 expected =
      rotation * glm::dmat3(sigma.x * sigma.x, 0, 0, 0, sigma.y * sigma.y, 0, 0, 0, sigma.z * sigma.z) * glm::transpose(rotation);
  EXPECT_LT(largestDifference(gaussianCovariance(scene.shapes[0]), expected), 1e-6);
  // The widest axis is the rotated z axis.
  const glm::dvec3 widest = rotation[2];
  EXPECT_NEAR(std::abs(glm::dot(glm::dvec3(scene.shapes[0].axes[2]), widest)), 1.0, 1e-6);
  EXPECT_NEAR(scene.splats[0].radius, 3.0 * 0.4, 1e-6);
  EXPECT_FLOAT_EQ(scene.splats[0].radius, float(largestRadius(scene.shapes[0])));
}

TEST(Ply, IsotropicGaussiansKeepTheirRadiusAndSpacing) {
  // sigma 0.2, 0.3 and 0.5: the radius was 3 cbrt(sx sy sz) = 3 sigma, and the spacing half the median.
  std::vector<GaussianPoint> records(3);
  const double sigmas[3] = {0.2, 0.3, 0.5};
  for (int i = 0; i < 3; ++i) {
    records[std::size_t(i)].position = {float(i), 0, 0};
    records[std::size_t(i)].logScale = logOf(glm::dvec3(sigmas[i]));
    records[std::size_t(i)].rotation = {0.3f, 0.1f, -0.5f, 0.8f};  // irrelevant to a sphere
  }
  Scene scene;
  loadPly(writeFile("iso.ply", gaussianPly(records)), scene);
  ASSERT_EQ(scene.splats.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    const double before = 3.0 * std::cbrt(sigmas[i] * sigmas[i] * sigmas[i]);
    EXPECT_NEAR(scene.splats[std::size_t(i)].radius, before, 1e-6);
    EXPECT_NEAR(smallestRadius(scene.shapes[std::size_t(i)]), before, 1e-6);
  }
  EXPECT_NEAR(scene.spacing, 0.5 * 3.0 * 0.3, 1e-6);
  EXPECT_NEAR(scene.kernel.radius, 2.0 * 0.5 * 3.0 * 0.3, 1e-6);
}

TEST(Ply, ScalesWithoutRotationsAreAxisAligned) {
  GaussianPoint r;
  r.logScale = logOf({0.4, 0.1, 0.2});
  Scene scene;
  loadPly(writeFile("aligned.ply", gaussianPly({r}, false)), scene);
  ASSERT_EQ(scene.shapes.size(), 1u);
  const SplatShape& shape = scene.shapes[0];
  EXPECT_EQ(shape.axes[0], glm::vec3(1, 0, 0));
  EXPECT_EQ(shape.axes[1], glm::vec3(0, 1, 0));
  EXPECT_EQ(shape.axes[2], glm::vec3(0, 0, 1));
  EXPECT_NEAR(shape.radii.x, 1.2, 1e-6);
  EXPECT_NEAR(shape.radii.y, 0.3, 1e-6);
  EXPECT_NEAR(shape.radii.z, 0.6, 1e-6);
}

TEST(Ply, BadGaussianPointsAreSkippedWithOneCountingWarning) {
  std::vector<GaussianPoint> records(5);
  for (std::size_t i = 0; i < records.size(); ++i) {
    records[i].position = {float(i), 0, 0};
    records[i].logScale = logOf(glm::dvec3(0.1));
  }
  records[1].logScale.y = NAN;
  records[3].rotation = glm::vec4(0.0f);
  records[4].logScale.z = INFINITY;
  Scene scene;
  loadPly(writeFile("bad.ply", gaussianPly(records)), scene);
  ASSERT_EQ(scene.splats.size(), 2u);
  EXPECT_EQ(scene.shapes.size(), 2u);
  EXPECT_EQ(scene.splats[1].position, glm::dvec3(2, 0, 0));
  ASSERT_EQ(scene.warnings.size(), 1u);
  EXPECT_TRUE(contains(scene.warnings[0], "bad.ply: 3 of 5 Gaussian records were skipped; the first, vertex 1, has scale_1 = nan"));

  // A zero quaternion first.
  std::vector<GaussianPoint> zero(records.begin(), records.begin() + 1);
  zero.push_back(records[3]);
  zero.push_back(records[0]);
  Scene second;
  loadPly(writeFile("zero.ply", gaussianPly(zero)), second);
  EXPECT_EQ(second.splats.size(), 2u);
  ASSERT_EQ(second.warnings.size(), 1u);
  EXPECT_TRUE(contains(second.warnings[0],
                       "zero.ply: 1 of 3 Gaussian records were skipped; the first, vertex 1, has a zero rotation "
                       "quaternion (rot_0..rot_3)"));
}

TEST(Ply, AllBadGaussianPointsAreRefused) {
  std::vector<GaussianPoint> records(2);
  records[0].rotation = glm::vec4(0.0f);
  records[1].logScale.x = NAN;
  const std::string message = plyError("allbad.ply", gaussianPly(records));
  EXPECT_TRUE(contains(message, "allbad.ply: none of its 2 Gaussian records makes a usable Gaussian; the first, vertex 0, "
                                "has a zero rotation quaternion (rot_0..rot_3)"));
}

TEST(Ply, SplatsAlreadyInTheSceneBecomeSpheres) {
  Scene scene;
  scene.splats.resize(2);
  scene.splats[1].radius = 0.7f;
  GaussianPoint r;
  r.logScale = logOf({0.1, 0.2, 0.4});
  loadPly(writeFile("more.ply", gaussianPly({r})), scene);
  ASSERT_EQ(scene.splats.size(), 3u);
  ASSERT_EQ(scene.shapes.size(), 3u);
  EXPECT_FLOAT_EQ(scene.splats[0].radius, float(scene.kernel.radius));  // the kernel's, made explicit
  EXPECT_EQ(scene.shapes[0].radii, glm::vec3(float(scene.kernel.radius)));
  EXPECT_EQ(scene.shapes[1].radii, glm::vec3(0.7f));
  EXPECT_NEAR(scene.shapes[2].radii.z, 1.2, 1e-6);
}

TEST(Ply, VertexCountBeyondTheDataIsRefused) {
  std::vector<float> xyz = {0, 0, 0};
  const std::string path = writeFile("short.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 1000\n"
                                                  "property float x\nproperty float y\nproperty float z\nend_header\n" +
                                                      bytesOf(xyz));
  const std::string message = errorOf([&] { Scene s; loadPly(path, s); });
  EXPECT_TRUE(contains(message, "short.ply: is shorter than its header says"));
  EXPECT_TRUE(contains(message, "1000 vertex records need at least 12000 bytes, 12 remain"));
}

TEST(Ply, BadHeadersGetASentence) {
  const std::string vertex = "ply\nformat ascii 1.0\nelement vertex 1\n";
  EXPECT_TRUE(contains(plyError("n.ply", "plx\n"), "is not a PLY file"));
  EXPECT_TRUE(
      contains(plyError("f.ply", "ply\nformat binary_middle_endian 1.0\nend_header\n"), "binary_middle_endian"));
  EXPECT_TRUE(contains(plyError("t.ply", vertex + "property half x\nend_header\n0\n"), "unknown type half"));
  EXPECT_TRUE(contains(plyError("x.ply", vertex + "property float x\nend_header\n0\n"), "no x, y and z"));
  EXPECT_TRUE(contains(
      plyError("nan.ply", vertex + "property float x\nproperty float y\nproperty float z\nend_header\nnan 0 0\n"),
      "vertex 0 has a position that is not finite"));
}

TEST(Ply, PszIsADiameterAndRadiusWinsOverIt) {
  const std::string header = "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n";
  Scene scene;
  loadPly(writeFile("psz.ply", header + "property float psz\nend_header\n0 0 0 0.5\n"), scene);
  ASSERT_EQ(scene.splats.size(), 1u);
  EXPECT_FLOAT_EQ(scene.splats[0].radius, 0.25f);
  EXPECT_DOUBLE_EQ(scene.spacing, 0.125);  // half the median radius
  Scene both;
  loadPly(writeFile("both.ply", header + "property float psz\nproperty float radius\nend_header\n0 0 0 0.5 0.4\n"), both);
  EXPECT_FLOAT_EQ(both.splats[0].radius, 0.4f);
}

TEST(Ply, HeaderLineWithoutAKeywordIsReadAsAComment) {
  // As Blender 2.47's exporter wrote it: the credit line has no "comment" before it.
  const std::string path = writeFile("blender.ply",
                                     "ply\nformat ascii 1.0\nCreated by Blender3D 247 - www.blender.org, source file: 'cube.blend'\n"
                                     "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                                     "element face 1\nproperty list uchar uint vertex_indices\nend_header\n"
                                     "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  Scene scene;
  loadPly(path, scene);
  EXPECT_EQ(scene.splats.size(), 3u);
  ASSERT_EQ(scene.warnings.size(), 1u);
  EXPECT_TRUE(contains(scene.warnings[0], "blender.ply: PLY header line 3, \"Created by Blender3D 247"));
  EXPECT_TRUE(contains(scene.warnings[0], "starts with no PLY keyword; it was read as a comment"));
}

namespace {

// A binary little-endian surfel scan: x y z, nx ny nz, psz (a diameter), one record per entry.
struct Surfel {
  glm::vec3 position{0.0f};
  float psz = 0.02f;
};

std::string surfelPly(const std::vector<Surfel>& surfels, bool withSize = true) {
  std::string header = "ply\nformat binary_little_endian 1.0\ncomment generated by ply_test\nelement vertex " +
                       std::to_string(surfels.size()) + "\n";
  for (const char* name : {"x", "y", "z", "nx", "ny", "nz"}) header += std::string("property float ") + name + "\n";
  if (withSize) header += "property float psz\n";
  header += "end_header\n";
  std::vector<float> body;
  for (const Surfel& s : surfels) {
    body.insert(body.end(), {s.position.x, s.position.y, s.position.z, 0.0f, 0.0f, 1.0f});
    if (withSize) body.push_back(s.psz);
  }
  return header + bytesOf(body);
}

}  // namespace

TEST(Ply, GarbageRecordsAreLeftOutOfFramingAndSpacingWithOneWarning) {
  // 3000 good surfels on a gently curved 6 x 5 sheet, psz 0.01 .. 0.03; every 100th record
  // (30, 1%) is garbage: coordinates of 1e30 to 1e35 and a negative psz or one of 1e32; and 5 good
  // records have psz 0.
  std::vector<Surfel> surfels;
  std::vector<float> goodRadii;
  glm::dvec3 lo(INFINITY), hi(-INFINITY);
  std::size_t garbage = 0, zeroSizes = 0;
  for (int i = 0; i < 3030; ++i) {
    Surfel s;
    if (i % 101 == 100) {
      const double magnitude = std::pow(10.0, 30 + garbage % 6);
      const double sign = garbage % 2 ? -1.0 : 1.0;
      s.position = glm::vec3(float(sign * magnitude), float(0.5 * magnitude), float(-sign * 2 * magnitude));
      s.psz = garbage % 3 == 0 ? 1e32f : -1.0f - float(garbage);
      ++garbage;
    } else {
      const int g = i - i / 101;  // index among the good ones
      const double x = 0.1 * (g % 60), y = 0.1 * (g / 60);
      s.position = glm::vec3(float(x), float(y), float(0.2 * std::sin(x)));
      s.psz = 0.01f + 0.02f * float(g % 7) / 6.0f;
      if (g % 600 == 5) {
        s.psz = 0.0f;
        ++zeroSizes;
      } else {
        goodRadii.push_back(0.5f * s.psz);
      }
      lo = glm::min(lo, glm::dvec3(s.position));
      hi = glm::max(hi, glm::dvec3(s.position));
    }
    surfels.push_back(s);
  }
  ASSERT_EQ(garbage, 30u);
  ASSERT_EQ(zeroSizes, 5u);
  const std::size_t negative = 20;  // the garbage records whose psz is not 1e32
  const Scene scene = loadScene(writeFile("scan.ply", surfelPly(surfels)));
  EXPECT_EQ(scene.splats.size(), 3030u);  // kept: only the estimates leave them out

  // The spacing: half the median radius of the good records with a positive psz.
  std::nth_element(goodRadii.begin(), goodRadii.begin() + std::ptrdiff_t(goodRadii.size() / 2), goodRadii.end());
  EXPECT_DOUBLE_EQ(scene.spacing, 0.5 * double(goodRadii[goodRadii.size() / 2]));
  EXPECT_DOUBLE_EQ(scene.kernel.radius, 2.0 * scene.spacing);

  // The camera frames the good extent: its centre, from -z, at the distance that fits its
  // bounding sphere in the 60-degree view.
  const glm::dvec3 centre = 0.5 * (lo + hi);
  const double distance = 0.5 * glm::length(hi - lo) / std::sin(M_PI / 6.0) * 1.05;
  EXPECT_LT(glm::length(scene.camera.target - centre), 1e-9);
  EXPECT_LT(glm::length(scene.camera.eye - (centre - glm::dvec3(0, 0, distance))), 1e-9);
  EXPECT_EQ(scene.camera.up, glm::dvec3(0, 1, 0));

  // Sizes that are not positive take the scene's kernel radius (a splat radius of 0).
  EXPECT_EQ(scene.splats[201].radius, 0.0f);  // garbage, psz -2
  EXPECT_EQ(scene.splats[5].radius, 0.0f);    // good, psz 0

  ASSERT_EQ(scene.warnings.size(), 1u) << scene.warnings[0];
  const std::string& w = scene.warnings[0];
  EXPECT_TRUE(contains(w, "scan.ply: 30 of 3030 vertices lie far outside the others"));
  EXPECT_TRUE(contains(w, "the first, vertex 100, is at (1e+30, 5e+29, -2e+30)"));
  EXPECT_TRUE(contains(w, "They are kept, but the spacing and the default camera come from the others"));
  EXPECT_TRUE(contains(w, std::to_string(negative + zeroSizes) + " of 3030 vertices have a psz that is not a positive number"));
  EXPECT_TRUE(contains(w, "the first, vertex 5 (psz = 0)"));

  // Without sizes the spacing is the good extent's diagonal over the square root of their count.
  const Scene bare = loadScene(writeFile("bare.ply", surfelPly(surfels, false)));
  EXPECT_NEAR(bare.spacing, glm::length(hi - lo) / std::sqrt(3000.0), 1e-12);
  ASSERT_EQ(bare.warnings.size(), 1u);
  EXPECT_TRUE(contains(bare.warnings[0], "30 of 3030 vertices lie far outside the others"));
  EXPECT_FALSE(contains(bare.warnings[0], "psz"));
}

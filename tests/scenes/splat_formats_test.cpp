// SPZ (versions 2, 3, 4) and .splat files, written by the tests from the same Gaussians as a
// 3DGS PLY (tests/common/gaussian_files.h), read back within each format's quantisation, drawn by
// the float64 reference to the PLY's image, and refused with one sentence when they are wrong.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "model/ellipsoid.h"
#include "reference/ground_truth.h"
#include "scenes/loaders/ply.h"
#include "scenes/loaders/splat_file.h"
#include "scenes/loaders/spz.h"
#include "scenes/scene_loader.h"
#include "tests/common/gaussian_files.h"

using namespace psplat;
using namespace psplat::test;

namespace {

// Gaussians a capture might hold: positions within +-2, sigmas 0.02 to 0.35, any rotation,
// colours and opacities across their range.
std::vector<GaussianPoint> somePoints(std::size_t n, unsigned seed = 7) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> position(-2.0f, 2.0f), logScale(-3.9f, -1.05f), dc(-1.6f, 1.6f),
      opacity(-3.0f, 4.0f);
  std::normal_distribution<float> q(0.0f, 1.0f);
  std::vector<GaussianPoint> points(n);
  for (GaussianPoint& p : points) {
    p.position = {position(rng), position(rng), position(rng)};
    p.dc = {dc(rng), dc(rng), dc(rng)};
    p.opacity = opacity(rng);
    p.logScale = {logScale(rng), logScale(rng), logScale(rng)};
    p.rotation = glm::normalize(glm::vec4(q(rng), q(rng), q(rng), q(rng)));
  }
  return points;
}

Scene loaded(const std::string& name, const std::string& bytes) {
  const std::string path = writeFile(name, bytes);
  Scene scene;
  if (name.size() > 4 && name.substr(name.size() - 4) == ".spz") loadSpz(path, scene);
  else if (name.size() > 6 && name.substr(name.size() - 6) == ".splat") loadSplatFile(path, scene);
  else loadPly(path, scene);
  return scene;
}

// The largest relative difference of two shapes' Gaussian covariances (Frobenius norms).
double covarianceDifference(const SplatShape& a, const SplatShape& b) {
  const glm::dmat3 ca = gaussianCovariance(a), cb = gaussianCovariance(b);
  double diff = 0.0, norm = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) diff += (ca[i][j] - cb[i][j]) * (ca[i][j] - cb[i][j]), norm += cb[i][j] * cb[i][j];
  return std::sqrt(diff / norm);
}

struct Bounds {
  double position, color, alpha, covariance;
};

// Each format's quantisation: positions 2^-12 (SPZ, 12 fractional bits) or float32 (.splat);
// colours a step of 1/255 of 0.5 + C0 dc over 0.15 (SPZ) or of the colour (.splat); alphas
// 1/255; log sigma 1/16 (SPZ; covariance within exp(1/16) - 1 and the rotation's bytes).
void expectSameGaussians(const Scene& ply, const Scene& other, const Bounds& b) {
  ASSERT_EQ(other.splats.size(), ply.splats.size());
  ASSERT_EQ(other.shapes.size(), ply.shapes.size());
  EXPECT_EQ(other.kernel.type, KernelType::Gaussian);
  double worst[4] = {0, 0, 0, 0};
  for (std::size_t i = 0; i < ply.splats.size(); ++i) {
    const Splat &p = ply.splats[i], &o = other.splats[i];
    worst[0] = std::max(worst[0], glm::length(p.position - o.position));
    worst[1] = std::max(worst[1], double(glm::length(p.color - o.color)));
    worst[2] = std::max(worst[2], double(std::abs(p.alpha - o.alpha)));
    worst[3] = std::max(worst[3], covarianceDifference(other.shapes[i], ply.shapes[i]));
  }
  EXPECT_LE(worst[0], b.position);
  EXPECT_LE(worst[1], b.color);
  EXPECT_LE(worst[2], b.alpha);
  EXPECT_LE(worst[3], b.covariance);
}

constexpr double kSpzColour = std::sqrt(3.0) * 0.5 / 255.0 * kShC0 / 0.15 * 1.01;

}  // namespace

TEST(SplatFormats, SpzVersionsAndSplatHoldThePlysGaussiansWithinTheirQuantisation) {
  const std::vector<GaussianPoint> points = somePoints(200);
  const Scene ply = loaded("capture.ply", gaussianPly(points));
  const double fixedPoint = std::sqrt(3.0) * std::ldexp(0.5, -12) * 1.01;
  for (int version : {2, 3, 4}) {
    SCOPED_TRACE("SPZ version " + std::to_string(version));
    SpzOptions o;
    o.version = version;
    // Version 2 stores x, y, z of the rotation in 8 bits: its covariances move most.
    expectSameGaussians(ply, loaded("capture.spz", spzFile(points, o)),
                        {fixedPoint, kSpzColour, 0.5 / 255.0 + 1e-6, version == 2 ? 0.25 : 0.1});
  }
  SCOPED_TRACE(".splat");
  expectSameGaussians(ply, loaded("capture.splat", splatFile(points)),
                      {1e-6, std::sqrt(3.0) * 0.5 / 255.0 + 1e-6, 0.5 / 255.0 + 1e-6, 0.03});
}

TEST(SplatFormats, EachFormatDrawsThePlysImageWithinItsQuantisation) {
  const std::vector<GaussianPoint> points = somePoints(300, 11);
  Scene ply = loaded("draw.ply", gaussianPly(points));
  frameSplats(ply);
  ply.image = {48, 48};
  ref::GroundTruthOptions options;
  options.samples = 2;
  options.convergence = false;
  const ref::GroundTruth truth = ref::renderGroundTruth(ply, options);
  double covered = 0.0;
  for (std::size_t i = 3; i < truth.rgba.size(); i += 4) covered += truth.rgba[i];
  ASSERT_GT(covered, 48.0 * 48.0 * 0.05);  // the Gaussians fill part of the view
  const std::pair<std::string, std::string> files[] = {
      {"draw2.spz", spzFile(points, {2})}, {"draw3.spz", spzFile(points, {3})},
      {"draw4.spz", spzFile(points, {4})}, {"draw.splat", splatFile(points)}};
  for (const auto& [name, bytes] : files) {
    SCOPED_TRACE(name);
    Scene scene = loaded(name, bytes);
    scene.camera = ply.camera, scene.image = ply.image, scene.spacing = ply.spacing, scene.kernel = ply.kernel;
    const ref::GroundTruth image = ref::renderGroundTruth(scene, options);
    double largest = 0.0, sum = 0.0;
    for (std::size_t i = 0; i < image.rgba.size(); ++i) {
      const double d = std::abs(image.rgba[i] - truth.rgba[i]);
      largest = std::max(largest, d), sum += d;
    }
    // Mean and largest channel difference: the quantisation moves edges by a little.
    EXPECT_LE(sum / double(image.rgba.size()), 0.003);
    EXPECT_LE(largest, name == "draw2.spz" ? 0.1 : 0.06);
  }
}

TEST(SplatFormats, AntialiasedSpzSelectsMipWithANoteAndShDegreesAreNamed) {
  SpzOptions o;
  o.antialiased = true;
  o.shDegree = 3;
  const Scene scene = loaded("mip.spz", spzFile(somePoints(20), o));
  EXPECT_EQ(scene.splats.size(), 20u);
  EXPECT_EQ(scene.aa, AAMode::Mip);
  std::string all;
  for (const std::string& w : scene.warnings) all += w + "\n";
  EXPECT_TRUE(contains(all, "--aa mip"));
  EXPECT_EQ(scene.shDegree, 3u);
  o.antialiased = false;
  o.version = 4;
  EXPECT_EQ(loaded("plain.spz", spzFile(somePoints(20), o)).aa, AAMode::Swan);
}

TEST(SplatFormats, SceneLoaderReadsBothExtensionsAndFramesThem) {
  const std::string spz = writeFile("framed.spz", spzFile(somePoints(50)));
  const std::string splat = writeFile("framed.splat", splatFile(somePoints(50)));
  for (const std::string& path : {spz, splat}) {
    const Scene scene = loadScene(path);
    EXPECT_EQ(scene.splats.size(), 50u) << path;
    EXPECT_GT(glm::length(scene.camera.eye - scene.camera.target), 1.0) << path;
  }
}

namespace {
std::string spzError(const std::string& bytes) {
  return errorOf([&] { loaded("bad.spz", bytes); });
}
// The gzip stream of a legacy file with its header bytes [at, at + 4) replaced by `value`.
std::string legacyWithField(std::size_t at, std::uint32_t value, const std::vector<GaussianPoint>& points) {
  std::string raw = spzLegacyRaw(points);
  for (int b = 0; b < 4; ++b) raw[at + b] = char((value >> (8 * b)) & 0xff);
  return gzip(raw);
}
}  // namespace

TEST(SplatFormats, BadSpzHeadersAndStreamsAreRefusedNamingTheField) {
  const std::vector<GaussianPoint> points = somePoints(10);
  EXPECT_TRUE(oneSentenceWith(spzError("hello world, not a splat file"), "not an SPZ file"));
  EXPECT_TRUE(oneSentenceWith(spzError(legacyWithField(0, 0x12345678, points)), "magic"));
  EXPECT_TRUE(oneSentenceWith(spzError(legacyWithField(4, 7, points)), "version is 7"));
  EXPECT_TRUE(oneSentenceWith(spzError(legacyWithField(4, 1, points)), "version 1"));
  EXPECT_TRUE(oneSentenceWith(spzError(legacyWithField(8, 11, points)), "truncated or its point count is wrong"));
  EXPECT_TRUE(oneSentenceWith(spzError(legacyWithField(8, 9, points)), "does not match"));
  EXPECT_TRUE(oneSentenceWith(spzError(legacyWithField(8, 0, points)), "point count is 0"));
  EXPECT_TRUE(oneSentenceWith(spzError(legacyWithField(12, 5, points)), "SH degree is 5"));
  EXPECT_TRUE(oneSentenceWith(spzError(legacyWithField(12, 30 << 8, points)), "fractional bits are 30"));
  const std::string file = spzFile(points);
  EXPECT_TRUE(contains(spzError(file.substr(0, file.size() / 2)), "bad.spz"));  // a cut gzip stream

  SpzOptions v4;
  v4.version = 4;
  const std::string good = spzFile(points, v4);
  EXPECT_TRUE(oneSentenceWith(spzError(good.substr(0, 20)), "fewer than its 32-byte header"));
  EXPECT_TRUE(oneSentenceWith(spzError(good.substr(0, good.size() - 5)), "runs past the file's end"));
  EXPECT_TRUE(oneSentenceWith(spzError(good + "xyz"), "bytes after its last stream"));
  std::string count = good;
  count[8] = char(11);  // 11 points claimed, streams for 10
  EXPECT_TRUE(oneSentenceWith(spzError(count), "does not match the streams"));
  std::string corrupt = good;
  corrupt[32 + 6 * 16 + 1] ^= 0x5a;  // inside the first stream's zstd frame header
  EXPECT_TRUE(contains(spzError(corrupt), "positions stream"));
  std::string toc = good;
  toc[16] = char(0xff), toc[17] = char(0xff);
  EXPECT_TRUE(oneSentenceWith(spzError(toc), "table of contents offset"));
  std::string version = good;
  version[4] = char(3);
  EXPECT_TRUE(oneSentenceWith(spzError(version), "version is 3"));
}

TEST(SplatFormats, BadSplatFilesAreRefusedNamingTheSize) {
  const std::string good = splatFile(somePoints(4));
  EXPECT_TRUE(oneSentenceWith(errorOf([&] { loaded("cut.splat", good.substr(0, 100)); }), "100 bytes"));
  EXPECT_TRUE(oneSentenceWith(errorOf([&] { loaded("empty.splat", ""); }), "is empty"));
  std::string zeroRotation = good;
  for (int k = 28; k < 32; ++k) zeroRotation[k] = char(128);
  const Scene scene = loaded("one_bad.splat", zeroRotation);
  EXPECT_EQ(scene.splats.size(), 3u);
  ASSERT_EQ(scene.warnings.size(), 1u);
  EXPECT_TRUE(contains(scene.warnings[0], "record 0, has a zero rotation quaternion"));
}

namespace {
// somePoints with view-dependent colour of `degree`: each coefficient in [-0.45, 0.45].
std::vector<GaussianPoint> withRest(std::vector<GaussianPoint> points, int degree, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> c(-0.45f, 0.45f);
  for (GaussianPoint& p : points) {
    p.rest.resize(std::size_t(3 * ((degree + 1) * (degree + 1) - 1)));
    for (float& v : p.rest) v = c(rng);
  }
  return points;
}
}  // namespace

TEST(SplatFormats, PlyAndSpzCarryTheViewDependentColourInSceneOrder) {
  const std::vector<GaussianPoint> points = withRest(somePoints(30), 3, 3);
  const Scene ply = loaded("sh.ply", gaussianPly(points));
  ASSERT_EQ(ply.shDegree, 3u);
  ASSERT_EQ(ply.sh.size(), 30u * 45u);
  // f_rest_* are red's 15 coefficients, then green's, then blue's; Scene::sh interleaves them.
  for (std::size_t i = 0; i < 30; ++i)
    for (std::size_t k = 0; k < 15; ++k)
      for (std::size_t c = 0; c < 3; ++c) ASSERT_EQ(ply.sh[i * 45 + 3 * k + c], points[i].rest[c * 15 + k]);
  // The base colour is kept unclamped, 0.5 + C0 dc, for the harmonics to add to.
  EXPECT_FLOAT_EQ(ply.splats[0].color.x, float(0.5 + kShC0 * points[0].dc.x));
  for (int version : {2, 3, 4}) {
    SpzOptions o;
    o.version = version;
    o.shDegree = 3;
    const Scene spz = loaded("sh.spz", spzFile(points, o));
    ASSERT_EQ(spz.shDegree, 3u) << version;
    ASSERT_EQ(spz.sh.size(), ply.sh.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < ply.sh.size(); ++i) worst = std::max(worst, double(std::abs(spz.sh[i] - ply.sh[i])));
    EXPECT_LE(worst, 0.5 / 128.0 + 1e-6) << version;  // SPZ stores a coefficient in 1/128 steps
  }
}

TEST(SplatFormats, PlyShDegreeComesFromTheCountOfFRestAndOddCountsAreRefused) {
  std::vector<GaussianPoint> points = withRest(somePoints(4), 1, 4);
  EXPECT_EQ(loaded("one.ply", gaussianPly(points)).shDegree, 1u);
  points = withRest(somePoints(4), 4, 4);  // degree 4: read up to 3, with a warning
  const Scene four = loaded("four.ply", gaussianPly(points));
  EXPECT_EQ(four.shDegree, 3u);
  ASSERT_FALSE(four.warnings.empty());
  EXPECT_TRUE(contains(four.warnings.back(), "degree 4; psplat draws degrees 0 to 3"));
  for (GaussianPoint& p : points) p.rest.resize(10);
  EXPECT_TRUE(oneSentenceWith(errorOf([&] { loaded("ten.ply", gaussianPly(points)); }),
                              "has 10 f_rest_* properties; 3D Gaussian splatting stores 9, 24, 45 or 72"));
  points = withRest(somePoints(4), 1, 4);
  points[2].rest[4] = std::nanf("");
  const Scene skipped = loaded("nan.ply", gaussianPly(points));
  EXPECT_EQ(skipped.splats.size(), 3u);
  EXPECT_EQ(skipped.sh.size(), 3u * 9u);
  EXPECT_TRUE(contains(skipped.warnings.back(), "vertex 2, has a spherical-harmonic coefficient (f_rest_*)"));
}

TEST(SplatFormats, PlyAndSpzDrawTheSameViewDependentColoursWithinQuantisation) {
  const std::vector<GaussianPoint> points = withRest(somePoints(300, 11), 3, 9);
  Scene ply = loaded("shdraw.ply", gaussianPly(points));
  frameSplats(ply);
  ply.image = {48, 48};
  ref::GroundTruthOptions options;
  options.samples = 2;
  options.convergence = false;
  SpzOptions o;
  o.shDegree = 3;
  Scene spz = loaded("shdraw.spz", spzFile(points, o));
  spz.camera = ply.camera, spz.image = ply.image, spz.spacing = ply.spacing, spz.kernel = ply.kernel;
  const ref::GroundTruth a = ref::renderGroundTruth(ply, options), b = ref::renderGroundTruth(spz, options);
  double sum = 0.0;
  for (std::size_t i = 0; i < a.rgba.size(); ++i) sum += std::abs(a.rgba[i] - b.rgba[i]);
  EXPECT_LE(sum / double(a.rgba.size()), 0.003);
  // The colours depend on the view: the same splats without their harmonics draw another image.
  Scene flat = ply;
  flat.shDegree = 0;
  flat.sh.clear();
  const ref::GroundTruth c = ref::renderGroundTruth(flat, options);
  double change = 0.0;
  for (std::size_t i = 0; i < a.rgba.size(); ++i) change += std::abs(a.rgba[i] - c.rgba[i]);
  EXPECT_GT(change / double(a.rgba.size()), 0.01);
}

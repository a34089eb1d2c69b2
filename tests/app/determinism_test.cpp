// Determinism as docs/rendering.md#determinism promises it, checked the way a CI runner meets
// it: the psplat program run again with llvmpipe's environment changed. For one scene and one
// set of settings, each backend writes the same bytes whatever llvmpipe's thread count
// (LP_NUM_THREADS 1, 2, 8), whatever its vector width (LP_NATIVE_VECTOR_WIDTH 128, 256, in
// either order through one shader cache) and on a repeated run; in rgba32f the two backends
// write the same bytes as each other where they blend the same fragments in the same order
// (over and xray; under until early termination stops a pixel).
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include "tests/common/random_scenes.h"
#include "tests/common/run_psplat.h"
#include "tests/common/scene_data.h"

namespace {
namespace fs = std::filesystem;
using psplat::test::Outcome;
using psplat::test::runPsplat;

fs::path workDir() {
  static const fs::path dir = fs::temp_directory_path() / ("psplat_determinism_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}
// The images and the shader cache go with the process.
class RemoveWorkDir : public ::testing::Environment {
 public:
  void TearDown() override { fs::remove_all(workDir()); }
};
[[maybe_unused]] const auto* const kRemoveWorkDir = ::testing::AddGlobalTestEnvironment(new RemoveWorkDir);

// 37 random ellipsoids and 3 spheres, two of them drawn as quads (one wider than lavapipe's
// 255-px point, one centred off screen), overlapping at alphas 0.2 to 0.9, seen at 96x96.
std::string ellipsoidScene() {
  const fs::path path = workDir() / "ellipsoids.json";
  if (fs::exists(path)) return path.string();
  std::mt19937 random(7);
  auto uniform = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(random); };
  nlohmann::json splats = nlohmann::json::array();
  for (int i = 0; i < 37; ++i) {
    double v[14];  // drawn in this order: rotation, semi-axes, position, colour, alpha
    for (int k = 0; k < 4; ++k) v[k] = uniform(-1, 1);
    for (int k = 4; k < 7; ++k) v[k] = uniform(0.2, 1.5);
    v[7] = uniform(-4, 4);
    v[8] = uniform(-3, 3);
    v[9] = uniform(-3, 6);
    for (int k = 10; k < 13; ++k) v[k] = uniform(0, 1);
    v[13] = uniform(0.2, 0.9);
    const glm::dmat3 r = glm::mat3_cast(glm::normalize(glm::dquat(v[0], v[1], v[2], v[3])));
    glm::dmat3 variances(0.0);  // sigma = semi-axis / 3
    for (int k = 0; k < 3; ++k) variances[k][k] = v[4 + k] * v[4 + k] / 9.0;
    const glm::dmat3 c = r * variances * glm::transpose(r);
    splats.push_back({{"position", {v[7], v[8], v[9]}},
                      {"color", {v[10], v[11], v[12]}},
                      {"alpha", v[13]},
                      {"covariance", {c[0][0], c[1][0], c[2][0], c[1][1], c[2][1], c[2][2]}}});
  }
  splats.push_back({{"position", {8.5, 0, 2}}, {"color", {0.2, 0.9, 0.3}}, {"alpha", 0.6}, {"radius", 3.0}});
  splats.push_back({{"position", {-2, 5.5, 1}}, {"color", {0.9, 0.2, 0.7}}, {"alpha", 0.5}, {"radius", 2.5}});
  splats.push_back({{"position", {0.5, 0.3, -10.5}}, {"color", {0.3, 0.3, 0.9}}, {"alpha", 0.3}, {"radius", 2.0}});
  const nlohmann::json scene = {
      {"image", {{"width", 96}, {"height", 96}}},
      {"camera", {{"eye", {0, 0, -12}}, {"target", {0, 0, 0}}, {"up", {0, 1, 0}}, {"fov_y_deg", 50}}},
      {"spacing", 1.0},
      {"kernel", {{"type", "gaussian"}, {"radius", 1.0}}},
      {"splats", splats}};
  std::ofstream(path) << scene.dump();
  return path.string();
}

// One splat: one point, and 1 % 8 = 1 is a vertex count that overran lavapipe's vertex buffer
// when a 256-bit vertex shader came out of the shader cache at 128 bits.
std::string oneSplatScene() {
  const fs::path path = workDir() / "one_splat.json";
  std::ofstream(path) << R"({"image": {"width": 64, "height": 64}, "camera": {"eye": [0, 0, -10], "target": [0, 0, 0]},
    "splats": [{"position": [0, 0, 0], "color": [1, 0, 0], "alpha": 0.8}]})";
  return path.string();
}

const char* kHeadCt = PSPLAT_SOURCE_DIR "/scenes/head_ct.json --size 96x96";

std::string sceneArgs(const std::string& scene) {
  if (scene == "checkerboard") return "checkerboard --size 96x96";
  if (scene == "ellipsoids") return ellipsoidScene();
  return kHeadCt;
}

std::string bytesOf(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// Renders `args` into a fresh file in the work folder with `environment` before the program;
// the file's path, or "" (and a failure) when psplat failed.
std::string render(const std::string& args, const std::string& extension, const std::string& environment) {
  static int serial = 0;
  const std::string out = (workDir() / ("image" + std::to_string(serial++) + "." + extension)).string();
  const Outcome r = runPsplat("render " + args + " -o " + out, environment);
  EXPECT_EQ(r.exitCode, 0) << "render " << args << " with " << environment << ":\n" << r.output;
  return r.exitCode == 0 ? out : "";
}

// The same bytes; on a difference, psplat compare's measures say by how much.
::testing::AssertionResult sameBytes(const std::string& a, const std::string& b) {
  if (a.empty() || b.empty()) return ::testing::AssertionFailure() << "an image is missing";
  if (bytesOf(a) == bytesOf(b)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << a << " and " << b << " differ:\n" << runPsplat("compare " + a + " " + b).output;
}

bool headCtMissing(const std::string& scene) {
  return scene == "head_ct" && !psplat::test::missingSceneData("head_ct.json").empty();
}
#define SKIP_WITHOUT_HEAD_CT(scene)                                                                     \
  if (headCtMissing(scene))                                                                            \
  GTEST_SKIP() << "the head CT reads " << psplat::test::missingSceneData("head_ct.json")                \
               << ", which is not installed here (./setup.sh --data installs Debian's invesalius-examples)"

// One scene, backend and output format.
struct Case {
  std::string scene, backend, format, extension;
};
void PrintTo(const Case& c, std::ostream* os) { *os << c.scene << " " << c.backend << " " << c.format; }
std::string caseName(const ::testing::TestParamInfo<Case>& info) {
  return info.param.scene + "_" + info.param.backend + "_" + info.param.format;
}

class SameBackend : public ::testing::TestWithParam<Case> {
 protected:
  std::string args() const {
    const Case& c = GetParam();
    return sceneArgs(c.scene) + " --backend " + c.backend + " --format " + c.format;
  }
  std::string renderWith(const std::string& environment) { return render(args(), GetParam().extension, environment); }
};

TEST_P(SameBackend, WritesTheSameBytesWhateverLlvmpipesThreadCount) {
  SKIP_WITHOUT_HEAD_CT(GetParam().scene);
  const std::string one = renderWith("LP_NUM_THREADS=1");
  for (const char* threads : {"LP_NUM_THREADS=2", "LP_NUM_THREADS=8"}) EXPECT_TRUE(sameBytes(one, renderWith(threads))) << threads;
}

TEST_P(SameBackend, WritesTheSameBytesAtBothVectorWidths) {
  SKIP_WITHOUT_HEAD_CT(GetParam().scene);
  EXPECT_TRUE(sameBytes(renderWith("LP_NATIVE_VECTOR_WIDTH=256"), renderWith("LP_NATIVE_VECTOR_WIDTH=128")));
}

TEST_P(SameBackend, WritesTheSameBytesOnARepeatedRun) {
  SKIP_WITHOUT_HEAD_CT(GetParam().scene);
  EXPECT_TRUE(sameBytes(renderWith(""), renderWith("")));
}

std::vector<Case> sameBackendCases() {
  std::vector<Case> cases;
  for (const char* scene : {"checkerboard", "ellipsoids"})
    for (const char* backend : {"raster", "compute"}) {
      cases.push_back({scene, backend, "rgba32f", "exr"});
      cases.push_back({scene, backend, "rgba8", "png"});
    }
  for (const char* backend : {"raster", "compute"}) cases.push_back({"head_ct", backend, "rgba32f", "exr"});
  return cases;
}
INSTANTIATE_TEST_SUITE_P(Determinism, SameBackend, ::testing::ValuesIn(sameBackendCases()), caseName);

// Mesa 22.3 keys llvmpipe's shader cache without the vector width: without psplat's workaround
// the second of these runs loaded the first one's 256-bit vertex shader and aborted
// ("malloc(): invalid size (unsorted)", exit 134). A fresh cache of the test's own makes the
// order certain.
TEST(Determinism, AWidthAfterTheOtherThroughOneShaderCacheRendersTheSameImage) {
  const fs::path cache = workDir() / "shader_cache";
  fs::remove_all(cache);
  const std::string dir = "MESA_SHADER_CACHE_DIR=" + cache.string();
  for (const std::string& scene : {oneSplatScene(), ellipsoidScene()}) {
    const std::string args = scene + " --backend raster --format rgba32f";
    const std::string wide = render(args, "exr", dir + " LP_NATIVE_VECTOR_WIDTH=256");
    EXPECT_TRUE(sameBytes(wide, render(args, "exr", dir + " LP_NATIVE_VECTOR_WIDTH=128"))) << scene;
    EXPECT_TRUE(sameBytes(wide, render(args, "exr", dir + " LP_NATIVE_VECTOR_WIDTH=256"))) << scene;
  }
}

// Across backends, rgba32f: the compute backend accumulates in float32 exactly as lavapipe
// blends into an rgba32f target, and both draw the same fragments in the same order.
struct CrossCase {
  std::string name, scene, settings;
};
void PrintTo(const CrossCase& c, std::ostream* os) { *os << c.scene << " " << c.settings; }
class AcrossBackends : public ::testing::TestWithParam<CrossCase> {};

TEST_P(AcrossBackends, RasterAndComputeWriteTheSameRgba32fBytes) {
  const CrossCase& c = GetParam();
  SKIP_WITHOUT_HEAD_CT(c.scene);
  const std::string args = sceneArgs(c.scene) + " " + c.settings + " --format rgba32f";
  EXPECT_TRUE(sameBytes(render(args + " --backend raster", "exr", ""), render(args + " --backend compute", "exr", "")));
}

INSTANTIATE_TEST_SUITE_P(
    Determinism, AcrossBackends,
    ::testing::Values(CrossCase{"checkerboard_over_swan", "checkerboard", "--composite over --aa swan"},
                      CrossCase{"checkerboard_xray_none_exact", "checkerboard", "--composite xray --aa none --footprint exact"},
                      CrossCase{"ellipsoids_over_ewa_ray_cubic", "ellipsoids", "--aa ewa --footprint ray --kernel cubic"},
                      CrossCase{"ellipsoids_over_mip_exact", "ellipsoids", "--aa mip --footprint exact"},
                      CrossCase{"ellipsoids_under", "ellipsoids", "--composite under"},  // no pixel opaque enough to stop
                      CrossCase{"head_ct_over", "head_ct", "--composite over"}),
    [](const ::testing::TestParamInfo<CrossCase>& info) { return info.param.name; });

// What is not promised, and why (docs/rendering.md#determinism): the raster backend rounds every
// blend to the target's format and the compute backend rounds once, so an 8-bit image differs
// between them; under stops a compute pixel once its transmittance is below 2^-10, so where the
// checkerboard's pixels grow that opaque the backends differ, by at most 2^-10.
TEST(Determinism, AnEightBitImageDiffersBetweenBackendsAndUnderByAtMostTheTerminationBound) {
  const std::string board = sceneArgs("checkerboard");
  const std::string raster8 = render(board + " --backend raster", "png", "");
  const std::string compute8 = render(board + " --backend compute", "png", "");
  ASSERT_FALSE(raster8.empty() || compute8.empty());
  EXPECT_EQ(runPsplat("compare " + raster8 + " " + compute8 + " --tolerance 0").exitCode, 1);

  const std::string under = board + " --composite under --format rgba32f";
  const std::string raster = render(under + " --backend raster", "exr", "");
  const std::string compute = render(under + " --backend compute", "exr", "");
  ASSERT_FALSE(raster.empty() || compute.empty());
  EXPECT_EQ(runPsplat("compare " + raster + " " + compute + " --tolerance 0").exitCode, 1);
  const Outcome bound = runPsplat("compare " + raster + " " + compute + " --tolerance 0.0009765625");
  EXPECT_EQ(bound.exitCode, 0) << bound.output;
}

}  // namespace

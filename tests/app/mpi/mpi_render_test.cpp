// psplat_mpi render --distributed under mpirun --oversubscribe (docs/distributed.md): one rank
// gives exactly psplat render's image; 2 and 3 ranks on scenes whose brick faces cut no splat
// give it within float32 compositing error; a failing rank fails the whole run with its sentence
// printed once and no file; more ranks than splats is refused; --stats has every rank. Each run
// enables the validation layer (PSPLAT_VALIDATION=1): a message fails the run with exit code 3.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <nlohmann/json.hpp>

#include "app/image_read.h"
#include "tests/common/run_psplat.h"
#include "tests/common/temp_folder.h"

namespace psplat {
namespace {

using test::Outcome;
namespace fs = std::filesystem;

// Measured bound of the distributed image against the single-process one where no brick face
// cuts a splat (docs/distributed.md#what-is-measured): each rank's float32 positions are relative
// to its own brick's origin, and IceT blends in float32; the largest difference measured was
// about 2e-6 (checkerboard, 2 ranks) and the bound leaves a factor of 5.
constexpr double kCompositeBound = 1e-5;

// mpirun as the test runs it: Open MPI refuses root without the two variables, which are set
// here only, for this test's runs (a CI container runs as root; a developer's shell need not).
std::string mpirun(int ranks) {
  const std::string root = geteuid() == 0 ? "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 " : "";
  return root + "PSPLAT_VALIDATION=1 " + PSPLAT_MPIEXEC + " --oversubscribe -np " + std::to_string(ranks) + " " +
         PSPLAT_BINARY_DIR + "/psplat_mpi ";
}

Outcome runMpi(int ranks, const std::string& args, const std::string& environment = "") {
  return test::runCommand(environment + (environment.empty() ? "" : " ") + mpirun(ranks) + args);
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// The largest difference of any channel of any pixel.
double maxDifference(const std::string& a, const std::string& b) {
  const ImageFile x = readImageFile(a), y = readImageFile(b);
  EXPECT_EQ(x.width, y.width);
  EXPECT_EQ(x.height, y.height);
  EXPECT_EQ(x.values.size(), y.values.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < std::min(x.values.size(), y.values.size()); ++i)
    worst = std::max(worst, std::abs(x.values[i] - y.values[i]));
  return worst;
}

// A 6 x 6 x 6 grid of semi-transparent splats 6 apart with kernels of radius 2, seen obliquely so
// that splats of different bricks overlap on screen. Split into 2 or 3 bricks, each cut takes
// whole layers (108 = 3 layers of 36; 72 = 2 layers of 36, then 3 of 24), so every brick face
// lies midway between two layers, 3 from the nearest centre, and none cuts a kernel. (A count
// that ends inside a layer puts the face through that layer's centres: 125 splats in 3 bricks
// differ by 1e-4.)
std::string separatedScene(const std::string& path, const std::string& composite = "over",
                           const std::string& projection = "perspective") {
  nlohmann::json splats = nlohmann::json::array();
  for (int x = 0; x < 6; ++x)
    for (int y = 0; y < 6; ++y)
      for (int z = 0; z < 6; ++z)
        splats.push_back({{"position", {6.0 * x, 6.0 * y, 6.0 * z}},
                          {"color", {0.2 + 0.16 * x, 0.2 + 0.16 * y, 1.0 - 0.16 * z}},
                          {"alpha", 0.6}});
  const nlohmann::json scene = {
      {"image", {{"width", 96}, {"height", 80}}},
      {"kernel", {{"type", "gaussian"}, {"radius", 2.0}}},
      {"camera", projection == "orthographic"
                     ? nlohmann::json{{"eye", {15.0, 40.0, 15.0}}, {"target", {15.3, 39.0, 15.2}},
                                      {"projection", "orthographic"}, {"ortho_height", 60.0}}
                     : nlohmann::json{{"eye", {-9.0, 34.0, -30.0}}, {"target", {15.0, 15.0, 15.0}}, {"fov_y_deg", 55.0}}},
      {"render", {{"composite", composite}}},
      {"splats", splats}};
  std::ofstream(path) << scene.dump();
  return path;
}

class MpiRender : public test::TempFolderTest {
 protected:
  // psplat render's float image of `scene` (with `flags`) into `name`.
  std::string single(const std::string& scene, const std::string& name, const std::string& flags = "") {
    const std::string out = path(name);
    const Outcome r = test::runPsplat("render " + scene + " --format rgba32f " + flags + " -o " + out);
    EXPECT_EQ(r.exitCode, 0) << r.output;
    return out;
  }
  std::string distributed(int ranks, const std::string& scene, const std::string& name, const std::string& flags = "") {
    const std::string out = path(name);
    const Outcome r = runMpi(ranks, "render " + scene + " --distributed " + flags + " -o " + out);
    EXPECT_EQ(r.exitCode, 0) << r.output;
    return out;
  }
};

TEST_F(MpiRender, OneRankIsExactlyTheSingleProcessImage) {
  const std::string scene = separatedScene(path("grid.json"));
  EXPECT_EQ(maxDifference(distributed(1, scene, "d1.exr"), single(scene, "s.exr")), 0.0);
  const std::string board = "checkerboard --size 96x80";
  EXPECT_EQ(maxDifference(distributed(1, board, "c1.exr"), single(board, "c.exr")), 0.0);
}

TEST_F(MpiRender, OutsideMpirunItIsOneRank) {
  const std::string scene = separatedScene(path("grid.json"));
  const std::string out = path("alone.exr");
  const Outcome r = test::runCommand("PSPLAT_VALIDATION=1 " + std::string(PSPLAT_BINARY_DIR) + "/psplat_mpi render " +
                                     scene + " --distributed -o " + out);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(maxDifference(out, single(scene, "s.exr")), 0.0);
}

TEST_F(MpiRender, TwoToFourRanksMatchWhereNoBrickFaceCutsASplat) {
  const std::string scene = separatedScene(path("grid.json"));
  const std::string reference = single(scene, "s.exr");
  for (int ranks : {2, 3, 4}) {
    const double d = maxDifference(distributed(ranks, scene, "d" + std::to_string(ranks) + ".exr"), reference);
    EXPECT_LE(d, kCompositeBound) << ranks << " ranks";
    std::printf("separated grid, %d ranks: largest difference %.3g\n", ranks, d);
  }
  // Orthographic, looking down on the grid from just above it, the eye over the middle: the
  // bricks' order follows the view direction (core/bricks.h); the eye's side of the cuts at a
  // third of the grid would put the far brick first for the rays that start beyond them.
  const std::string ortho = separatedScene(path("ortho.json"), "over", "orthographic");
  const std::string orthoReference = single(ortho, "o.exr");
  for (int ranks : {2, 3}) {
    const double d = maxDifference(distributed(ranks, ortho, "o" + std::to_string(ranks) + ".exr"), orthoReference);
    EXPECT_LE(d, kCompositeBound) << ranks << " ranks, orthographic";
    std::printf("separated grid, orthographic, %d ranks: largest difference %.3g\n", ranks, d);
  }
  // The checkerboard in two bricks: the cut runs across the sheet toward the horizon, beside the
  // splats rather than between near and far ones.
  const std::string board = "checkerboard --size 96x80";
  const double d = maxDifference(distributed(2, board, "c2.exr"), single(board, "c.exr"));
  EXPECT_LE(d, kCompositeBound);
  std::printf("checkerboard, 2 ranks: largest difference %.3g\n", d);
}

TEST_F(MpiRender, XrayIsTheSumOfTheRanksImages) {
  const std::string scene = separatedScene(path("grid.json"), "xray");
  const double d = maxDifference(distributed(3, scene, "x3.exr"), single(scene, "x.exr"));
  EXPECT_LE(d, kCompositeBound);
  std::printf("separated grid, xray, 3 ranks: largest difference %.3g\n", d);
}

TEST_F(MpiRender, StatsHaveEveryRanksSplatsTimesAndBytes) {
  const std::string scene = separatedScene(path("grid.json"));
  distributed(3, scene, "d.exr", "--stats " + path("s.json"));
  const nlohmann::json stats = nlohmann::json::parse(std::ifstream(path("s.json")));
  EXPECT_EQ(stats["ranks"], 3);
  ASSERT_EQ(stats["per_rank"].size(), 3u);
  std::size_t splats = 0;
  for (const auto& r : stats["per_rank"]) {
    const std::size_t n = r["splats"];
    EXPECT_EQ(n, 72u);  // 216 splats in 3 bricks
    splats += n;
    EXPECT_GT(r["render_ms"].get<double>(), 0.0);
    EXPECT_GE(r["composite_ms"].get<double>(), 0.0);
  }
  EXPECT_EQ(splats, 216u);
  EXPECT_GT(stats["bytes_sent_total"].get<double>(), 0.0);  // the images travelled
  EXPECT_EQ(stats["brick_order"].size(), 3u);
}

TEST_F(MpiRender, AFailingRankFailsTheWholeRunOnceWithNoFile) {
  const std::string scene = separatedScene(path("grid.json"));
  const std::string out = path("never.exr");
  const Outcome r = runMpi(3, "render " + scene + " --distributed -o " + out, "PSPLAT_MPI_FAIL_RANK=1");
  EXPECT_NE(r.exitCode, 0);
  EXPECT_EQ(count(r.output, "psplat_mpi render: rank 1 of 3: PSPLAT_MPI_FAIL_RANK=1 made this rank fail before rendering"),
            1u)
      << r.output;
  EXPECT_FALSE(fs::exists(out));
  for (const auto& entry : fs::directory_iterator(folder()))  // no temporary file beside it either
    EXPECT_EQ(entry.path().filename(), "grid.json");
}

TEST_F(MpiRender, ABadSceneIsOneSentenceFromEveryRank) {
  const std::string out = path("never.exr");
  const Outcome r = runMpi(3, "render " + path("missing.json") + " --distributed -o " + out);
  EXPECT_NE(r.exitCode, 0);
  EXPECT_EQ(count(r.output, "missing.json: no such scene file"), 1u) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(MpiRender, MoreRanksThanSplatsIsRefused) {
  const nlohmann::json scene = {{"splats", {{{"position", {0, 0, 0}}}, {{"position", {1, 0, 0}}}}}};
  const std::string file = write("two.json", scene.dump());
  const Outcome r = runMpi(3, "render " + file + " --distributed -o " + path("never.png"));
  EXPECT_NE(r.exitCode, 0);
  EXPECT_EQ(count(r.output, "cannot split 2 splats into 3 bricks: every brick (every rank) needs at least one splat; "
                            "use at most 2 ranks"),
            1u)
      << r.output;
}

TEST_F(MpiRender, AUsageErrorIsPrintedOnce) {
  const Outcome r = runMpi(2, "render checkerboard --distributed --frobnicate -o " + path("x.png"));
  EXPECT_NE(r.exitCode, 0);
  EXPECT_EQ(count(r.output, "psplat_mpi render: unknown option --frobnicate (see psplat_mpi render --help)"), 1u)
      << r.output;
}

}  // namespace
}  // namespace psplat

// The psplat program as a user meets it: exit codes and the one sentence that says what is
// wrong, no file left behind on failure, and the stats a successful render writes. It runs
// with PSPLAT_VALIDATION=1, so any validation message fails a render (exit code 3).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <psplat/scene.h>

#include "tests/common/png_image.h"
#include "tests/common/run_psplat.h"
#include "tests/common/temp_folder.h"

namespace {
namespace fs = std::filesystem;

using psplat::test::Outcome;
Outcome run(const std::string& args, const std::string& environment = "") {
  return psplat::test::runPsplat(args, environment);
}

using CliTest = psplat::test::TempFolderTest;

const char* kOneSplat = R"({"camera": {"eye": [0,0,-10], "target": [0,0,0], "up": [0,1,0], "fov_y_deg": 60},
  "image": {"width": 32, "height": 24}, "spacing": 1.0, "kernel": {"type": "gaussian", "radius": 2.0},
  "splats": [{"position": [0,0,0], "color": [1,0.5,0], "alpha": 0.5}]})";

TEST_F(CliTest, RendersASceneFileAndWritesStats) {
  const std::string scene = write("one.json", kOneSplat);
  const Outcome r = run("render " + scene + " --aa swan --format rgba16f -o " + path("out.exr") + " --stats " + path("s.json"));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(fs::exists(path("out.exr")));
  const auto stats = nlohmann::json::parse(std::ifstream(path("s.json")));
  for (const char* key : {"device", "splats_drawn", "k", "render_ms", "aa", "kernel", "format", "composite"})
    EXPECT_TRUE(stats.contains(key)) << key;
  EXPECT_EQ(stats["splats_drawn"], 1);
  EXPECT_EQ(stats["format"], "rgba16f");
  EXPECT_EQ(stats["aa"], "swan");
  EXPECT_NEAR(stats["k"].get<double>(), 12.0 / std::tan(M_PI / 6.0), 1e-9);  // (24/2)/tan(30 deg) * s
}

TEST_F(CliTest, OrthoHeightDrawsAnOrthographicViewAndRefusesAFieldOfViewBeside) {
  const std::string scene = write("one.json", kOneSplat);
  const Outcome r = run("render " + scene + " --ortho-height 6 -o " + path("out.png") + " --stats " + path("s.json"));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto stats = nlohmann::json::parse(std::ifstream(path("s.json")));
  EXPECT_EQ(stats["splats_drawn"], 1);
  EXPECT_NEAR(stats["k"].get<double>(), 24.0 / 6.0, 1e-9);  // m s: 24 rows over 6 units, s = 1
  const Outcome both = run("render " + scene + " --ortho-height 6 --fov 30 -o " + path("b.png"));
  EXPECT_EQ(both.exitCode, 1) << both.output;  // found while loading the scene, as its other refusals
  EXPECT_NE(both.output.find("--fov and --ortho-height are both given"), std::string::npos) << both.output;
  const Outcome bad = run("render " + scene + " --ortho-height -1 -o " + path("c.png"));
  EXPECT_EQ(bad.exitCode, 2) << bad.output;
  EXPECT_NE(bad.output.find("--ortho-height is -1; it must be a positive finite number of world units"),
            std::string::npos) << bad.output;
}

// A --stats file that is not .json is refused before anything is drawn, by render and hw alike,
// and no image is written.
TEST_F(CliTest, AStatsFileThatIsNotJsonIsRefusedBeforeAnythingIsDrawn) {
  const std::string scene = write("one.json", kOneSplat);
  for (const std::string command : {"render " + scene + " -o " + path("r.png"), "hw " + scene + " --accum unorm8"}) {
    const Outcome r = run(command + " --stats " + path("s.txt"));
    EXPECT_EQ(r.exitCode, 1) << command << "\n" << r.output;
    EXPECT_NE(r.output.find(path("s.txt") + ": the stats file is JSON; give it a .json name"), std::string::npos)
        << r.output;
  }
  EXPECT_FALSE(std::filesystem::exists(path("r.png")));
}

using psplat::test::PngImage;
using psplat::test::readPng;

std::size_t occurrences(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + part.size())) ++n;
  return n;
}

// On lavapipe the raster renderer keys its vertex shader to llvmpipe's vector width
// (docs/lavapipe.md#vector-widths): the user is told once, in one sentence naming Mesa's shader
// cache and the width, however many frames are drawn, and the stats list the workaround; the
// compute backend, which needs none, lists none and says nothing.
TEST_F(CliTest, SaysOnceThatItKeysTheVertexShaderToLavapipesVectorWidth) {
  const std::string scene = write("one.json", kOneSplat);
  Outcome r = run("render " + scene + " -o " + path("out.png") + " --stats " + path("s.json"));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto stats = nlohmann::json::parse(std::ifstream(path("s.json")));
  const std::string device = stats["device"];
  const std::size_t bits = device.rfind(", ");
  if (device.rfind("llvmpipe", 0) != 0 || bits == std::string::npos)
    GTEST_SKIP() << "the device is " << device << ", not lavapipe: psplat works around nothing there";
  const std::string width = device.substr(bits + 2, device.size() - bits - 2 - std::string(" bits)").size());
  const std::string sentence = "psplat: Mesa's on-disk shader cache does not tell llvmpipe's vector widths apart, so "
                               "psplat keys its vertex shader to this device's width, " +
                               width + " bits (docs/lavapipe.md#vector-widths)\n";
  EXPECT_EQ(occurrences(r.output, sentence), 1u) << r.output;
  EXPECT_EQ(stats["workarounds"], nlohmann::json::array({"lavapipe-vector-width-shader-cache"}));

  r = run("flythrough " + scene + " --frames 12 -o " + path("strip.png"));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(occurrences(r.output, "Mesa's on-disk shader cache"), 1u) << r.output;

  r = run("render " + scene + " --backend compute -o " + path("c.png") + " --stats " + path("c.json"));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(occurrences(r.output, "shader cache"), 0u) << r.output;
  EXPECT_EQ(nlohmann::json::parse(std::ifstream(path("c.json")))["workarounds"], nlohmann::json::array());
}


// The built-in checkerboard's camera (scenes/generators.cpp): eye (-30, 60, cz), target
// (470, 0, cz), up +y, 90 degrees vertical field of view; the sheet is y = 0 with spacing 1. The
// splats at depth k = f s lie on a line across the sheet parallel to the image rows (the view
// direction has no z part), so --show-k draws a horizontal line; return its row, from the top.
double checkerboardKRow(int height, double* k) {
  const double f = 0.5 * height / std::tan(0.5 * 90.0 * M_PI / 180.0);
  *k = f * 1.0;
  const double ex = -30.0, ey = 60.0;
  const double dx = 470.0 - ex, dy = 0.0 - ey, length = std::hypot(dx, dy);
  const double fx = dx / length, fy = dy / length;  // forward
  const double ux = -fy, uy = fx;                   // up: forward turned toward +y
  // A sheet point (x, 0) seen from the eye: offset (x - ex, -ey); its depth is the offset along
  // forward. Where that depth is k, its height above the view axis is the offset along up.
  const double along = (*k + ey * fy) / fx;  // x - ex
  const double up = along * ux - ey * uy;
  return 0.5 * height - f * up / *k;
}

// The compute backend's prepare by stage, for the reader of docs/rendering.md's breakdown: the
// three stages are parts of the prepare (which also uploads tables and parameters), and the
// raster backend, which has none of them, reports none.
TEST_F(CliTest, BenchSplitsTheComputePrepareIntoItsStages) {
  const Outcome r = run("bench --splats 30000 --diameters 4 --size 64x64 --backend raster,compute --repeat 1 --json " +
                        path("stages.json"));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto doc = nlohmann::json::parse(std::ifstream(path("stages.json")));
  ASSERT_EQ(doc["cases"].size(), 2u);
  for (const auto& c : doc["cases"]) {
    if (c["backend"] == "raster") {
      EXPECT_FALSE(c.contains("prepare_stages_ms")) << c.dump();
      continue;
    }
    ASSERT_TRUE(c.contains("prepare_stages_ms")) << c.dump();
    const auto& stages = c["prepare_stages_ms"];
    double sum = 0.0;
    for (const char* stage : {"order", "setup", "bin"}) {
      ASSERT_TRUE(stages.contains(stage)) << stage;
      EXPECT_GT(stages[stage].get<double>(), 0.0) << stage;
      sum += stages[stage].get<double>();
    }
    EXPECT_LE(sum, c["prepare_ms"].get<double>()) << c.dump();
  }
}

// bench's peak memory per case (docs/performance.md, "Memory"): each case's own peak resident
// memory, its scene included, in the table and the JSON. The larger case comes first: the second,
// 900,000 splats fewer, reads at least those splats' bytes lower, which it can only where the
// peak was reset between the cases and the first case's scene and renderer were freed.
TEST_F(CliTest, BenchReportsEachCasesOwnPeakMemoryWithItsScene) {
  const Outcome r = run("bench --backend compute --splats 1000000,100000 --diameters 2 --size 16x16 --repeat 1 --json " +
                        path("peak.json"));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("| of fill rate | peak MB |"), std::string::npos) << r.output;
  const auto doc = nlohmann::json::parse(std::ifstream(path("peak.json")));
  ASSERT_EQ(doc["cases"].size(), 2u);
  for (const auto& c : doc["cases"]) ASSERT_TRUE(c.contains("peak_rss_bytes")) << c.dump();
  if (doc["cases"][0]["peak_rss_bytes"].is_null())
    GTEST_SKIP() << "this system cannot reset the peak resident memory (/proc/self/clear_refs): bench says n/a";
  EXPECT_EQ(r.output.find("n/a"), std::string::npos) << "n/a only where unavailable: " << r.output;
  std::vector<double> peak;
  for (const auto& c : doc["cases"]) {
    const double sceneBytes = c["splats"].get<double>() * sizeof(psplat::Splat);
    peak.push_back(c["peak_rss_bytes"].get<double>());
    EXPECT_GT(peak.back(), sceneBytes) << c.dump();
    EXPECT_LT(peak.back(), 16e9) << c.dump();  // bytes, not kilobytes
    // The table's column says the same in MB.
    const std::string row = "| " + std::to_string(std::llround(peak.back() * 1e-6)) + " |\n";
    EXPECT_NE(r.output.find(row), std::string::npos) << row << r.output;
  }
  EXPECT_GT(peak[0] - peak[1], 900000.0 * sizeof(psplat::Splat)) << peak[0] << " then " << peak[1];
}

// A scene too large for the device, refused before anything is drawn: the engine's sentence
// (how much it needs, in all and a splat; how much the device has; what to change), worded
// with the program's flags, exit code 1, no output file. PSPLAT_DEVICE_MEMORY_LIMIT_MB makes the
// device small enough for the checkerboard; a bad value of it is one sentence too.
TEST_F(CliTest, AScenePastTheDevicesMemoryIsRefusedSayingWhatItNeedsAndWhatToChange) {
  auto expectIn = [](const Outcome& r, const std::string& part) {
    EXPECT_NE(r.output.find(part), std::string::npos) << "expected \"" << part << "\" in: " << r.output;
  };
  const std::string capped = "capped at 1.0 MB by the environment variable PSPLAT_DEVICE_MEMORY_LIMIT_MB; ";
  Outcome r = run("render checkerboard --size 64x64 -o " + path("raster.png"), "PSPLAT_DEVICE_MEMORY_LIMIT_MB=1");
  EXPECT_EQ(r.exitCode, 1) << r.output;
  expectIn(r, "psplat render: the raster backend's scene needs ");
  expectIn(r, " MB of device memory, 36.0 bytes a splat for its ");
  expectIn(r, " splats (splat buffer ");
  expectIn(r, "has 1.0 MB for them: the budget of its memory heap");
  expectIn(r, capped + "draw fewer splats, or on a device with more memory\n");
  EXPECT_FALSE(fs::exists(path("raster.png")));

  r = run("render checkerboard --size 64x64 --backend compute -o " + path("compute.png"), "PSPLAT_DEVICE_MEMORY_LIMIT_MB=1");
  EXPECT_EQ(r.exitCode, 1) << r.output;
  expectIn(r, "psplat render: the compute backend's frame needs ");
  expectIn(r, " splats drawn (");
  expectIn(r, capped + "draw fewer or smaller splats, a smaller image, or with the raster backend (--backend raster)");
  EXPECT_FALSE(fs::exists(path("compute.png")));

  r = run("bench --splats 100000 --diameters 2 --size 64x64 --backend compute --repeat 1 --json " + path("b.json"),
          "PSPLAT_DEVICE_MEMORY_LIMIT_MB=1");
  EXPECT_EQ(r.exitCode, 1) << r.output;
  expectIn(r, "psplat bench: the compute backend's frame needs ");
  expectIn(r, " bytes a splat for its 100,000 splats drawn (");
  EXPECT_FALSE(fs::exists(path("b.json")));

  r = run("render checkerboard --size 64x64 -o " + path("bad.png"), "PSPLAT_DEVICE_MEMORY_LIMIT_MB=lots");
  EXPECT_EQ(r.exitCode, 1) << r.output;
  expectIn(r, "psplat render: the environment variable PSPLAT_DEVICE_MEMORY_LIMIT_MB is \"lots\"; it must be a whole "
              "number of megabytes (10^6 bytes), 1 to 10^9\n");
  EXPECT_FALSE(fs::exists(path("bad.png")));

  r = run("render checkerboard --size 64x64 -o " + path("fits.png"), "PSPLAT_DEVICE_MEMORY_LIMIT_MB=64");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(fs::exists(path("fits.png")));
}

// bench --scene: the measurement a side-by-side comparison needs (bench/vtk_compare.py): the
// scene's own size and options, and prepare + draw of each frame.
TEST_F(CliTest, BenchTimesASceneWithItsOwnSizeAndOptionsUnlessFlagsOverride) {
  const std::string scene = write("one.json", kOneSplat);
  Outcome r = run("bench --scene " + scene + " --repeat 1 --json " + path("b.json"));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  auto doc = nlohmann::json::parse(std::ifstream(path("b.json")));
  EXPECT_EQ(doc["scene"], scene);
  EXPECT_EQ(doc["width"], 32);
  EXPECT_EQ(doc["height"], 24);
  ASSERT_EQ(doc["cases"].size(), 1u);
  const auto& c = doc["cases"][0];
  EXPECT_EQ(c["aa"], "swan") << "the scene's default, where random splats take none";
  EXPECT_EQ(c["splats"], 1);
  // One timed frame, on its own clock from the start of its prepare to its fence: it holds both
  // parts (each timed inside it) and the recording and submission between them.
  EXPECT_GT(c["frame_ms"].get<double>(), c["prepare_ms"].get<double>() + c["draw_ms"].get<double>());

  r = run("bench --scene " + scene + " --aa none,ewa --size 16x16 --repeat 1 --json " + path("b.json"));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  doc = nlohmann::json::parse(std::ifstream(path("b.json")));
  EXPECT_EQ(doc["width"], 16);
  ASSERT_EQ(doc["cases"].size(), 2u);
  EXPECT_EQ(doc["cases"][0]["aa"], "none");
  EXPECT_EQ(doc["cases"][1]["aa"], "ewa");

  const std::string empty = write("empty.json", R"({"camera": {"eye": [0,0,-5], "target": [0,0,0]}, "splats": []})");
  r = run("bench --scene " + empty + " --json " + path("e.json"));
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("empty.json: the scene has no splats to time"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(path("e.json")));
}

TEST_F(CliTest, RendersTheDefaultCheckerboardWithTheKLine) {
  const int width = 128, height = 256;  // k = 128 puts the line at row 173 (at 64 rows it lies below the image)
  const std::string size = " --size " + std::to_string(width) + "x" + std::to_string(height);
  const Outcome r = run("render checkerboard" + size + " --show-k -o " + path("k.png") + " --stats " + path("s.json"));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const Outcome plain = run("render checkerboard" + size + " -o " + path("plain.png"));
  ASSERT_EQ(plain.exitCode, 0) << plain.output;
  const auto stats = nlohmann::json::parse(std::ifstream(path("s.json")));
  EXPECT_EQ(stats["splats_input"], 498 * 398);
  EXPECT_GT(stats["splats_drawn"].get<int>(), 100000);
  double k = 0.0;
  const double lineRow = checkerboardKRow(height, &k);
  EXPECT_NEAR(stats["k"].get<double>(), k, 1e-9);

  const PngImage withK = readPng(path("k.png")), without = readPng(path("plain.png"));
  ASSERT_EQ(withK.width, width);
  ASSERT_EQ(withK.height, height);
  ASSERT_EQ(without.pixels.size(), withK.pixels.size());
  auto meanOfRow = [&](const PngImage& image, int y) {
    double sum = 0.0;
    for (int i = 0; i < width * 3; ++i) sum += image.row(y)[i];
    return sum / (width * 3);
  };
  // The images differ only in a thin band around the row where depth k meets the sheet: the
  // splats there, within half a spacing of k, drawn black with a kernel of radius 2 pixels.
  int rowsDiffering = 0;
  for (int y = 0; y < height; ++y) {
    const bool differs = !std::equal(withK.row(y), withK.row(y) + width * 3, without.row(y));
    rowsDiffering += differs;
    if (std::abs(y + 0.5 - lineRow) >= 3.0) {
      EXPECT_FALSE(differs) << "row " << y << ", the line is at " << lineRow;
    }
  }
  EXPECT_GE(rowsDiffering, 2);
  // Over compositing draws them last, so the two rows around the line are dark with --show-k
  // and the lit checkerboard without it.
  for (const int y : {int(std::floor(lineRow - 0.5)), int(std::floor(lineRow + 0.5))}) {
    EXPECT_GT(meanOfRow(without, y), 100.0) << "row " << y;
    EXPECT_LT(meanOfRow(withK, y), 0.3 * meanOfRow(without, y)) << "row " << y << ", the line is at " << lineRow;
  }
}

TEST_F(CliTest, ASceneFileCanNameAGenerator) {
  const std::string scene = write("gen.json", R"({"generator": {"type": "checkerboard", "columns": 20, "rows": 30, "square": 5},
    "image": {"width": 40, "height": 30}, "kernel": {"type": "cubic"}, "render": {"aa": "none", "composite": "xray"}})");
  const Outcome r = run("render " + scene + " -o " + path("g.png") + " --stats " + path("s.json"));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto stats = nlohmann::json::parse(std::ifstream(path("s.json")));
  EXPECT_EQ(stats["splats_input"], 600);
  EXPECT_EQ(stats["kernel"], "cubic");
  EXPECT_EQ(stats["aa"], "none");
  EXPECT_EQ(stats["composite"], "xray");
  EXPECT_EQ(stats["width"], 40);
}

// A raw little-endian uint8 NRRD of size^3 voxels, of which `present` bytes are written.
std::string nrrd(int size, std::size_t present, unsigned char value) {
  std::string text = "NRRD0004\ntype: uint8\ndimension: 3\nsizes: " + std::to_string(size) + " " +
                     std::to_string(size) + " " + std::to_string(size) + "\nspacings: 1 1 1\nencoding: raw\n\n";
  return text + std::string(present, char(value));
}

TEST_F(CliTest, AVolumeThatClassifiesToNothingRendersEmptyAndSaysSo) {
  const std::string volume = write("flat.nrrd", nrrd(8, 8 * 8 * 8, 7));
  const Outcome r = run("render " + volume + " -o " + path("flat.png"));
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("psplat: warning: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("renders empty"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(path("flat.png")));
}

TEST_F(CliTest, AVolumeShorterThanItsHeaderIsRefused) {
  const std::string volume = write("short.nrrd", nrrd(8, 100, 200));
  const Outcome r = run("render " + volume + " -o " + path("short.png"));
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("short.nrrd"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("is shorter than its header says"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(path("short.png")));
}

TEST_F(CliTest, HelpExplainsEveryOption) {
  const Outcome r = run("render --help");
  EXPECT_EQ(r.exitCode, 0);
  for (const char* flag : {"--aa", "--kernel", "--composite", "--format", "--size", "--eye", "--target", "--fov",
                           "--show-k", "--stats", "--device", "-o"})
    EXPECT_NE(r.output.find(flag), std::string::npos) << flag;
  EXPECT_EQ(run("--help").exitCode, 0);
}

TEST_F(CliTest, EveryCommandsHelpNamesItsOptionsAndTheirDefaults) {
  const std::pair<std::string, std::vector<std::string>> commands[] = {
      {"render",
       {"usage: psplat render SCENE [options] -o OUT.png|OUT.exr", "--aa none|swan|ewa|mip", "(default: the scene's, swan)",
        "--footprint plane|ray|exact", "--kernel gaussian|cubic", "--composite over|under|xray", "--backend raster|compute", "--size WxH", "--eye x,y,z",
        "--target x,y,z", "--fov DEG", "--show-k", "--lut-entries N", "(default: 4096)", "--stats FILE.json",
        "-o, --output FILE", "--format rgba8|rgba16|rgba16f|rgba32f", "(default: rgba8)", "--device NAME", "-h, --help"}},
      {"flythrough",
       {"usage: psplat flythrough SCENE [options] -o STRIP.png|STRIP.exr", "--frames N", "(default: 60)", "--step x,y,z",
        "(default: 0,0,0.25)", "--column X", "--rows A:B", "--scale N", "(default: 5, as the paper)", "--aa", "--eye",
        "--format", "--device", "-o, --output FILE"}},
      {"bench",
       {"usage: psplat bench [options]", "--splats N,N,...", "(default: 100000,400000,1000000)", "--diameters D,D,...",
        "(default: 2,4,8)", "--size WxH", "(default: 512x512)", "--format rgba8|rgba16|rgba16f|rgba32f",
        "--composite over|under|xray", "--backend B,B,...", "--aa S,S,...", "(default: none)", "--footprint M,M,...", "(default: plane)",
        "--kernel gaussian|cubic", "(default: gaussian)", "--repeat N", "(default: 5)", "--device NAME", "--json FILE", "--scene SCENE"}},
  };
  for (const auto& [command, texts] : commands) {
    const Outcome r = run(command + " --help");
    EXPECT_EQ(r.exitCode, 0) << command;
    // Descriptions wrap: compare with every run of white space read as one space.
    std::string help;
    for (char c : r.output)
      if (!std::isspace(static_cast<unsigned char>(c))) help += c;
      else if (!help.empty() && help.back() != ' ') help += ' ';
    for (const std::string& text : texts) EXPECT_NE(help.find(text), std::string::npos) << command << ": " << text;
  }
}

// Every command reads its command line one way (app/cli/command_line.h): a missing value, a
// repeated option and an unknown option are usage errors, exit code 2, with exactly one line,
// "psplat COMMAND: SENTENCE (see psplat COMMAND --help)", and nothing written.
struct UsageCase {
  const char* name;
  std::string command;
  std::string arguments;  // OUT becomes a path in the test's own directory
  std::string sentence;
};

void PrintTo(const UsageCase& c, std::ostream* os) { *os << c.name; }

class CliUsageTest : public CliTest, public ::testing::WithParamInterface<UsageCase> {};

TEST_P(CliUsageTest, IsRefusedWithOneSentenceAndWritesNothing) {
  const UsageCase& c = GetParam();
  std::string args = c.arguments;
  for (std::size_t at; (at = args.find("OUT")) != std::string::npos;) args.replace(at, 3, path("out"));
  const Outcome r = run(c.command + " " + args);
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_EQ(r.output, "psplat " + c.command + ": " + c.sentence + " (see psplat " + c.command + " --help)\n");
  EXPECT_TRUE(fs::is_empty(folder())) << "a refused command wrote into " << folder();
}

INSTANTIATE_TEST_SUITE_P(
    EveryCommand, CliUsageTest,
    ::testing::Values(
        UsageCase{"RenderMissingValue", "render", "checkerboard -o OUT.png --aa", "--aa needs a value"},
        UsageCase{"RenderMissingOutput", "render", "checkerboard -o", "-o needs a value"},
        UsageCase{"RenderDistributedIsPsplatMpis", "render", "checkerboard --distributed -o OUT.exr",
                  "--distributed renders under MPI, which this psplat does not link: configure with -DPSPLAT_MPI=ON "
                  "(./setup.sh --mpi) and run mpirun -np N build/psplat_mpi render SCENE --distributed -o OUT.exr "
                  "(docs/distributed.md)"},
        UsageCase{"RenderRepeatedOption", "render", "checkerboard --aa none --aa swan -o OUT.png",
                  "--aa was given more than once"},
        UsageCase{"RenderRepeatedSwitch", "render", "checkerboard --show-k -o OUT.png --show-k",
                  "--show-k was given more than once"},
        UsageCase{"RenderRepeatedOutput", "render", "checkerboard -o OUT.png --output OUT.exr", "-o was given more than once"},
        UsageCase{"RenderUnknownOption", "render", "checkerboard --frobnicate -o OUT.png", "unknown option --frobnicate"},
        UsageCase{"RenderUnknownOptionWithValue", "render", "checkerboard --frobnicate=3 -o OUT.png",
                  "unknown option --frobnicate"},
        UsageCase{"RenderSecondScene", "render", "checkerboard other -o OUT.png",
                  "more than one scene given (\"checkerboard\" and \"other\")"},
        UsageCase{"RenderBadSize", "render", "checkerboard --size 256 -o OUT.png",
                  "--size expects WIDTHxHEIGHT such as 256x256, got \"256\""},
        UsageCase{"RenderNoScene", "render", "-o OUT.png", "no scene given"},
        UsageCase{"FlythroughMissingValue", "flythrough", "checkerboard -o OUT.png --frames", "--frames needs a value"},
        UsageCase{"FlythroughRepeatedOption", "flythrough", "checkerboard --frames 3 --frames 4 -o OUT.png",
                  "--frames was given more than once"},
        UsageCase{"FlythroughRepeatedSceneOption", "flythrough", "checkerboard --size 8x8 --size 8x8 -o OUT.png",
                  "--size was given more than once"},
        UsageCase{"FlythroughRepeatedEngineOption", "flythrough", "checkerboard --device a --device b -o OUT.png",
                  "--device was given more than once"},
        UsageCase{"FlythroughUnknownOption", "flythrough", "checkerboard --frobnicate 3 -o OUT.png",
                  "unknown option --frobnicate"},
        UsageCase{"FlythroughBadRows", "flythrough", "checkerboard --rows 5 -o OUT.png", "--rows expects A:B, got \"5\""},
        UsageCase{"FlythroughNoOutput", "flythrough", "checkerboard", "no output file given (-o STRIP.png)"},
        UsageCase{"BenchMissingValue", "bench", "--json OUT.json --repeat", "--repeat needs a value"},
        UsageCase{"BenchRepeatedOption", "bench", "--aa none --aa swan --json OUT.json", "--aa was given more than once"},
        UsageCase{"BenchRepeatedEngineOption", "bench", "--format rgba8 --format rgba16f --json OUT.json",
                  "--format was given more than once"},
        // Before CLI11, bench took the argument after an unknown option as its value.
        UsageCase{"BenchUnknownOption", "bench", "--json OUT.json --frobnicate", "unknown option --frobnicate"},
        UsageCase{"BenchUnknownOptionBeforeAValue", "bench", "--frobnicate 5 --json OUT.json", "unknown option --frobnicate"},
        UsageCase{"BenchStrayArgument", "bench", "fast --json OUT.json", "unknown argument fast"},
        UsageCase{"BenchBadSchemeInList", "bench", "--aa none,fancy --json OUT.json",
                  "--aa is \"fancy\"; it must be none, swan, ewa or mip"},
        UsageCase{"BenchBadFormat", "bench", "--format rgb --json OUT.json",
                  "--format is \"rgb\"; it must be rgba8, rgba16, rgba16f or rgba32f"}),
    [](const auto& info) { return std::string(info.param.name); });

struct BadInput {
  const char* name;
  std::string scene;      // written to bad.json unless it is a built-in name
  std::string arguments;  // after the scene
  int exitCode;
  std::string message;    // must appear in the output
};

void PrintTo(const BadInput& bad, std::ostream* os) { *os << bad.name; }

class CliErrorTest : public CliTest, public ::testing::WithParamInterface<BadInput> {};

TEST_P(CliErrorTest, ExitsNonZeroWithOneSentenceAndLeavesNoFile) {
  const BadInput& bad = GetParam();
  std::string scene = bad.scene;
  if (scene.find('{') != std::string::npos || scene.empty()) scene = write("bad.json", bad.scene);
  if (scene == "MISSING") scene = path("missing.json");
  std::string args = bad.arguments;
  for (std::size_t at; (at = args.find("OUT")) != std::string::npos;) args.replace(at, 3, path("out"));
  const Outcome r = run("render " + scene + " " + args);
  EXPECT_EQ(r.exitCode, bad.exitCode) << r.output;
  EXPECT_NE(r.output.find(bad.message), std::string::npos) << "output was: " << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one line: " << r.output;
  for (const auto& entry : fs::directory_iterator(folder()))
    EXPECT_EQ(entry.path().extension(), ".json") << "left behind: " << entry.path();
}

std::string withSplat(const std::string& splat) {
  return R"({"image": {"width": 16, "height": 16}, "camera": {"eye": [0,0,-5], "target": [0,0,0]}, "splats": [)" + splat + "]}";
}

INSTANTIATE_TEST_SUITE_P(
    BadInputs, CliErrorTest,
    ::testing::Values(
        BadInput{"UnknownFlag", "checkerboard", "--frobnicate -o OUT.png", 2, "unknown option --frobnicate"},
        BadInput{"BadAA", "checkerboard", "--aa fancy -o OUT.png", 2, "--aa is \"fancy\"; it must be none, swan, ewa or mip"},
        BadInput{"BadFootprint", "checkerboard", "--footprint oblique -o OUT.png", 2,
                 "--footprint is \"oblique\"; it must be plane, ray or exact"},
        BadInput{"BadSize", "checkerboard", "--size 0x10 -o OUT.png", 2, "--size width is 0"},
        BadInput{"NoOutput", "checkerboard", "", 2, "no output file given"},
        BadInput{"MissingScene", "MISSING", "-o OUT.png", 1, "missing.json: no such scene file"},
        BadInput{"MalformedJson", "{\"image\": {\"width\": 16,,}}", "-o OUT.png", 1, "is not valid JSON (line 1"},
        BadInput{"WrongFieldType", R"({"image": {"width": "wide", "height": 16}})", "-o OUT.png", 1,
                 "field image.width must be a whole number, got \"wide\""},
        BadInput{"UnknownField", R"({"camra": {}})", "-o OUT.png", 1, "unknown field camra"},
        BadInput{"NaNPosition", withSplat(R"({"position": [NaN, 0, 0]})"), "-o OUT.png", 1,
                 "NaN and Infinity are not JSON numbers"},
        BadInput{"HugePosition", withSplat(R"({"position": [1e999, 0, 0]})"), "-o OUT.png", 1,
                 "holds a number too large for a double '1e999'; every value must be finite"},
        BadInput{"AlphaOutOfRange", withSplat(R"({"position": [0, 0, 0], "alpha": 2})"), "-o OUT.png", 1,
                 "field splats[0].alpha is 2"},
        BadInput{"ZeroImageSize", R"({"image": {"width": 0, "height": 16}})", "-o OUT.png", 1,
                 "field image.width is 0; it must lie in [1, 16384]"},
        BadInput{"UnwritableOutput", "checkerboard", "-o OUT/nodir/image.png", 1, "does not exist"},
        BadInput{"UnsupportedOutputType", "checkerboard", "-o OUT.bmp", 1, "unsupported image type \".bmp\""},
        BadInput{"StatsNotJson", "checkerboard", "-o OUT.png --stats OUT.txt", 1, "give it a .json name"},
        BadInput{"NoSuchDevice", "checkerboard", "--device no-such-gpu -o OUT.png", 1,
                 "no Vulkan device matches --device \"no-such-gpu\"; available: "},
        BadInput{"UnknownGenerator", R"({"generator": {"type": "teapot"}})", "-o OUT.png", 1,
                 "field generator.type is \"teapot\", which is no built-in generator"},
        BadInput{"DegenerateCamera", R"({"camera": {"eye": [1,2,3], "target": [1,2,3]}, "splats": []})", "-o OUT.png", 1,
                 "bad.json: camera.eye and camera.target are the same point [1, 2, 3]"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace

// psplat hw and psplat hw advise as a user runs them: the report, the stats JSON, the error
// image, and the one-sentence refusals with their exit codes.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <tuple>

#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <nlohmann/json.hpp>

#include "tests/common/lavapipe.h"
#include "tests/common/run_psplat.h"
#include "tests/common/temp_folder.h"

namespace {

using psplat::test::Outcome;
using psplat::test::runPsplat;

nlohmann::json readJson(const std::filesystem::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

// Each test writes into its own folder (tests/common/temp_folder.h), removed afterwards.
class HwCli : public psplat::test::TempFolderTest {
 protected:
  static std::filesystem::path scratch(const std::string& name) { return path(name); }

  // A few faint splats beyond k: small enough that advise's sweep takes a moment.
  std::string farScene() const {
    const auto path = scratch("far.json");
    std::ofstream out(path);
    out << R"({"image": {"width": 32, "height": 32}, "camera": {"eye": [0, 0, 0], "target": [0, 0, 1]},
               "splats": [{"position": [0.5, 0.3, 300], "alpha": 0.9}, {"position": [-8, 4, 600], "alpha": 0.9},
                          {"position": [6, -5, 900], "color": [1, 0, 0]}]})";
    return path.string();
  }
};

TEST_F(HwCli, ReportsErrorAgainstTheReferenceAndWritesStatsAndTheErrorImage) {
  const auto stats = scratch("hw.json"), exr = scratch("error.exr");
  const Outcome r = runPsplat("hw " + farScene() + " --accum unorm8 --color unorm8 --stats " + stats.string() + " -o " +
                              exr.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("vanished_splats"), std::string::npos);
  const nlohmann::json j = readJson(stats);
  for (const char* key : {"max_abs_error", "rms_error", "psnr_db", "vanished_splats", "splats_drawn"})
    EXPECT_TRUE(j.contains(key)) << key;
  // f = 27.7 px, k = 27.7: the splats lie at d/k = 10.8, 21.7 and 32.5; (k/d)^2 = 8.5e-3,
  // 2.1e-3 and 9.5e-4; unorm8's half step is 2.0e-3, so the two farther ones vanish.
  EXPECT_EQ(j["vanished_splats"], 2);
  // The error image: model minus reference; the vanished splats leave negative alpha error.
  Imf::InputFile file(exr.string().c_str());
  const Imath::Box2i window = file.header().dataWindow();
  ASSERT_EQ(window.max.x - window.min.x + 1, 32);
  std::vector<float> alpha(32 * 32);
  Imf::FrameBuffer frame;
  frame.insert("A", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(alpha.data()), sizeof(float), 32 * sizeof(float)));
  file.setFrameBuffer(frame);
  file.readPixels(window.min.y, window.max.y);
  EXPECT_LT(*std::min_element(alpha.begin(), alpha.end()), -1e-4f);
}

TEST_F(HwCli, AdviseGivesTheFewestBitsPerFamily) {
  const auto stats = scratch("advise.json");
  const Outcome r = runPsplat("hw advise " + farScene() + " --tolerance 0.5 --stats " + stats.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const nlohmann::json j = readJson(stats);
  const int unorm = j["required_bits"]["unorm"];
  EXPECT_GE(unorm, 9);  // unorm8 loses two splats outright
  EXPECT_LE(unorm, 16);
  EXPECT_GT(int(j["required_bits"]["minifloat"]), 0);
  for (const auto& row : j["rows"])
    if (row["family"] == "unorm" && int(row["bits"]) < unorm) {
      EXPECT_FALSE(bool(row["within_tolerance"]));
    }
}

TEST_F(HwCli, RefusesBadFormatsAndPoliciesWithOneSentence) {
  const std::pair<const char*, const char*> cases[] = {
      {"--accum unorm40", "--accum \"unorm40\" is not a number format: unorm takes 1 to 32 bits"},
      {"--accum e5m6 --policy lavapipe", "policy lavapipe models lavapipe's blending"},
      {"--accum unorm8 --rounding sideways", "--rounding \"sideways\" is not a rounding mode"},
      {"--accum e5m6 --compare-gpu", "--compare-gpu needs one format for every channel"},
  };
  for (const auto& [args, message] : cases) {
    const Outcome r = runPsplat("hw " + farScene() + " " + args);
    EXPECT_NE(r.exitCode, 0) << args;
    EXPECT_NE(r.output.find(message), std::string::npos) << args << ": " << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  }
  EXPECT_EQ(runPsplat("hw " + farScene()).exitCode, 2);  // no --accum: a usage error
}

// hw and hw advise read their command lines as every psplat command does (app/cli/
// command_line.h): a missing value, a repeated option and an unknown option are usage errors,
// exit code 2, with exactly one line naming the command, and nothing is written.
TEST_F(HwCli, RefusesAMissingValueARepeatedOptionAndAnUnknownOneWithOneSentence) {
  const std::string stats = " --stats " + scratch("s.json").string(), exr = " -o " + scratch("e.exr").string();
  const std::tuple<std::string, std::string, std::string> cases[] = {
      {"hw", "checkerboard" + stats + exr + " --accum", "--accum needs a value"},
      {"hw", "checkerboard --accum unorm8" + stats + " --threads", "--threads needs a value"},
      {"hw", "checkerboard --accum unorm8 --accum unorm12" + stats + exr, "--accum was given more than once"},
      {"hw", "checkerboard --accum unorm8 --compare-gpu --compare-gpu" + stats + exr,
       "--compare-gpu was given more than once"},
      {"hw", "checkerboard --accum unorm8 --aa none --aa swan" + stats + exr, "--aa was given more than once"},
      {"hw", "checkerboard --accum unorm8 --frobnicate" + stats + exr, "unknown option --frobnicate"},
      {"hw", "checkerboard other --accum unorm8" + stats + exr, "more than one scene given (\"checkerboard\" and \"other\")"},
      {"hw", "checkerboard" + stats + exr, "no --accum FORMAT given (e.g. --accum unorm8)"},
      {"hw advise", "checkerboard" + stats + " --tolerance", "--tolerance needs a value"},
      {"hw advise", "checkerboard --tolerance 1 --tolerance 2" + stats, "--tolerance was given more than once"},
      {"hw advise", "checkerboard --size 8x8 --size 8x8" + stats, "--size was given more than once"},
      {"hw advise", "checkerboard --frobnicate 3" + stats, "unknown option --frobnicate"},
      {"hw advise", "checkerboard --compare-gpu" + stats, "--compare-gpu applies to psplat hw, not to advise"},
      {"hw advise", stats, "no scene given"},
  };
  for (const auto& [command, args, sentence] : cases) {
    const Outcome r = runPsplat(command + " " + args);
    EXPECT_EQ(r.exitCode, 2) << command << " " << args << ": " << r.output;
    EXPECT_EQ(r.output, "psplat " + command + ": " + sentence + " (see psplat " + command + " --help)\n")
        << command << " " << args;
    EXPECT_TRUE(std::filesystem::is_empty(folder())) << command << " " << args << " wrote into " << folder();
  }
}

TEST_F(HwCli, HelpNamesEveryOptionOfBothCommands) {
  for (const std::string command : {"hw", "hw advise"}) {
    const Outcome r = runPsplat(command + " --help");
    EXPECT_EQ(r.exitCode, 0) << command;
    for (const char* flag : {"usage: psplat hw SCENE --accum FORMAT", "psplat hw advise SCENE", "--accum FORMAT",
                             "--color FORMAT", "--rounding MODE", "--policy NAME", "--operator NAME",
                             "--table-format FORMAT", "--attenuation-format FORMAT", "--subpixel-bits N", "--threads N",
                             "--compare-gpu", "--device NAME", "--tolerance LSB", "-o, --output FILE.exr",
                             "--stats FILE.json", "--aa", "--composite", "--show-k", "--lut-entries", "-h, --help"})
      EXPECT_NE(r.output.find(flag), std::string::npos) << command << ": " << flag;
  }
}

// --backend compute is the compute policy: the model is the compute backend's, the stats say
// so, and --compare-gpu renders with that backend and matches it bit for bit.
TEST_F(HwCli, BackendComputeModelsAndComparesWithTheComputeBackend) {
  const auto stats = scratch("compute.json");
  const Outcome model = runPsplat("hw checkerboard --size 48x32 --accum unorm8 --backend compute --stats " + stats.string());
  ASSERT_EQ(model.exitCode, 0) << model.output;
  EXPECT_NE(model.output.find("policy compute"), std::string::npos) << model.output;
  nlohmann::json j = readJson(stats);
  EXPECT_EQ(j["policy"], "compute");
  EXPECT_EQ(j["backend"], "compute");
  const Outcome raster = runPsplat("hw checkerboard --size 48x32 --accum unorm8 --backend raster --stats " + stats.string());
  ASSERT_EQ(raster.exitCode, 0) << raster.output;
  EXPECT_EQ(readJson(stats)["backend"], "raster");

  PSPLAT_SKIP_UNLESS_LAVAPIPE();
  const psplat::test::Outcome compared = psplat::test::runPsplat(
      "hw checkerboard --size 96x64 --accum fp32 --backend compute --compare-gpu --stats " + stats.string());
  ASSERT_EQ(compared.exitCode, 0) << compared.output;
  EXPECT_NE(compared.output.find("gpu_mismatched_pixels 0\n"), std::string::npos) << compared.output;
  j = readJson(stats);
  EXPECT_EQ(j["backend"], "compute");
  EXPECT_EQ(j["gpu_mismatched_pixels"], 0);
}

TEST_F(HwCli, RefusesABackendItsPolicyDoesNotModelNamingPolicyCompute) {
  const std::pair<std::string, std::string> cases[] = {
      {"--backend compute --policy lavapipe",
       "--backend compute is modelled by --policy compute alone (the compute backend has no blend unit); drop "
       "--policy lavapipe or give --policy compute"},
      {"--policy exact --backend compute", "drop --policy exact or give --policy compute"},
      {"--backend raster --policy compute",
       "--policy compute models the compute backend; drop --backend raster, or choose another --policy"},
  };
  for (const auto& [args, sentence] : cases) {
    const Outcome r = runPsplat("hw checkerboard --accum unorm8 " + args);
    EXPECT_EQ(r.exitCode, 2) << args << ": " << r.output;
    EXPECT_NE(r.output.find(sentence), std::string::npos) << args << ": " << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  }
  const Outcome advise = runPsplat("hw advise checkerboard --backend compute");
  EXPECT_EQ(advise.exitCode, 2) << advise.output;
  EXPECT_NE(advise.output.find("--backend compute (--policy compute) rounds only to the compute backend's four formats"),
            std::string::npos)
      << advise.output;
}

// --compare-gpu models the device's rasterizer: its sub-pixel bits and largest point, which the
// stats report; a --subpixel-bits other than the device's is refused, and without a device the
// model keeps the one given.
TEST_F(HwCli, CompareGpuModelsTheDevicesSubpixelBitsAndReportsThem) {
  const auto ctx = psplat::Context::create(psplat::contextOptionsFromEnvironment());  // the device psplat will pick
  const int bits = int(ctx->properties().limits.subPixelPrecisionBits);
  const auto stats = scratch("device.json");
  const psplat::test::Outcome r = psplat::test::runPsplat(
      "hw checkerboard --size 48x32 --accum unorm8 --policy lavapipe --compare-gpu --stats " + stats.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find(", " + std::to_string(bits) + " sub-pixel bits, points up to "), std::string::npos) << r.output;
  nlohmann::json j = readJson(stats);
  EXPECT_EQ(j["device_subpixel_bits"], bits);
  EXPECT_EQ(j["subpixel_bits"], bits);
  EXPECT_EQ(j["device_max_point_size"], double(ctx->maxPointSize()));

  const int other = bits == 4 ? 8 : 4;
  const Outcome refused =
      runPsplat("hw checkerboard --size 48x32 --accum unorm8 --compare-gpu --subpixel-bits " + std::to_string(other));
  EXPECT_EQ(refused.exitCode, 1) << refused.output;
  EXPECT_NE(refused.output.find("--subpixel-bits " + std::to_string(other) + " is not device \"" + ctx->deviceName() +
                                "\"'s " + std::to_string(bits) + ", which --compare-gpu models; drop --subpixel-bits"),
            std::string::npos)
      << refused.output;

  const Outcome model = runPsplat("hw checkerboard --size 48x32 --accum unorm8 --subpixel-bits 4 --stats " + stats.string());
  ASSERT_EQ(model.exitCode, 0) << model.output;
  j = readJson(stats);
  EXPECT_EQ(j["subpixel_bits"], 4);
  EXPECT_FALSE(j.contains("device_subpixel_bits"));
}

// The model's refusals name SplatUnitConfig's fields and its functions; psplat hw words them as
// the flags that set them.
TEST_F(HwCli, WordsTheModelsRefusalsAsTheFlagsThatSetThem) {
  const std::pair<std::string, std::string> cases[] = {
      {"--accum unorm8 --policy lavapipe --rounding toward-zero",
       "psplat hw: policy lavapipe rounds as lavapipe does (to nearest even, fp16 stores toward zero); --rounding "
       "toward-zero cannot apply to it\n"},
      {"--accum e5m6 --policy compute",
       "psplat hw: --policy compute rounds once to the compute backend's target, unorm8, unorm16, fp16 or fp32, not "
       "e5m6\n"},
  };
  for (const auto& [args, output] : cases) {
    const Outcome r = runPsplat("hw checkerboard --size 16x16 " + args);
    EXPECT_EQ(r.exitCode, 1) << args << ": " << r.output;
    EXPECT_EQ(r.output, output) << args;
  }
}

}  // namespace

namespace {

// --counters, --tile-heatmap, --trace and --cost-table as a user runs them (docs/hwmodel.md
// "Work counters"); the compute policy's counters against render --stats of the compute backend.
TEST_F(HwCli, CountersFileHoldsEveryStageAndMatchesTheComputeBackendsStats) {
  PSPLAT_SKIP_UNLESS_LAVAPIPE();
  const auto counters = scratch("c.json"), stats = scratch("r.json"), heatmap = scratch("tiles.png"),
             trace = scratch("trace.txt"), image = scratch("r.png");
  const Outcome model = runPsplat("hw checkerboard --size 64x48 --composite under --accum fp32 --policy compute --counters " +
                                  counters.string() + " --tile-heatmap " + heatmap.string() + " --trace " + trace.string());
  ASSERT_EQ(model.exitCode, 0) << model.output;
  const Outcome device = runPsplat("render checkerboard --size 64x48 --composite under --backend compute -o " +
                                   image.string() + " --stats " + stats.string());
  ASSERT_EQ(device.exitCode, 0) << device.output;
  const nlohmann::json c = readJson(counters), r = readJson(stats);
  for (const char* key : {"splats_set_up", "tile_pairs", "fragments_generated", "fragments_shaded", "fragments_blended",
                          "fragments_killed_et", "bytes_fetched", "sort_key_bits", "per_tile", "cost"})
    EXPECT_TRUE(c.contains(key)) << key;
  for (const char* key : {"mean", "max", "histogram"}) EXPECT_TRUE(c["per_tile"].contains(key)) << key;
  EXPECT_EQ(c["fragments_generated"], r["pixel_evaluations"]);
  EXPECT_EQ(c["fragments_killed_et"], r["skipped_evaluations"]);
  EXPECT_GT(c["fragments_killed_et"].get<std::uint64_t>(), 0u);
  EXPECT_EQ(c["bin_entries"], r["tile_entries"]);
  // The heat map is a PNG; the trace's fragments are the rasteriser's coverage, which the
  // raster policy's counters count.
  std::ifstream png(heatmap, std::ios::binary);
  char signature[8] = {};
  png.read(signature, 8);
  EXPECT_EQ(std::string(signature + 1, 3), "PNG");
  const Outcome raster = runPsplat("hw checkerboard --size 64x48 --composite under --accum unorm8 --counters " + counters.string());
  ASSERT_EQ(raster.exitCode, 0) << raster.output;
  std::ifstream in(trace);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("# psplat trace 1: scene checkerboard, 64x48, tile 16, policy compute", 0), 0u) << line;
  std::uint64_t fragments = 0, listed = 0;
  while (std::getline(in, line)) {
    if (line.rfind("tile ", 0) == 0) fragments += std::stoull(line.substr(line.rfind(' ') + 1));
    else if (line[0] != '#') ++listed;
  }
  EXPECT_EQ(fragments, listed);
  EXPECT_EQ(fragments, readJson(counters)["fragments_generated"].get<std::uint64_t>());
}

TEST_F(HwCli, RefusesBadCounterOptionsWithOneSentence) {
  const auto table = scratch("cost.json");
  std::ofstream(table) << R"({"blend": {"ns": -1}})";
  const auto unknown = scratch("unknown.json");
  std::ofstream(unknown) << R"({"multiply": {"ns": 1}})";
  const std::tuple<std::string, std::string, int> cases[] = {
      {"--cost-table " + table.string(), table.string() + ": \"blend.ns\" is -1; it must be a number at least 0", 1},
      {"--cost-table " + unknown.string(), "\"multiply\" is not an operation; the table's are setup, sort_key", 1},
      {"--tile-heatmap tiles.jpg", "tiles.jpg: the tile heat map is a PNG image; give it a .png name", 1},
      {"--counters c.txt", "c.txt: the counters file is JSON; give it a .json name", 1},
      {"--counter-tile 0", "--counter-tile", 2},
  };
  for (const auto& [args, message, code] : cases) {
    const Outcome r = runPsplat("hw " + farScene() + " --accum unorm8 " + args);
    EXPECT_EQ(r.exitCode, code) << args << ": " << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << args << ": " << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  }
  const Outcome advise = runPsplat("hw advise " + farScene() + " --counters c.json");
  EXPECT_EQ(advise.exitCode, 2) << advise.output;
  EXPECT_NE(advise.output.find("apply to psplat hw, not to advise"), std::string::npos) << advise.output;
}

}  // namespace

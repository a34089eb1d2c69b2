// psplat tradeoff on a small scene, as a user runs it: every row present with a time and
// errors, a finer footprint table measurably better than a coarse one, --tolerance choosing the
// cheapest row within it and naming the next cheaper (checked against the rows of the JSON, with
// bits per pixel for the cost), --resume keeping finished rows,
// and bad sweeps refused before anything renders. Validation layer on.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/common/gaussian_files.h"
#include "tests/common/run_psplat.h"
#include "tests/common/temp_folder.h"

namespace {
namespace fs = std::filesystem;

using psplat::test::Outcome;
Outcome run(const std::string& args) { return psplat::test::runPsplat("tradeoff " + args); }

class Tradeoff : public psplat::test::TempFolderTest {
 protected:
  static nlohmann::json read(const std::string& name) {
    std::ifstream in(path(name));
    return nlohmann::json::parse(in);
  }
};

const char* kSmall = "checkerboard --size 48x40 --frames 1 --ref-samples 4";

// A few large, smooth splats: no aliasing to speak of, so the table's resolution shows.
const char* kSmooth = R"({"camera": {"eye": [0,0,-10], "target": [0,0,0], "up": [0,1,0], "fov_y_deg": 60},
  "image": {"width": 48, "height": 40}, "spacing": 1.0, "kernel": {"type": "gaussian", "radius": 2.0},
  "splats": [{"position": [0,0,0], "color": [1,0.5,0], "alpha": 0.5}, {"position": [1.5,0.5,1], "color": [0,0.5,1], "alpha": 0.7},
             {"position": [-1.2,-0.4,2], "color": [0.2,1,0.2], "alpha": 0.9}]})";

TEST_F(Tradeoff, EveryRowHasATimeAndErrorsAndAFinerTableIsMoreAccurate) {
  const std::string scene = path("smooth.json");
  std::ofstream(scene) << kSmooth;
  const Outcome o = run(scene + " --frames 1 --ref-samples 4 --sweep aa=none,swan lut=4,4096 --json " + path("t.json") + " --csv " +
                        path("t.csv") + " --plot " + path("t.png"));
  ASSERT_EQ(o.exitCode, 0) << o.output;
  const nlohmann::json doc = read("t.json");
  EXPECT_NE(doc["device"].get<std::string>(), "");
  ASSERT_EQ(doc["rows"].size(), 4u);
  std::map<std::string, double> rmse;
  for (const auto& row : doc["rows"]) {
    EXPECT_GT(row["frame_ms"].get<double>(), 0.0);
    EXPECT_TRUE(std::isfinite(row["rmse"].get<double>()));
    EXPECT_GT(row["psnr_db"].get<double>(), 0.0);
    rmse[row["aa"].get<std::string>() + " " + std::to_string(row["lut"].get<int>())] = row["rmse"].get<double>();
  }
  for (const char* aa : {"none", "swan"})
    EXPECT_LT(rmse[std::string(aa) + " 4096"], rmse[std::string(aa) + " 4"]) << aa;
  EXPECT_GT(fs::file_size(path("t.png")), 1000u);
  std::ifstream csv(path("t.csv"));
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("aa,footprint,kernel,lut,format,accum,path,", 0), 0u);
  EXPECT_NE(o.output.find("| configuration |"), std::string::npos);
}

// Stage knobs are sweep keys of the model rows. A red splat at depth 11 in front of a blue one
// at 12, and a green one at 10 beside them: a 1-bit depth key over [10, 12] puts red and blue in
// one bucket, drawn in input order (red first, so blue covers it), which the float64 key does not;
// the rows name the knob and the JSON and CSV keep it.
TEST_F(Tradeoff, StageKnobsAreSweepKeysOfTheModelRows) {
  const std::string scene = path("pair.json");
  std::ofstream(scene) << R"({"camera": {"eye": [0,0,-10], "target": [0,0,0], "up": [0,1,0], "fov_y_deg": 60},
    "image": {"width": 48, "height": 40}, "spacing": 1.0, "kernel": {"type": "gaussian", "radius": 2.0},
    "splats": [{"position": [0,0,1], "color": [1,0,0], "alpha": 0.9}, {"position": [0.3,0,2], "color": [0,0,1], "alpha": 0.9},
               {"position": [-4,0,0], "color": [0,1,0], "alpha": 0.9}]})";
  const Outcome o = run(scene + " --frames 1 --ref-samples 4 --sweep accum=fp32 sort_key_bits=1,64 --json " +
                        path("s.json") + " --csv " + path("s.csv"));
  ASSERT_EQ(o.exitCode, 0) << o.output;
  const nlohmann::json doc = read("s.json");
  ASSERT_EQ(doc["rows"].size(), 2u);
  std::map<std::string, double> rmse;
  for (const auto& row : doc["rows"]) {
    EXPECT_EQ(row["path"], "model");
    rmse[row["stages"]["sort_key_bits"].get<std::string>()] = row["rmse"].get<double>();
  }
  EXPECT_GT(rmse["1"], 2.0 * rmse["64"]);
  EXPECT_NE(o.output.find("accum=fp32 sort_key_bits=1 |"), std::string::npos) << o.output;
  std::ifstream csv(path("s.csv"));
  std::string header, first;
  std::getline(csv, header);
  std::getline(csv, first);
  EXPECT_NE(header.find(",stages"), std::string::npos);
  EXPECT_NE(first.find(",sort_key_bits=1"), std::string::npos) << first;
}

// The cost is bits per pixel (--cost bits), which no timing moves: accumulation buffers of
// unorm4, unorm8 and fp32 hold 16, 32 and 128 bits, and unorm4 is far the least accurate, so
// a tolerance between the best and the worst error has a cheapest row within it and a cheaper
// one outside.
TEST_F(Tradeoff, ToleranceChoosesTheCheapestRowWithinItAndNamesTheNextCheaper) {
  const std::string sweep = std::string(kSmall) + " --sweep accum=unorm4,unorm8,fp32 --cost bits";
  const Outcome first = run(sweep + " --json " + path("a.json"));
  ASSERT_EQ(first.exitCode, 0) << first.output;
  double best = INFINITY, worst = 0.0;
  const nlohmann::json rows = read("a.json")["rows"];
  ASSERT_EQ(rows.size(), 3u);
  for (const auto& row : rows)
    best = std::min(best, row["rmse"].get<double>()), worst = std::max(worst, row["rmse"].get<double>());
  ASSERT_LT(best, worst);
  const double tolerance = 0.5 * (best + worst);
  const Outcome o = run(sweep + " --tolerance " + std::to_string(tolerance) + " --json " + path("b.json"));
  ASSERT_EQ(o.exitCode, 0) << o.output;
  const nlohmann::json doc = read("b.json");
  EXPECT_EQ(doc["cost"], "bits");
  // The cheapest row within the tolerance, and the costliest of the rows cheaper than it.
  std::string cheapest, nextCheaper;
  int cheapestBits = 1 << 30, nextBits = 0;
  for (const auto& row : doc["rows"])
    if (row["rmse"].get<double>() <= tolerance && row["bits_per_pixel"].get<int>() < cheapestBits)
      cheapestBits = row["bits_per_pixel"].get<int>(), cheapest = row["key"].get<std::string>();
  for (const auto& row : doc["rows"])
    if (row["bits_per_pixel"].get<int>() < cheapestBits && row["bits_per_pixel"].get<int>() > nextBits) {
      EXPECT_GT(row["rmse"].get<double>(), tolerance) << row["key"];
      nextBits = row["bits_per_pixel"].get<int>(), nextCheaper = row["key"].get<std::string>();
    }
  ASSERT_FALSE(cheapest.empty());
  ASSERT_FALSE(nextCheaper.empty()) << "unorm4 is the cheapest row and must lie outside the tolerance";
  EXPECT_EQ(doc["choice"]["chosen"].get<std::string>(), cheapest);
  ASSERT_TRUE(doc["choice"].contains("next_cheaper")) << doc["choice"].dump();
  EXPECT_EQ(doc["choice"]["next_cheaper"].get<std::string>(), nextCheaper);
  EXPECT_NE(o.output.find("cheapest within rmse"), std::string::npos);
}

TEST_F(Tradeoff, ResumeKeepsTheRowsAlreadyMeasured) {
  ASSERT_EQ(run(std::string(kSmall) + " --sweep lut=16 --json " + path("r.json")).exitCode, 0);
  const double before = read("r.json")["rows"][0]["frame_ms"].get<double>();
  const Outcome o = run(std::string(kSmall) + " --sweep lut=16,64 --json " + path("r.json") + " --resume");
  ASSERT_EQ(o.exitCode, 0) << o.output;
  const nlohmann::json doc = read("r.json");
  ASSERT_EQ(doc["rows"].size(), 2u);
  EXPECT_EQ(doc["rows"][0]["frame_ms"].get<double>(), before);  // not measured again
  EXPECT_NE(o.output.find("resuming: 1 of the rows"), std::string::npos);
  EXPECT_EQ(o.output.find("configuration 1 of 2"), std::string::npos);
  EXPECT_NE(o.output.find("configuration 2 of 2"), std::string::npos);
}

struct BadSweep {
  const char* name;
  const char* args;
  const char* message;
};

class TradeoffRefuses : public Tradeoff, public ::testing::WithParamInterface<BadSweep> {};

TEST_P(TradeoffRefuses, WithOneSentenceBeforeAnythingRenders) {
  const Outcome o = run(std::string("checkerboard ") + GetParam().args + " --json " + path("x.json"));
  EXPECT_EQ(o.exitCode, 2) << o.output;
  EXPECT_NE(o.output.find(GetParam().message), std::string::npos) << o.output;
  EXPECT_FALSE(fs::exists(path("x.json")));
  EXPECT_EQ(o.output.find("configuration 1"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(
    Sweeps, TradeoffRefuses,
    ::testing::Values(
        BadSweep{"UnknownKey", "--sweep colour=red", "\"colour\" is not a sweep key"},
        BadSweep{"UnknownValue", "--sweep aa=none,fancy", "aa is \"fancy\"; it must be none, swan, ewa or mip"},
        BadSweep{"EmptyList", "--sweep aa=", "the list of values is empty"},
        BadSweep{"NoEquals", "--sweep aa", "expected KEY=V1,V2,... such as aa=none,swan"},
        BadSweep{"KeyTwice", "--sweep aa=none aa=swan", "--sweep names aa more than once"},
        BadSweep{"FormatAndAccum", "--sweep format=rgba8 accum=unorm8", "both choose the target's precision"},
        BadSweep{"BadLut", "--sweep lut=1", "lut is \"1\"; it must be a whole number of table entries"},
        BadSweep{"BadAccum", "--sweep accum=unorm99", "accum"},
        BadSweep{"StageWithoutAccum", "--sweep sort_key_bits=8,12", "stage knobs are the hardware model's; sweep accum"},
        BadSweep{"BadStageValue", "--sweep accum=fp32 alpha_eval=pwl:0",
                 "alpha_eval is \"pwl:0\"; pwl:N takes 1 to 1048576 segments"},
        BadSweep{"ToleranceNotANumber", "--sweep aa=none --tolerance small", "--tolerance expects a finite number, got \"small\""},
        BadSweep{"NoSweep", "--frames 2", "no --sweep given"},
        BadSweep{"BadMetric", "--sweep aa=none --metric snr", "--metric is \"snr\"; it must be rmse, max, psnr or energy"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace

// Gaussians with view-dependent colour of degree 3: drawing fewer degrees departs from the
// reference, which draws every degree the scene holds.
TEST_F(Tradeoff, ShDegreeIsASweepKeyWhoseLowerDegreesErrMore) {
  std::vector<psplat::test::GaussianPoint> points(60);
  for (std::size_t i = 0; i < points.size(); ++i) {
    auto& p = points[i];
    p.position = {float(i % 6) * 0.5f - 1.25f, float(i / 6) * 0.3f - 1.35f, float(i % 3) * 0.2f};
    p.dc = {0.2f, -0.3f, 0.1f};
    p.opacity = 1.0f;
    p.logScale = {-2.0f, -2.2f, -2.4f};
    p.rest.resize(45);
    for (std::size_t k = 0; k < 45; ++k) p.rest[k] = 0.3f * float(((i + 1) * (k + 3)) % 7) / 7.0f - 0.1f;
  }
  const std::string scene = path("sh.ply");
  std::ofstream(scene, std::ios::binary) << psplat::test::gaussianPly(points);
  const Outcome o = run(scene + " --size 48x40 --frames 1 --ref-samples 2 --sweep sh_degree=0,1,3 --json " + path("sh.json"));
  ASSERT_EQ(o.exitCode, 0) << o.output;
  const nlohmann::json doc = read("sh.json");
  ASSERT_EQ(doc["rows"].size(), 3u);
  std::map<int, double> rmse;
  for (const auto& row : doc["rows"]) rmse[row["sh_degree"].get<int>()] = row["rmse"].get<double>();
  EXPECT_GT(rmse[0], 2.0 * rmse[3]);
  EXPECT_GT(rmse[1], rmse[3]);
  const Outcome bad = run(scene + " --sweep sh_degree=4");
  EXPECT_EQ(bad.exitCode, 2) << bad.output;
  EXPECT_NE(bad.output.find("sh_degree is \"4\"; it must be a degree of view-dependent colour, 0 to 3"), std::string::npos)
      << bad.output;
}

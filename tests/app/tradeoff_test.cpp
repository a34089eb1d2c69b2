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

// Early termination's knobs are sweep keys too, and the rows count what it does. Eight splats of
// alpha 0.9 stacked in depth, composited front to back (under): a threshold of 0 blends every
// fragment the fragment stage hands on; 0.25 stops each pixel once it is 75% covered, so
// fragments are killed and the image lies further from the ground truth (each lost fragment would
// have added colour); a latency of 256 lets fragments in flight blend: fewer killed, closer to
// the truth. Every row blends or kills the same fragments in all.
TEST_F(Tradeoff, EarlyTerminationKnobsAreSweepKeysWhoseRowsCountWhatTheyKill) {
  std::string splats;
  for (int i = 0; i < 8; ++i)
    splats += std::string(i ? "," : "") + "{\"position\": [" + std::to_string(0.3 * (i % 3) - 0.3) + "," +
              std::to_string(0.2 * (i % 2)) + "," + std::to_string(0.5 * i) + "], \"color\": [" +
              std::to_string((i % 3) / 2.0) + "," + std::to_string(((i + 1) % 3) / 2.0) + "," +
              std::to_string(((i + 2) % 3) / 2.0) + "], \"alpha\": 0.9}";
  const std::string scene = path("stack.json");
  std::ofstream(scene) << R"({"camera": {"eye": [0,0,-10], "target": [0,0,0], "up": [0,1,0], "fov_y_deg": 60},
    "image": {"width": 48, "height": 40}, "spacing": 1.0, "kernel": {"type": "gaussian", "radius": 2.0},
    "splats": [)" << splats << "]}";
  const Outcome o = run(scene + " --composite under --frames 1 --ref-samples 2 --sweep accum=fp32 "
                        "et_threshold=0,0.25 et_latency=0,256 --json " + path("e.json") + " --csv " + path("e.csv"));
  ASSERT_EQ(o.exitCode, 0) << o.output;
  const nlohmann::json doc = read("e.json");
  ASSERT_EQ(doc["rows"].size(), 4u);
  std::map<std::string, nlohmann::json> rows;
  for (const auto& row : doc["rows"])
    rows[row["stages"]["et_threshold"].get<std::string>() + "/" + row["stages"]["et_latency"].get<std::string>()] = row;
  ASSERT_EQ(rows.size(), 4u) << doc.dump(1);
  auto killed = [&](const char* k) { return rows[k]["fragments_killed_et"].get<std::uint64_t>(); };
  auto all = [&](const char* k) { return rows[k]["fragments_blended"].get<std::uint64_t>() + killed(k); };
  auto rmse = [&](const char* k) { return rows[k]["rmse"].get<double>(); };
  EXPECT_EQ(killed("0/0"), 0u);
  EXPECT_EQ(killed("0/256"), 0u);
  EXPECT_EQ(rmse("0/0"), rmse("0/256"));  // no stop bit is ever set: the latency changes nothing
  EXPECT_GT(killed("0.25/0"), all("0/0") / 10) << "a quarter transmittance must stop many fragments";
  EXPECT_GT(killed("0.25/256"), 0u);
  EXPECT_LT(killed("0.25/256"), killed("0.25/0"));
  for (const char* k : {"0/256", "0.25/0", "0.25/256"}) EXPECT_EQ(all(k), all("0/0")) << k;
  EXPECT_GT(rmse("0.25/0"), 2.0 * rmse("0/0"));
  EXPECT_LT(rmse("0.25/256"), rmse("0.25/0"));
  EXPECT_NE(o.output.find("et_threshold=0.25 et_latency=256 |"), std::string::npos) << o.output;
  std::ifstream csv(path("e.csv"));
  std::string header;
  std::getline(csv, header);
  EXPECT_NE(header.find(",fragments_blended,fragments_killed_et"), std::string::npos) << header;
}

// Early termination is front to back: a row with it on a scene drawn back to front (over) is
// refused, naming the row, before the device starts.
TEST_F(Tradeoff, EarlyTerminationRowsOfABackToFrontSceneAreRefused) {
  const Outcome o = run("checkerboard --size 48x40 --sweep accum=fp32 et_threshold=0.001 --json " + path("x.json"));
  EXPECT_EQ(o.exitCode, 1) << o.output;
  EXPECT_NE(o.output.find("et_threshold=0.001: early termination applies to front-to-back compositing (under)"),
            std::string::npos) << o.output;
  EXPECT_FALSE(fs::exists(path("x.json")));
  EXPECT_EQ(o.output.find("configuration 1"), std::string::npos);
}

// Popping over a camera path (app/popping.h): a 4-bit depth key over the checkerboard's depth
// range buckets thousands of overlapping splats together, and as the camera orbits splats cross
// bucket edges and jump in the draw order, which the float64 reference's order does not; the
// engine's 64-bit key follows the reference's order, so its error image barely changes from
// frame to frame (float32 blending alone). Device rows have no popping.
TEST_F(Tradeoff, AShortDepthKeyPopsOverAnOrbitAndTheEnginesKeyDoesNot) {
  const Outcome o = run("checkerboard --size 64x48 --frames 4 --ref-samples 2 --camera-path orbit --sweep "
                        "accum=fp32 sort_key_bits=4,64 --json " + path("p.json"));
  ASSERT_EQ(o.exitCode, 0) << o.output;
  const nlohmann::json doc = read("p.json");
  ASSERT_EQ(doc["rows"].size(), 2u);
  std::map<std::string, double> popping;
  for (const auto& row : doc["rows"]) {
    ASSERT_TRUE(row["popping"].is_number()) << row.dump();
    popping[row["stages"]["sort_key_bits"].get<std::string>()] = row["popping"].get<double>();
  }
  EXPECT_GT(popping["4"], 1e-4);
  EXPECT_GT(popping["4"], 100.0 * popping["64"]);
  EXPECT_LT(popping["64"], 1e-6);
  EXPECT_EQ(doc["scene_options"]["camera_path"], "orbit");
  EXPECT_NE(o.output.find("| popping |"), std::string::npos) << o.output;
}

// A recorded path file serves too, and a device row next to the model rows has no popping.
TEST_F(Tradeoff, ACameraPathFileGivesTheFramesAndDeviceRowsHaveNoPopping) {
  std::ofstream(path("path.json")) << R"({"cameras": [{"eye": [0,0,-10], "target": [0,0,0]},
      {"eye": [0.2,0,-10], "target": [0,0,0]}, {"eye": [0.4,0,-10], "target": [0,0,0]}]})";
  const std::string scene = path("smooth.json");
  std::ofstream(scene) << kSmooth;
  const Outcome o = run(scene + " --frames 1 --ref-samples 2 --camera-path " + path("path.json") +
                        " --sweep accum=fp32,unorm4 --json " + path("f.json"));
  ASSERT_EQ(o.exitCode, 0) << o.output;
  const nlohmann::json rows = read("f.json")["rows"];
  ASSERT_EQ(rows.size(), 2u);
  std::map<std::string, double> popping;
  for (const auto& row : rows) popping[row["accum"].get<std::string>()] = row["popping"].get<double>();
  EXPECT_GT(popping["unorm4"], popping["fp32"]) << "unorm4's rounding changes as the splats move";
  const Outcome device = run(scene + " --frames 1 --ref-samples 2 --camera-path " + path("path.json") +
                             " --sweep aa=swan --json " + path("d.json"));
  ASSERT_EQ(device.exitCode, 0) << device.output;
  EXPECT_TRUE(read("d.json")["rows"][0]["popping"].is_null());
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
        BadSweep{"EtLatencyWithoutThreshold", "--sweep accum=fp32 et_latency=0,32",
                 "et_latency=...: the blend unit terminates early only with a threshold; sweep et_threshold as well"},
        BadSweep{"BadEtGranularity", "--sweep accum=fp32 et_threshold=0.001 et_granularity=warp",
                 "et_granularity \"warp\" is not a granularity"},
        BadSweep{"OrbitOfOneFrame", "--sweep accum=fp32 --camera-path orbit --frames 1",
                 "--camera-path orbit measures popping between frames; give --frames 2 or more"},
        BadSweep{"CameraPathNotJson", "--sweep accum=fp32 --camera-path circle",
                 "--camera-path circle: give orbit, dolly or a camera path FILE.json"},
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

// --cost model: each model row carries the work counters' estimate, and a row that blends more
// bits per fragment costs no less; device rows have none.
TEST_F(Tradeoff, CostModelRanksModelRowsByTheWorkCountersEstimate) {
  const Outcome o = run(std::string(kSmall) + " --sweep accum=unorm8,fp32 sort_key_bits=8,64 --cost model --json " +
                        path("m.json"));
  ASSERT_EQ(o.exitCode, 0) << o.output;
  const nlohmann::json doc = read("m.json");
  ASSERT_EQ(doc["rows"].size(), 4u);
  std::map<std::string, double> ns;
  for (const auto& row : doc["rows"]) {
    EXPECT_GT(row["model_ns"].get<double>(), 0.0) << row["key"];
    EXPECT_GT(row["model_pj"].get<double>(), 0.0) << row["key"];
    ns[row["accum"].get<std::string>() + " " + row["stages"]["sort_key_bits"].get<std::string>()] = row["model_ns"].get<double>();
  }
  // Fewer key bits, fewer sort passes: cheaper in the model.
  EXPECT_LT(ns["unorm8 8"], ns["unorm8 64"]);
  EXPECT_NE(o.output.find("Pareto front (*) of model against"), std::string::npos) << o.output;
}

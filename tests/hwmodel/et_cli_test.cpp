// psplat hw's early-termination and merging options as a user runs them: the counts in the
// report and the stats file, the default that is the compute backend's own (bit for bit against
// the device), and the one-sentence refusals with exit code 1.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/common/lavapipe.h"
#include "tests/common/run_psplat.h"
#include "tests/common/temp_folder.h"

namespace {

using psplat::test::Outcome;
using psplat::test::runPsplat;

class EtCli : public psplat::test::TempFolderTest {
 protected:
  nlohmann::json run(const std::string& args) {
    const auto stats = path("s.json");
    const Outcome r = runPsplat("hw checkerboard --size 96x64 --composite under " + args + " --stats " + stats);
    EXPECT_EQ(r.exitCode, 0) << args << ": " << r.output;
    std::ifstream in(stats);
    return nlohmann::json::parse(in);
  }
};

TEST_F(EtCli, CountsWhatEachKnobKillsAndBlendsInTheStatsFile) {
  // The compute policy terminates at 2^-10 per pixel unless told otherwise; 0 turns it off.
  const nlohmann::json compute = run("--accum fp32 --backend compute")["early_termination"];
  EXPECT_EQ(compute["threshold"], 0x1p-10);
  EXPECT_EQ(compute["granularity"], "pixel");
  EXPECT_GT(compute["fragments_killed_et"].get<std::uint64_t>(), 1000u);
  const nlohmann::json off = run("--accum fp32 --backend compute --et-threshold 0")["early_termination"];
  EXPECT_EQ(off["fragments_killed_et"], 0);
  const std::uint64_t all = off["fragments_blended"];
  EXPECT_EQ(compute["fragments_killed_et"].get<std::uint64_t>() + compute["fragments_blended"].get<std::uint64_t>(), all);
  // The blend unit: none by default; quads stop later than pixels; latency lets some through.
  EXPECT_EQ(run("--accum fp32")["early_termination"]["fragments_killed_et"], 0);
  const nlohmann::json pixel = run("--accum fp32 --et-threshold 0.0009765625")["early_termination"];
  const nlohmann::json quad = run("--accum fp32 --et-threshold 0.0009765625 --et-granularity quad --et-latency 16")["early_termination"];
  EXPECT_LT(quad["fragments_killed_et"].get<std::uint64_t>(), pixel["fragments_killed_et"].get<std::uint64_t>());
  EXPECT_GT(quad["fragments_in_flight_after_stop"].get<std::uint64_t>(), 0u);
  EXPECT_EQ(quad["latency"], 16);
  const nlohmann::json u8 = run("--accum fp32 --et-threshold 0.0009765625 --et-format unorm8")["early_termination"];
  EXPECT_GT(u8["fragments_killed_et"].get<std::uint64_t>(), pixel["fragments_killed_et"].get<std::uint64_t>());
  EXPECT_EQ(u8["format"], "unorm8");
  // Merging: batches of 4 make at least a quarter as many merges as blends.
  const nlohmann::json merge = run("--accum unorm8 --merge 4:fp16")["merge"];
  EXPECT_EQ(merge["batch"], 4);
  EXPECT_EQ(merge["format"], "fp16");
  EXPECT_GT(merge["merges"].get<std::uint64_t>(), 0u);
}

TEST_F(EtCli, TheComputePolicysDefaultTerminationIsTheDevicesBitForBit) {
  PSPLAT_SKIP_UNLESS_LAVAPIPE();
  const auto stats = path("s.json");
  const Outcome r = runPsplat("hw checkerboard --size 96x64 --composite under --accum fp32 --backend compute "
                              "--compare-gpu --stats " + stats);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("gpu_mismatched_pixels 0\n"), std::string::npos) << r.output;
  std::ifstream in(stats);
  EXPECT_GT(nlohmann::json::parse(in)["early_termination"]["fragments_killed_et"].get<std::uint64_t>(), 1000u);
}

TEST_F(EtCli, RefusesABadValueOrAKnobTheRunCannotModelInOneSentence) {
  const std::pair<std::string, std::string> cases[] = {
      {"--composite under --et-threshold 2",
       "psplat hw: --et-threshold \"2\" is not a transmittance threshold: give a number from 0 (off) to 1, e.g. "
       "0.0009765625 (2^-10, the compute backend's)\n"},
      {"--composite under --et-threshold 0.01 --et-granularity warp",
       "psplat hw: --et-granularity \"warp\" is not a granularity; known: pixel, quad (2x2), bin (the compute "
       "backend's), tile (16x16)\n"},
      {"--composite under --et-threshold 0.01 --et-latency -3",
       "psplat hw: --et-latency \"-3\" is not a latency: give a whole number of fragments, 0 or more\n"},
      {"--composite under --et-threshold 0.01 --et-format fp99",
       "psplat hw: --et-format \"fp99\" is not a number format: the name is not known; formats are unormN, fixedI.F, "
       "eXmY[-ftz][-sat], fp16, bf16 and fp32\n"},
      {"--composite under --merge 4",
       "psplat hw: --merge \"4\" is not K:FORMAT: give a batch of K >= 1 fragments and the merge's number format, "
       "e.g. 4:fp16\n"},
      {"--et-threshold 0.01",
       "psplat hw: --et-threshold applies to front-to-back compositing (--composite under), not over-premultiplied, "
       "which composites back to front, where no fragment knows what will lie in front of it\n"},
      {"--composite xray --et-threshold 0.01",
       "psplat hw: --et-threshold applies to front-to-back compositing (--composite under), not additive, which has "
       "no transmittance\n"},
      {"--composite under --et-latency 4",
       "psplat hw: --et-latency shapes the blend unit's early termination, which it does only with --et-threshold X\n"},
      {"--composite under --backend compute --merge 4:fp16",
       "psplat hw: --merge models the blend unit's batches; --policy compute accumulates each pixel in float32 "
       "registers\n"},
      {"--composite under --backend compute --et-granularity quad --compare-gpu",
       "psplat hw: --compare-gpu checks the device, which has only its policy's default early termination and no "
       "merging; drop --et-granularity\n"},
  };
  for (const auto& [args, output] : cases) {
    const Outcome r = runPsplat("hw checkerboard --size 16x16 --accum fp32 " + args);
    EXPECT_EQ(r.exitCode, 1) << args << ": " << r.output;
    EXPECT_EQ(r.output, output) << args;
  }
  const Outcome help = runPsplat("hw --help");
  for (const char* flag : {"--et-threshold X", "--et-format FORMAT", "--et-granularity G", "--et-latency N",
                           "--merge K:FORMAT"})
    EXPECT_NE(help.output.find(flag), std::string::npos) << flag;
}

}  // namespace

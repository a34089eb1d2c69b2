// psplat hw's stage knobs as a user gives them: each bad value refused in one sentence naming
// the option and the value (exit status 1), the combinations the engine or --show-k cannot
// model refused, and --stats reporting the error each knob alone adds to the defaults'.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/common/run_psplat.h"
#include "tests/common/temp_folder.h"

namespace {

using psplat::test::Outcome;
using psplat::test::runPsplat;

class HwStagesCli : public psplat::test::TempFolderTest {};

TEST_F(HwStagesCli, RefusesEachBadKnobValueInOneSentenceWithExitStatus1) {
  const std::pair<std::string, std::string> cases[] = {
      {"--setup-format unorm8",
       "psplat hw: --setup-format \"unorm8\" is not a set-up format: set-up values are pixel positions and sizes, "
       "beyond unorm's [0, 1]; give a minifloat (fp16, bf16, eXmY) or fixed point (fixedN, fixedI.F)\n"},
      {"--setup-format fixed17",
       "psplat hw: --setup-format \"fixed17\" is not a set-up format: fixedN takes 1 to 16 fraction bits (fixed16.N)\n"},
      {"--setup-format e9m2",
       "psplat hw: --setup-format \"e9m2\" is not a number format: a minifloat takes 2 to 8 exponent bits (8 is "
       "binary32's range)\n"},
      {"--subpixel-bits 17", "psplat hw: --subpixel-bits is \"17\"; it must be a whole number of sub-pixel bits from 0 "
                             "to 16\n"},
      {"--sort-key-bits 33", "psplat hw: --sort-key-bits is \"33\"; it must be 1 to 32 (a linear depth key of that "
                             "many bits) or 64 (the engine's float64 key, the default)\n"},
      {"--sort-scope bin", "psplat hw: --sort-scope is \"bin\"; it must be global (one order for the frame) or tile "
                           "(one order per tile)\n"},
      {"--alpha-eval table:1", "psplat hw: --alpha-eval is \"table:1\"; table:N takes 2 to 1048576 table entries, as "
                               "in table:16\n"},
      {"--alpha-eval spline:4", "psplat hw: --alpha-eval is \"spline:4\"; it must be table:N (a footprint table of N "
                                "entries), pwl:N (N linear segments in u^2) or exact\n"},
      {"--sort-key-bits 12 --show-k",
       "psplat hw: --sort-key-bits 12 sorts every splat by its depth key, and --show-k draws the line at k on top of "
       "that order; drop one of them\n"},
      {"--setup-format fp16 --compare-gpu",
       "psplat hw: --compare-gpu renders with the engine, which has no --setup-format fp16; drop it\n"},
      {"--alpha-eval table:64 --compare-gpu",
       "psplat hw: --compare-gpu renders with the engine, which has no --alpha-eval table:64; give --lut-entries 64 "
       "instead, which the engine draws\n"},
      {"--sort-scope tile --sort-key-bits 8 --policy compute",
       "psplat hw: the compute policy draws one global order; --sort-scope tile is modelled by the raster policies\n"},
  };
  for (const auto& [args, output] : cases) {
    const Outcome r = runPsplat("hw checkerboard --size 16x16 --accum unorm8 " + args);
    EXPECT_EQ(r.exitCode, 1) << args << ": " << r.output;
    EXPECT_EQ(r.output, output) << args;
  }
}

// The small checkerboard in fp32, where the accumulator adds almost nothing: a 4-bit depth key
// merges rows of the sheet into one bucket, drawn in input order, and adds many 8-bit steps;
// pwl:64 adds under one; every knob's value is in "stages" and the defaults' error comes first.
TEST_F(HwStagesCli, StatsGiveTheErrorEachKnobAloneAdds) {
  const auto stats = path("s.json");
  const Outcome r = runPsplat("hw checkerboard --size 64x48 --accum fp32 --sort-key-bits 4 --alpha-eval pwl:64 "
                              "--stats " + stats);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("stage sort_key_bits 4"), std::string::npos) << r.output;
  std::ifstream in(stats);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["stages"]["sort_key_bits"], 4);
  EXPECT_EQ(j["stages"]["alpha_eval"], "pwl:64");
  EXPECT_EQ(j["stages"]["setup_format"], "fp32");
  const nlohmann::json& e = j["stage_errors"];
  EXPECT_LT(e["defaults"]["max_error_lsb8"].get<double>(), 0.05);
  EXPECT_GT(e["sort_key_bits"]["added_max_error_lsb8"].get<double>(), 10.0);
  EXPECT_GT(e["alpha_eval"]["added_max_error_lsb8"].get<double>(), 0.0);
  EXPECT_LT(e["alpha_eval"]["added_max_error_lsb8"].get<double>(), 1.0);
  EXPECT_FALSE(e.contains("setup_format"));
  // All together is at least as wrong as the sort alone here.
  EXPECT_GE(j["max_error_lsb8"].get<double>(), e["sort_key_bits"]["max_error_lsb8"].get<double>() - 1e-9);

  // At the defaults there is nothing to add: no stage_errors.
  const Outcome d = runPsplat("hw checkerboard --size 64x48 --accum fp32 --sort-key-bits 64 --stats " + stats);
  ASSERT_EQ(d.exitCode, 0) << d.output;
  std::ifstream in2(stats);
  const nlohmann::json k = nlohmann::json::parse(in2);
  EXPECT_EQ(k["stages"]["sort_key_bits"], 64);
  EXPECT_FALSE(k.contains("stage_errors"));
}

}  // namespace

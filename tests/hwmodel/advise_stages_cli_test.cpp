// psplat hw advise --stages as a user runs it on the small checkerboard: each stage's answer,
// checked by running psplat hw with it, is within the tolerance and one bit fewer is not (or is
// the family's smallest); xray needs no sort, over no early termination, under finds the
// transmittance's format; the answers together are within the tolerance; --json prints the
// same "stages" object the stats file holds.
#include <gtest/gtest.h>

#include <cctype>
#include <fstream>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/common/run_psplat.h"
#include "tests/common/temp_folder.h"

namespace {

using psplat::test::Outcome;
using psplat::test::runPsplat;

class AdviseStages : public psplat::test::TempFolderTest {
 protected:
  const std::string scene = "checkerboard --size 64x64";
  const double tolerance = 1.0;

  nlohmann::json advise(const std::string& composite) {
    const std::string stats = path("advise_" + composite + ".json");
    const Outcome o = runPsplat("hw advise " + scene + " --composite " + composite + " --stages --stats " + stats);
    EXPECT_EQ(o.exitCode, 0) << o.output;
    std::ifstream in(stats);
    return nlohmann::json::parse(in);
  }

  // psplat hw's max_error_lsb8 with `options`.
  double error(const std::string& composite, const std::string& options) {
    const std::string stats = path("hw.json");
    const Outcome o = runPsplat("hw " + scene + " --composite " + composite + " " + options + " --stats " + stats);
    EXPECT_EQ(o.exitCode, 0) << options << "\n" << o.output;
    std::ifstream in(stats);
    return nlohmann::json::parse(in)["max_error_lsb8"].get<double>();
  }

  // The answer `value` of a stage is within the tolerance; `fewer`, one bit fewer, is not.
  void expectTight(const std::string& composite, const std::string& stage, const std::string& option,
                   const std::string& value, const std::string& fewer) {
    EXPECT_LE(error(composite, option + value), tolerance) << stage << " " << value;
    if (!fewer.empty()) {
      EXPECT_GT(error(composite, option + fewer), tolerance) << stage << " " << fewer;
    }
  }
};

// "e8m9" -> "e8m8", "fixed8" -> "fixed7", "unorm7" -> "unorm6"; "" at the family's smallest.
std::string oneBitFewer(const std::string& value) {
  std::size_t digits = value.size();
  while (digits > 0 && std::isdigit(static_cast<unsigned char>(value[digits - 1]))) --digits;
  const int n = std::stoi(value.substr(digits));
  return n <= 1 ? "" : value.substr(0, digits) + std::to_string(n - 1);
}

TEST_F(AdviseStages, OverAnswersAreTightAndNeedNoEarlyTermination) {
  const nlohmann::json doc = advise("over");
  const nlohmann::json& s = doc["stages"];
  ASSERT_TRUE(s["sort_key_bits"]["found"].get<bool>()) << s.dump(1);
  const int key = s["sort_key_bits"]["bits"].get<int>();
  ASSERT_LE(key, 32) << "a linear key suffices on the checkerboard";
  expectTight("over", "sort_key_bits", "--accum fp32 --sort-key-bits ", std::to_string(key),
              key > 1 ? std::to_string(key - 1) : "");

  const std::string setup = s["setup_format"]["value"].get<std::string>();
  ASSERT_NE(setup, "fp32") << s["setup_format"].dump(1);
  const std::string fewerSetup = setup == "bf16" ? "e8m6" : oneBitFewer(setup);
  expectTight("over", "setup_format", "--accum fp32 --setup-format ", setup == "bf16" ? "e8m7" : setup, fewerSetup);

  const std::string table = s["alpha_eval"]["value"].get<std::string>();
  const int entries = std::stoi(table.substr(6));
  ASSERT_LT(entries, 4096) << "a smaller table suffices";
  expectTight("over", "alpha_eval", "--accum fp32 --alpha-eval ", table,
              entries > 2 ? "table:" + std::to_string(entries / 2) : "");

  const std::string accum = s["accum"]["value"].get<std::string>();
  EXPECT_LE(error("over", "--accum " + accum), tolerance);
  if (accum.rfind("unorm", 0) == 0 && accum != "unorm4") {
    EXPECT_GT(error("over", "--accum " + oneBitFewer(accum)), tolerance);
  }

  EXPECT_FALSE(s["et_format"]["needed"].get<bool>());
  EXPECT_NE(s["et_format"]["reason"].get<std::string>().find("back to front (over)"), std::string::npos);
  EXPECT_TRUE(doc["combined"]["within_tolerance"].get<bool>()) << doc["combined"].dump(1);
  EXPECT_LE(doc["combined"]["max_error_lsb8"].get<double>(), tolerance);
}

TEST_F(AdviseStages, UnderFindsTheTransmittanceFormatOfEarlyTermination) {
  const nlohmann::json doc = advise("under");
  const nlohmann::json& et = doc["stages"]["et_format"];
  ASSERT_TRUE(et["needed"].get<bool>()) << et.dump(1);
  ASSERT_TRUE(et["found"].get<bool>()) << et.dump(1);
  EXPECT_GT(et["fragments_killed_et"].get<std::uint64_t>(), 0u);
  const std::string format = et["value"].get<std::string>();
  ASSERT_EQ(format.rfind("unorm", 0), 0u) << format;
  expectTight("under", "et_format", "--accum fp32 --et-threshold 0.0009765625 --et-format ", format, oneBitFewer(format));
  EXPECT_TRUE(doc["combined"]["within_tolerance"].get<bool>()) << doc["combined"].dump(1);
  // A trial that stopped at its first tile past the tolerance failed, and its error (the tiles
  // drawn) is past the tolerance already; a search of one bit at a time stops at least once.
  int stopped = 0;
  for (const auto& [name, stage] : doc["stages"].items())
    for (const nlohmann::json& trial : stage["trials"]) {
      if (!trial["stopped_early"].get<bool>()) continue;
      ++stopped;
      EXPECT_FALSE(trial["within_tolerance"].get<bool>()) << name << " " << trial.dump();
      EXPECT_GT(trial["max_error_lsb8"].get<double>(), tolerance) << name << " " << trial.dump();
      EXPECT_TRUE(trial["rms_error"].is_null()) << name << " " << trial.dump();
    }
  EXPECT_GT(stopped, 0);
  EXPECT_GE(doc["stopped_early"].get<int>(), stopped);  // and the combinations that stopped
}

TEST_F(AdviseStages, XrayNeedsNoSortAndTheHumanLinesAndJsonSayIt) {
  const Outcome o = runPsplat("hw advise " + scene + " --composite xray --stages");
  ASSERT_EQ(o.exitCode, 0) << o.output;
  EXPECT_NE(o.output.find("sort_key_bits  not needed: additive compositing (xray) sums in any order: no sort"),
            std::string::npos) << o.output;
  EXPECT_NE(o.output.find("et_format      not needed: additive compositing (xray) has no transmittance"),
            std::string::npos) << o.output;
  for (const char* stage : {"setup_format", "alpha_eval", "accum", "together"})
    EXPECT_NE(o.output.find(std::string("\n") + stage), std::string::npos) << stage << "\n" << o.output;
  const Outcome j = runPsplat("hw advise " + scene + " --composite xray --stages --json");
  ASSERT_EQ(j.exitCode, 0) << j.output;
  const nlohmann::json doc = nlohmann::json::parse(j.output);
  EXPECT_FALSE(doc["stages"]["sort_key_bits"]["needed"].get<bool>());
  EXPECT_EQ(doc["stages"].size(), 5u);
}

TEST_F(AdviseStages, RefusesWhatItCannotSearch) {
  const std::pair<std::string, std::string> cases[] = {
      {"hw " + scene + " --accum fp32 --stages", "--stages applies to psplat hw advise"},
      {"hw advise " + scene + " --json", "--json prints advise --stages' answer; give --stages"},
      {"hw advise " + scene + " --stages --sort-key-bits 8", "advise --stages searches every stage from its default"},
      {"hw advise " + scene + " --stages --accum unorm8", "advise --stages searches the accumulator itself"},
  };
  for (const auto& [args, message] : cases) {
    const Outcome o = runPsplat(args);
    EXPECT_EQ(o.exitCode, 2) << args << "\n" << o.output;
    EXPECT_NE(o.output.find(message), std::string::npos) << args << "\n" << o.output;
  }
}

}  // namespace

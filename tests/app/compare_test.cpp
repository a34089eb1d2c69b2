// psplat compare as a CI uses it: a golden image gated within a stated tolerance, a different
// image refused with the pixels and box beyond it, and images that cannot be compared refused
// with a sentence and exit 2.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/common/run_psplat.h"
#include "tests/common/test_files.h"

namespace psplat::test {
namespace {

const std::string kGolden = std::string(PSPLAT_SOURCE_DIR) + "/tests/app/data/checkerboard_96.png";

// The golden image's own command (tests/app/data/README.md), into `out`.
Outcome renderCheckerboard(const std::string& out, const std::string& extra = "") {
  return runPsplat("render checkerboard --size 96x96 " + extra + " -o " + out);
}

// The part of `output` from its first '{': --json's document.
nlohmann::json jsonOf(const std::string& output) { return nlohmann::json::parse(output.substr(output.find('{'))); }

TEST(CompareCommand, TheCheckerboardMatchesItsGoldenImage) {
  const std::string image = tempPath("checkerboard.png");
  ASSERT_EQ(renderCheckerboard(image).exitCode, 0);
  // Tolerance 1/255, one step of the 8-bit PNG: lavapipe draws the same bits at every thread
  // count and vector width (docs/lavapipe.md), so the measured difference is 0; the step leaves
  // room for a driver that rounds one float32 operation differently.
  const Outcome out = runPsplat("compare " + image + " " + kGolden + " --tolerance 0.0039216 --json");
  ASSERT_EQ(out.exitCode, 0) << out.output;
  const nlohmann::json j = jsonOf(out.output);
  EXPECT_TRUE(j["within_tolerance"].get<bool>());
  EXPECT_EQ(j["pixels_beyond"].get<int>(), 0);
  EXPECT_EQ(j["width"].get<int>(), 96);
  ASSERT_EQ(j["channels"].size(), 3u);
  EXPECT_EQ(j["channels"][0]["name"], "R");
  EXPECT_LE(j["all"]["max"].is_null() ? 0.0 : j["all"]["max"].get<double>(), 0.0039216);
}

TEST(CompareCommand, AnotherImageIsBeyondTheToleranceWithItsPixelsAndBox) {
  const std::string image = tempPath("aliased.png"), diff = tempPath("diff.png");
  ASSERT_EQ(renderCheckerboard(image, "--aa none").exitCode, 0);
  const Outcome out = runPsplat("compare " + image + " " + kGolden + " --tolerance 0.02 --diff " + diff + " --json");
  ASSERT_EQ(out.exitCode, 1) << out.output;
  const nlohmann::json j = jsonOf(out.output);
  EXPECT_FALSE(j["within_tolerance"].get<bool>());
  const int beyond = j["pixels_beyond"].get<int>();
  EXPECT_GT(beyond, 0);
  EXPECT_LT(beyond, 96 * 96);
  const auto box = j["beyond_box"];
  ASSERT_EQ(box.size(), 4u);
  EXPECT_GE(box[0].get<int>(), 0);
  EXPECT_LE(box[2].get<int>(), 96);
  EXPECT_LT(box[1].get<int>(), box[3].get<int>());
  // The box holds all of them, so it is at least as large as their count.
  EXPECT_GE((box[2].get<int>() - box[0].get<int>()) * (box[3].get<int>() - box[1].get<int>()), beyond);
  EXPECT_GT(j["all"]["max"].get<double>(), 0.02);
  EXPECT_GT(j["channels"][0]["psnr_db"].get<double>(), 0.0);
  // The difference picture is an image of the same size that compares as an image.
  ASSERT_TRUE(std::filesystem::exists(diff));
  const Outcome self = runPsplat("compare " + diff + " " + diff);
  EXPECT_EQ(self.exitCode, 0) << self.output;
  EXPECT_NE(self.output.find("96x96"), std::string::npos) << self.output;
  // The table names each channel and the pixels beyond.
  const Outcome text = runPsplat("compare " + image + " " + kGolden + " --tolerance 0.02");
  EXPECT_EQ(text.exitCode, 1);
  EXPECT_NE(text.output.find("beyond tolerance 0.02: " + std::to_string(beyond) + " of 9216 pixels"), std::string::npos)
      << text.output;
}

TEST(CompareCommand, ImagesThatCannotBeComparedAreRefusedWithASentence) {
  const std::string small = tempPath("small.png"), exr = tempPath("image.exr");
  ASSERT_EQ(runPsplat("render checkerboard --size 64x64 -o " + small).exitCode, 0);
  ASSERT_EQ(renderCheckerboard(exr, "--format rgba32f").exitCode, 0);
  Outcome out = runPsplat("compare " + small + " " + kGolden);
  EXPECT_EQ(out.exitCode, 2);
  EXPECT_NE(out.output.find("is 64x64 but " + kGolden + " is 96x96; only images of the same size can be compared"),
            std::string::npos)
      << out.output;
  out = runPsplat("compare " + exr + " " + kGolden);
  EXPECT_EQ(out.exitCode, 2);
  EXPECT_NE(out.output.find("has the channels R G B A but " + kGolden + " has R G B;"), std::string::npos) << out.output;
  out = runPsplat("compare " + tempPath("missing.png") + " " + kGolden);
  EXPECT_EQ(out.exitCode, 2);
  EXPECT_NE(out.output.find("missing.png: cannot be read"), std::string::npos) << out.output;
  const std::string notPng = writeFile("text.png", "not a PNG");
  out = runPsplat("compare " + notPng + " " + kGolden);
  EXPECT_EQ(out.exitCode, 2);
  EXPECT_NE(out.output.find("text.png: not a readable PNG"), std::string::npos) << out.output;
  out = runPsplat("compare " + kGolden + " " + kGolden + " --tolerance -1");
  EXPECT_EQ(out.exitCode, 2);
  EXPECT_NE(out.output.find("--tolerance takes a number of at least 0, not \"-1\""), std::string::npos) << out.output;
  out = runPsplat("compare " + kGolden);
  EXPECT_EQ(out.exitCode, 2);
  EXPECT_NE(out.output.find("compare needs two images"), std::string::npos) << out.output;
}

TEST(CompareCommand, AnExrComparesPremultipliedOrStraight) {
  const std::string a = tempPath("a.exr");
  ASSERT_EQ(renderCheckerboard(a, "--format rgba32f").exitCode, 0);
  // Identical files: every channel exact, PSNR infinite (null in JSON).
  Outcome out = runPsplat("compare " + a + " " + a + " --json");
  ASSERT_EQ(out.exitCode, 0) << out.output;
  nlohmann::json j = jsonOf(out.output);
  EXPECT_EQ(j["values"], "as stored");
  ASSERT_EQ(j["channels"].size(), 4u);
  EXPECT_EQ(j["channels"][3]["name"], "A");
  EXPECT_TRUE(j["channels"][3]["psnr_db"].is_null());
  EXPECT_EQ(j["all"]["max"].get<double>(), 0.0);
  out = runPsplat("compare " + a + " " + a + " --unpremultiply --json");
  ASSERT_EQ(out.exitCode, 0) << out.output;
  EXPECT_EQ(jsonOf(out.output)["values"], "unpremultiplied");
}

}  // namespace
}  // namespace psplat::test

// psplat render --camera-path: one image per camera, each the image a single render with that
// camera gives, progress and time left on stderr, --resume continuing a sequence, and bad
// output patterns refused with one sentence before anything is written. Runs the program with
// the validation layer on (a validation message fails it). With --layers, every frame's EXR
// carries the layers a single render with its camera writes, on both backends.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "app/image_read.h"
#include "tests/common/png_image.h"
#include "tests/common/run_psplat.h"
#include "tests/common/temp_folder.h"

using namespace psplat::test;
namespace fs = std::filesystem;

namespace {

const char* const kCameras[3] = {R"({"eye": [0, 0, -10], "target": [0, 0, 0]})",
                                 R"({"eye": [0.6, 0.2, -9], "target": [0.6, 0.2, 0], "fov_y_deg": 50})",
                                 R"({"eye": [-2, 1, -8], "target": [0, 0, 0], "up": [0, 1, 0]})"};

std::string cameraPath() {
  return writeFile("path.json", std::string(R"({"cameras": [)") + kCameras[0] + ", " + kCameras[1] + ", " +
                                    kCameras[2] + "]}");
}

std::string quoted(const std::string& s) { return "'" + s + "'"; }

}  // namespace

TEST(FrameSequence, EachFrameIsTheSingleRenderOfItsCameraWithProgress) {
  const fs::path frames = testFolder() / "frames";
  fs::create_directories(frames);
  const Outcome out = runPsplat("render checkerboard --size 48x40 --camera-path " + cameraPath() + " -o " +
                                quoted((frames / "f%03d.png").string()));
  ASSERT_EQ(out.exitCode, 0) << out.output;
  EXPECT_NE(out.output.find("frame 2 of 3 written"), std::string::npos) << out.output;
  EXPECT_NE(out.output.find("left"), std::string::npos) << out.output;
  EXPECT_NE(out.output.find("3 frames written, 0 already there"), std::string::npos) << out.output;
  for (int f = 0; f < 3; ++f) {
    SCOPED_TRACE("frame " + std::to_string(f));
    const std::string scene = writeFile("camera" + std::to_string(f) + ".json",
                                        std::string(R"({"generator": {"type": "checkerboard"}, "camera": )") +
                                            kCameras[f] + "}");
    const std::string single = tempPath("single" + std::to_string(f) + ".png");
    const Outcome one = runPsplat("render " + scene + " --size 48x40 -o " + single);
    ASSERT_EQ(one.exitCode, 0) << one.output;
    const std::string frame = (frames / ("f00" + std::to_string(f) + ".png")).string();
    ASSERT_TRUE(fs::exists(frame));
    EXPECT_EQ(largestDifference(readPng(frame), readPng(single)), 0);
  }
  // The cameras differ, and so do their frames.
  EXPECT_GT(largestDifference(readPng((frames / "f000.png").string()), readPng((frames / "f002.png").string())), 16);
}

TEST(FrameSequence, LayersAreWrittenInEveryFrameAsASingleRenderWritesThem) {
  for (const std::string backend : {"raster", "compute"}) {
    SCOPED_TRACE(backend);
    const fs::path frames = testFolder() / ("layers_" + backend);
    fs::create_directories(frames);
    const std::string args = " --size 40x32 --format rgba32f --backend " + backend + " --layers depth,id";
    const Outcome out = runPsplat("render checkerboard" + args + " --camera-path " + cameraPath() + " -o " +
                                  quoted((frames / "%04d.exr").string()));
    ASSERT_EQ(out.exitCode, 0) << out.output;
    for (int f = 0; f < 3; ++f) {
      SCOPED_TRACE("frame " + std::to_string(f));
      const std::string scene = writeFile("layers_camera" + std::to_string(f) + ".json",
                                          std::string(R"({"generator": {"type": "checkerboard"}, "camera": )") +
                                              kCameras[f] + "}");
      const std::string single = tempPath("layers_single_" + backend + std::to_string(f) + ".exr");
      const Outcome one = runPsplat("render " + scene + args + " -o " + single);
      ASSERT_EQ(one.exitCode, 0) << one.output;
      const psplat::ImageFile frame = psplat::readExr((frames / ("000" + std::to_string(f) + ".exr")).string());
      const psplat::ImageFile expected = psplat::readExr(single);
      EXPECT_EQ(frame.channels, (std::vector<std::string>{"R", "G", "B", "A", "Z", "id"}));
      EXPECT_EQ(frame.values, expected.values);
      // The checkerboard fills the lower part of the view: some pixels have a depth, some none.
      const std::size_t z = 4, stride = frame.channels.size();
      std::size_t deep = 0;
      for (std::size_t p = 0; p < frame.values.size() / stride; ++p) deep += frame.values[p * stride + z] > 0.0f;
      EXPECT_GT(deep, 0u);
    }
  }
}

TEST(FrameSequence, ResumeRendersOnlyTheMissingFrames) {
  const fs::path frames = testFolder();
  const std::string pattern = quoted((frames / "%d.png").string()), path = cameraPath();
  ASSERT_EQ(runPsplat("render checkerboard --size 32x32 --camera-path " + path + " -o " + pattern).exitCode, 0);
  const auto kept = fs::last_write_time(frames / "0.png");
  const PngImage before = readPng((frames / "1.png").string());
  fs::remove(frames / "1.png");
  const Outcome out = runPsplat("render checkerboard --size 32x32 --camera-path " + path + " --resume -o " + pattern);
  ASSERT_EQ(out.exitCode, 0) << out.output;
  EXPECT_NE(out.output.find("1 frames written, 2 already there"), std::string::npos) << out.output;
  EXPECT_NE(out.output.find("frame 1 of 3 already written"), std::string::npos) << out.output;
  EXPECT_EQ(fs::last_write_time(frames / "0.png"), kept);
  EXPECT_EQ(largestDifference(readPng((frames / "1.png").string()), before), 0);
}

TEST(FrameSequence, BadPatternsAreRefusedInOneSentenceBeforeAnythingIsWritten) {
  const std::string path = cameraPath();
  const fs::path dir = testFolder() / "out";
  fs::create_directories(dir);
  const std::pair<std::string, std::string> cases[] = {
      {"frames.png", "give a pattern with a frame number, such as frames/%04d.exr"},
      {"%d_%04d.png", "holds 2 frame numbers"},
      {"%s.png", "\"%s\" is no frame number"},
      {"%04d.jpg", "unsupported image type \".jpg\""},
      {"missing/%04d.png", "the directory"}};
  for (const auto& [name, message] : cases) {
    SCOPED_TRACE(name);
    const Outcome out = runPsplat("render checkerboard --size 16x16 --camera-path " + path + " -o " +
                                  quoted((dir / name).string()));
    EXPECT_EQ(out.exitCode, 1) << out.output;
    EXPECT_NE(out.output.find(message), std::string::npos) << out.output;
    EXPECT_EQ(std::count(out.output.begin(), out.output.end(), '\n'), 1) << out.output;
  }
  EXPECT_TRUE(fs::is_empty(dir));
  const Outcome resume = runPsplat("render checkerboard --resume -o " + quoted((dir / "x.png").string()));
  EXPECT_EQ(resume.exitCode, 2) << resume.output;
  EXPECT_NE(resume.output.find("--resume continues a sequence; it needs --camera-path"), std::string::npos);
  const Outcome badPath = runPsplat("render checkerboard --camera-path " + writeFile("bad.json", "{\"cameras\": []}") +
                                    " -o " + quoted((dir / "%d.png").string()));
  EXPECT_EQ(badPath.exitCode, 1) << badPath.output;
  EXPECT_NE(badPath.output.find("field cameras is empty"), std::string::npos) << badPath.output;
  EXPECT_TRUE(fs::is_empty(dir));
}

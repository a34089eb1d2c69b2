// psplat view as a user meets it, under a virtual X display (xvfb-run) with the validation
// layer on: scripted screenshots equal psplat render's images at the same cameras and modes,
// every mode key changes the image, consecutive frames in flight stay render's images across
// backend and format switches, a recorded camera path replays the same frames (and psplat
// flythrough reads it), and without a display, or with a bad scene, it says so.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>

#include "tests/common/png_image.h"
#include "tests/common/run_psplat.h"
#include "tests/common/temp_folder.h"

namespace {
namespace fs = std::filesystem;
using psplat::test::Outcome;

using psplat::test::runCommand;

const std::string kPsplat = std::string(PSPLAT_BINARY_DIR) + "/psplat";

bool haveXvfb() { return std::system("command -v xvfb-run >/dev/null 2>&1") == 0; }

// psplat view under its own virtual display. xvfb-run -a takes the first free display number
// from -n on; starting each test process elsewhere keeps parallel tests from racing for one.
// Its own X authority file (-f) too: without one, xvfb-run makes and removes a temporary
// folder, and a failed removal there (seen once under parallel tests) exits 5 whatever psplat did.
Outcome view(const std::string& args) {
  const std::string from = std::to_string(100 + ::getpid() % 800);
  const std::string auth = psplat::test::tempPath("view.xauth");
  Outcome out =
      runCommand("PSPLAT_VALIDATION=1 xvfb-run -a -n " + from + " -f " + auth + " " + kPsplat + " view " + args);
  std::error_code ignored;
  std::filesystem::remove(auth, ignored);
  return out;
}
// psplat view with no display at all.
Outcome viewWithoutDisplay(const std::string& args) {
  return runCommand("env -u DISPLAY -u WAYLAND_DISPLAY PSPLAT_VALIDATION=1 " + kPsplat + " view " + args);
}

#define REQUIRE_XVFB()                                                                      \
  if (!haveXvfb()) GTEST_SKIP() << "xvfb-run is not installed (Debian: xvfb and xauth), so " \
                                   "the viewer cannot open a window here"

using psplat::test::largestDifference;
using psplat::test::PngImage;
using psplat::test::readPng;

// What the viewer prints for each screenshot: the file, and the render arguments that draw it.
struct Shot {
  std::string path, renderArgs;  // renderArgs: everything after "psplat render " up to " -o "
};
std::vector<Shot> shotsIn(const std::string& output) {
  std::vector<Shot> shots;
  std::istringstream in(output);
  for (std::string line; std::getline(in, line);) {
    const std::string wrote = "psplat view: wrote ", as = ", the image of: psplat render ";
    const auto a = line.find(wrote), b = line.find(as), o = line.rfind(" -o ");
    if (a != 0 || b == std::string::npos || o == std::string::npos || o < b) continue;
    const std::string path = line.substr(wrote.size(), line.find(" (frame") - wrote.size());
    shots.push_back({path, line.substr(b + as.size(), o - b - as.size())});
  }
  return shots;
}

// A small checkerboard (the paper's Fig. 7 sheet, 160 x 120 samples, translucent so that
// compositing and target formats show) seen from low, the line at k inside the image.
const char* kScene = R"({
  "generator": {"type": "checkerboard", "columns": 160, "rows": 120, "square": 10, "alpha": 0.7},
  "image": {"width": 96, "height": 72}, "spacing": 1.0, "kernel": {"type": "gaussian", "radius": 2.0},
  "camera": {"eye": [80, 30, -20], "target": [80, 0, 100], "up": [0, 1, 0], "fov_y_deg": 60}})";

class ViewerTest : public psplat::test::TempFolderTest {
 protected:
  void SetUp() override { scene_ = write("sheet.json", kScene); }
  std::string scene_;
};

TEST_F(ViewerTest, FirstFrameIsRendersImageWithTheSameDefaults) {
  REQUIRE_XVFB();
  const std::string script = write("s.txt", "frames 1\nscreenshot " + path("first.png") + "\n");
  const Outcome v = view(scene_ + " --script " + script);
  ASSERT_EQ(v.exitCode, 0) << v.output;
  const Outcome r = psplat::test::runPsplat("render " + scene_ + " -o " + path("render.png"));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const PngImage shot = readPng(path("first.png")), image = readPng(path("render.png"));
  EXPECT_EQ(shot.width, 96);  // the window and the image are the scene's size
  EXPECT_EQ(shot.height, 72);
  EXPECT_LE(largestDifference(shot, image), 1);
}

std::string bytesOf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST_F(ViewerTest, FloatScreenshotsAreRendersExrByteForByte) {
  REQUIRE_XVFB();
  const std::string script = write("s.txt", "frames 1\nscreenshot " + path("first.exr") + "\n");
  const Outcome v = view(scene_ + " --format rgba16f --composite xray --script " + script);
  ASSERT_EQ(v.exitCode, 0) << v.output;
  const Outcome r =
      psplat::test::runPsplat("render " + scene_ + " --format rgba16f --composite xray -o " + path("render.exr"));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const std::string shot = bytesOf(path("first.exr"));
  EXPECT_GT(shot.size(), 96u * 72u * 2u);  // half floats, RGBA
  EXPECT_TRUE(shot == bytesOf(path("render.exr")));
}

TEST_F(ViewerTest, EveryScreenshotIsRendersImageAndEveryModeKeyChangesIt) {
  REQUIRE_XVFB();
  // Screenshot 0: the scene's camera; 1: moved and turned; 2-7: after each mode key (aa,
  // kernel, footprint, composite, format, k line); 8: after the window is resized.
  std::string script = "frames 1\nscreenshot " + path("s0.png") + "\nhold w 12\nhold d 3\nlook 6 -3\nframes 1\n" +
                       "screenshot " + path("s1.png") + "\n";
  const std::vector<std::string> keys = {"1", "2", "3", "4", "5", "k"};
  for (std::size_t i = 0; i < keys.size(); ++i)
    script += "key " + keys[i] + "\nframes 1\nscreenshot " + path("s" + std::to_string(i + 2) + ".png") + "\n";
  script += "size 64x48\nframes 2\nscreenshot " + path("s8.png") + "\n";
  const Outcome v = view(scene_ + " --script " + write("s.txt", script));
  ASSERT_EQ(v.exitCode, 0) << v.output;
  const std::vector<Shot> shots = shotsIn(v.output);
  ASSERT_EQ(shots.size(), 9u) << v.output;
  std::vector<PngImage> images;
  for (std::size_t i = 0; i < shots.size(); ++i) {
    EXPECT_EQ(shots[i].path, path("s" + std::to_string(i) + ".png"));
    const std::string reference = path("r" + std::to_string(i) + ".png");
    const Outcome r = psplat::test::runPsplat("render " + shots[i].renderArgs + " -o " + reference);
    ASSERT_EQ(r.exitCode, 0) << shots[i].renderArgs << "\n" << r.output;
    images.push_back(readPng(shots[i].path));
    EXPECT_LE(largestDifference(images.back(), readPng(reference)), 1) << "screenshot " << i << ": " << shots[i].renderArgs;
  }
  EXPECT_NE(shots[1].renderArgs.find("--eye"), std::string::npos);
  for (std::size_t i = 1; i < 8; ++i)
    EXPECT_GT(largestDifference(images[i], images[i - 1]), 0)
        << (i == 1 ? "moving the camera" : "key " + keys[i - 2]) << " did not change the image";
  EXPECT_EQ(images[8].width, 64);
  EXPECT_EQ(images[8].height, 48);
  for (const char* mode : {"--aa ewa", "--kernel cubic", "--footprint ray", "--composite xray", "--format rgba16",
                           "--show-k"})
    EXPECT_NE(shots[7].renderArgs.find(mode), std::string::npos) << mode << " in " << shots[7].renderArgs;
}

// Premultiplied RGBA floats of an EXR screenshot or render.
std::vector<float> readExr(const std::string& path) {
  Imf::InputFile file(path.c_str());
  const auto window = file.header().dataWindow();
  const int width = window.max.x - window.min.x + 1, height = window.max.y - window.min.y + 1;
  std::vector<float> rgba(std::size_t(width) * height * 4);
  Imf::FrameBuffer fb;
  const char* names[4] = {"R", "G", "B", "A"};
  for (int c = 0; c < 4; ++c)
    fb.insert(names[c], Imf::Slice(Imf::FLOAT, (char*)(rgba.data() + c), 4 * sizeof(float), width * 4 * sizeof(float)));
  file.setFrameBuffer(fb);
  file.readPixels(window.min.y, window.max.y);
  return rgba;
}

double largestDifference(const std::vector<float>& a, const std::vector<float>& b) {
  if (a.size() != b.size()) return 1e9;
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, double(std::fabs(a[i] - b[i])));
  return worst;
}

// The backend key: each backend's screenshot is the image of the render command printed with it
// (which names the backend), and switching backend changes nothing beyond the two backends'
// documented agreement. That is checked in rgba32f, where both accumulate in float32: 1e-4 for
// over and xray, plus the early-termination bound 2^-10 (PSPLAT_UNDER_TERMINATION) for under,
// where only the compute backend stops. In rgba8 the raster backend rounds to 8 bits at every
// blend and the compute backend once, so there the images differ by the raster backend's
// rounding (docs/rendering.md, "Precision"), and each is only compared with its own render.
TEST_F(ViewerTest, TheBackendKeyDrawsRendersComputeImageAndChangesNothingBeyondTheTolerance) {
  REQUIRE_XVFB();
  std::string script = "frames 1\nscreenshot " + path("raster.png") + "\nkey 6\nframes 1\nscreenshot " +
                       path("compute.png") + "\nkey 6\nkey 5\nkey 5\nkey 5\n";  // rgba8 -> rgba32f
  for (int composite = 0; composite < 3; ++composite) {  // over, xray, under
    const std::string n = std::to_string(composite);
    if (composite > 0) script += "key 4\n";
    script += "frames 1\nscreenshot " + path("raster" + n + ".exr") + "\nkey 6\nframes 1\nscreenshot " +
              path("compute" + n + ".exr") + "\nkey 6\n";
  }
  const Outcome v = view(scene_ + " --script " + write("s.txt", script));
  ASSERT_EQ(v.exitCode, 0) << v.output;
  const std::vector<Shot> shots = shotsIn(v.output);
  ASSERT_EQ(shots.size(), 8u) << v.output;
  const char* composites[3] = {"--composite over", "--composite xray", "--composite under"};
  for (std::size_t i = 0; i < shots.size(); ++i) {
    const bool compute = i % 2 == 1, exr = i >= 2;
    EXPECT_NE(shots[i].renderArgs.find(compute ? "--backend compute" : "--backend raster"), std::string::npos)
        << shots[i].renderArgs;
    const std::string reference = path("r" + std::to_string(i) + (exr ? ".exr" : ".png"));
    const Outcome r = psplat::test::runPsplat("render " + shots[i].renderArgs + " -o " + reference);
    ASSERT_EQ(r.exitCode, 0) << shots[i].renderArgs << "\n" << r.output;
    if (!exr) {
      EXPECT_LE(largestDifference(readPng(shots[i].path), readPng(reference)), 1) << shots[i].renderArgs;
      continue;
    }
    EXPECT_NE(shots[i].renderArgs.find(composites[(i - 2) / 2]), std::string::npos) << shots[i].renderArgs;
    EXPECT_NE(shots[i].renderArgs.find("--format rgba32f"), std::string::npos) << shots[i].renderArgs;
    EXPECT_EQ(largestDifference(readExr(shots[i].path), readExr(reference)), 0.0) << shots[i].renderArgs;
  }
  for (int composite = 0; composite < 3; ++composite) {
    const std::vector<float> raster = readExr(shots[2 + 2 * composite].path),
                             compute = readExr(shots[3 + 2 * composite].path);
    EXPECT_GT(*std::max_element(raster.begin(), raster.end()), 0.1f) << "the sheet must be visible";
    const double tolerance = 1e-4 + (composite == 2 ? 0.0009765625 : 0.0);
    EXPECT_LE(largestDifference(raster, compute), tolerance) << composites[composite];
  }
}

// One renderer serves both frames in flight, and is made again when the backend or the format
// changes: a camera that moves every frame, screenshots of consecutive frames (so of both slots),
// and the backend and format switched mid-flight, each screenshot still render's image of its
// camera and modes (within one step in rgba8; the same EXR bytes in rgba16f). The run is also
// laid out so that misused frames in flight show as validation errors (exit code 3): backing
// away (s) draws more splats each frame, so a slot's draw order grows while the other slot's
// frame may still read its own (a slot begun before its fence); and each switch follows a frame
// no screenshot waited for, so the old renderer is still in flight when it is replaced.
TEST_F(ViewerTest, ConsecutiveFramesInFlightAreRendersImagesAcrossBackendAndFormatSwitches) {
  REQUIRE_XVFB();
  struct Step {
    std::string keys, look, move, name;  // keys pressed, a mouse look, the held movement key, the screenshot
  };
  const std::vector<Step> steps = {{"", "", "s 3", "a0.png"},     {"", "-8 4", "w 1", "a1.png"},
                                   {"6", "", "s 2", "a2.png"},    {"", "8 -6", "d 1", "a3.png"},
                                   {"55", "", "s 2", "a4.exr"},   {"", "-4 -3", "w 1", "a5.exr"},
                                   {"6", "", "s 2", "a6.exr"},    {"", "4 4", "a 1", "a7.exr"}};
  std::string script;
  for (const Step& step : steps) {
    if (!step.keys.empty()) script += "hold w 1\n";
    for (char key : step.keys) script += std::string("key ") + key + "\n";
    if (!step.look.empty()) script += "look " + step.look + "\n";
    script += "hold " + step.move + "\nscreenshot " + path(step.name) + "\n";
  }
  const Outcome v = view(scene_ + " --script " + write("s.txt", script));
  ASSERT_EQ(v.exitCode, 0) << v.output;
  const std::vector<Shot> shots = shotsIn(v.output);
  ASSERT_EQ(shots.size(), steps.size()) << v.output;
  for (std::size_t i = 0; i < shots.size(); ++i) {
    const bool compute = i >= 2 && i < 6, exr = i >= 4;
    EXPECT_EQ(shots[i].path, path(steps[i].name));
    EXPECT_NE(shots[i].renderArgs.find(compute ? "--backend compute" : "--backend raster"), std::string::npos)
        << shots[i].renderArgs;
    EXPECT_NE(shots[i].renderArgs.find(exr ? "--format rgba16f" : "--format rgba8"), std::string::npos)
        << shots[i].renderArgs;
    if (i > 0) EXPECT_NE(shots[i].renderArgs, shots[i - 1].renderArgs) << "the camera moved every frame";
    const std::string reference = path("r" + std::to_string(i) + (exr ? ".exr" : ".png"));
    const Outcome r = psplat::test::runPsplat("render " + shots[i].renderArgs + " -o " + reference);
    ASSERT_EQ(r.exitCode, 0) << shots[i].renderArgs << "\n" << r.output;
    if (exr) {
      const std::vector<float> rgba = readExr(shots[i].path);
      EXPECT_GT(*std::max_element(rgba.begin(), rgba.end()), 0.1f) << "the sheet must be visible";
      EXPECT_TRUE(bytesOf(shots[i].path) == bytesOf(reference)) << "screenshot " << i << ": " << shots[i].renderArgs;
    } else {
      const PngImage image = readPng(shots[i].path);
      EXPECT_GT(*std::max_element(image.pixels.begin(), image.pixels.end()), 20) << "the sheet must be visible";
      EXPECT_LE(largestDifference(image, readPng(reference)), 1) << "screenshot " << i << ": " << shots[i].renderArgs;
    }
  }
}

TEST_F(ViewerTest, RecordedCameraPathReplaysTheSameFrames) {
  REQUIRE_XVFB();
  // 13 frames: 2 still, 5 moving right, then turned, 6 moving forward.
  const std::string flown = write("fly.txt", "frames 2\nhold d 5\nlook -8 4\nhold w 6\nscreenshot " +
                                                 path("flown.png") + "\n");
  const Outcome a = view(scene_ + " --script " + flown + " --record " + path("path.json"));
  ASSERT_EQ(a.exitCode, 0) << a.output;
  EXPECT_NE(a.output.find("wrote the camera path of 13 frames"), std::string::npos) << a.output;
  const std::string replay = write("replay.txt", "frames 13\nscreenshot " + path("replayed.png") + "\n");
  const Outcome b = view(scene_ + " --script " + replay + " --camera-path " + path("path.json"));
  ASSERT_EQ(b.exitCode, 0) << b.output;
  const PngImage flownImage = readPng(path("flown.png"));
  EXPECT_EQ(largestDifference(flownImage, readPng(path("replayed.png"))), 0);

  // psplat flythrough reads the same file: its last strip column is the last frame's column.
  const Outcome f = psplat::test::runPsplat("flythrough " + scene_ + " --camera-path " + path("path.json") +
                                            " --column 40 --rows 0:72 --scale 1 -o " + path("strip.png"));
  ASSERT_EQ(f.exitCode, 0) << f.output;
  const PngImage strip = readPng(path("strip.png"));
  ASSERT_EQ(strip.width, 13);
  ASSERT_EQ(strip.height, 72);
  int worst = 0;
  for (int y = 0; y < 72; ++y)
    for (int c = 0; c < 3; ++c)
      worst = std::max(worst, std::abs(int(strip.pixels[(y * 13 + 12) * 3 + c]) -
                                       int(flownImage.pixels[(y * 96 + 40) * 3 + c])));
  EXPECT_LE(worst, 1);
}

TEST_F(ViewerTest, WithoutADisplayItSaysSoInOneSentence) {
  const Outcome v = viewWithoutDisplay(scene_ + " --record " + path("path.json"));
  EXPECT_EQ(v.exitCode, 1) << v.output;
  EXPECT_EQ(v.output.rfind("psplat view: there is no display to open a window on (", 0), 0u) << v.output;
  EXPECT_EQ(std::count(v.output.begin(), v.output.end(), '\n'), 1) << v.output;
  EXPECT_FALSE(fs::exists(path("path.json")));  // a failed run leaves no file
}

TEST_F(ViewerTest, RefusesWhatRenderRefusesWithTheSameMessages) {
  // Scenes are read before any window opens: these need no display.
  const std::string bad = write("bad.json", "{\"camera\": {\"eye\": [0, 0, 0], \"target\": [0, 0, 0]}, \"splats\": []}");
  const std::string broken = write("broken.json", "{\"image\": {\"width\": 32,");
  for (const std::string& args : {path("missing.json"), bad, broken, scene_ + " --size 0x5", scene_ + " --fov 200",
                                  scene_ + " --aa fancy", scene_ + " --backend gpu", std::string("")}) {
    const Outcome v = viewWithoutDisplay(args);
    const Outcome r = psplat::test::runPsplat("render " + args + " -o " + path("never.png"));
    EXPECT_NE(v.exitCode, 0) << args;
    EXPECT_EQ(v.exitCode, r.exitCode) << args << "\n" << v.output << r.output;
    auto sentence = [](std::string text, const std::string& command) {
      const std::string prefix = "psplat " + command + ": ";
      if (text.rfind(prefix, 0) == 0) text = text.substr(prefix.size());
      const auto help = text.find(" (see psplat " + command + " --help)");
      if (help != std::string::npos) text = text.substr(0, help);
      return text;
    };
    EXPECT_EQ(sentence(v.output, "view"), sentence(r.output, "render")) << args;
    EXPECT_FALSE(fs::exists(path("never.png")));
  }
}

TEST_F(ViewerTest, ScriptMistakesNameTheLine) {
  const Outcome parse = viewWithoutDisplay(scene_ + " --script " + write("s.txt", "frames 1\njump\n"));
  EXPECT_EQ(parse.exitCode, 1);
  EXPECT_NE(parse.output.find("s.txt line 2: unknown command \"jump\""), std::string::npos) << parse.output;
  REQUIRE_XVFB();
  const Outcome early = view(scene_ + " --script " + write("e.txt", "screenshot " + path("x.png") + "\n"));
  EXPECT_EQ(early.exitCode, 1);
  EXPECT_NE(early.output.find("e.txt line 1: no frame has been drawn yet"), std::string::npos) << early.output;
  const Outcome undrawn = view(scene_ + " --script " + write("u.txt", "frames 1\nkey 1\nscreenshot " + path("x.png") + "\n"));
  EXPECT_EQ(undrawn.exitCode, 1);
  EXPECT_NE(undrawn.output.find("u.txt line 3: what changed since the last frame is not drawn yet"), std::string::npos)
      << undrawn.output;
  EXPECT_FALSE(fs::exists(path("x.png")));
}

}  // namespace

// The viewer's parts that need no window: the script a test drives it with, the camera-path
// file it records and plays (and psplat flythrough reads), the mode keys and the fly camera.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>

#include "app/viewer/camera_path.h"
#include "app/viewer/fly_camera.h"
#include "app/viewer/script.h"
#include "app/viewer/view_modes.h"
#include "tests/common/error_of.h"
#include "tests/common/temp_folder.h"

namespace psplat {
namespace {

using test::errorOf;

TEST(ViewerScript, ReadsEveryCommand) {
  const auto steps = parseScript(
      "# a comment\nframes 3\nkey 1   # AA\nhold w 10\nlook 4 -2.5\nwheel -2\nsize 96x72\nscreenshot a.png\nkey escape\n",
      "s.txt");
  ASSERT_EQ(steps.size(), 8u);
  EXPECT_EQ(steps[0].kind, ScriptStep::Kind::Frames);
  EXPECT_EQ(steps[0].count, 3);
  EXPECT_EQ(steps[0].line, 2);
  EXPECT_EQ(steps[1].key, '1');
  EXPECT_EQ(steps[2].kind, ScriptStep::Kind::Hold);
  EXPECT_EQ(steps[2].key, 'w');
  EXPECT_EQ(steps[2].count, 10);
  EXPECT_EQ(steps[3].dx, 4.0);
  EXPECT_EQ(steps[3].dy, -2.5);
  EXPECT_EQ(steps[4].count, -2);
  EXPECT_EQ(steps[5].size.width, 96u);
  EXPECT_EQ(steps[5].size.height, 72u);
  EXPECT_EQ(steps[6].path, "a.png");
  EXPECT_EQ(steps[7].key, 27);
}

TEST(ViewerScript, NamesTheLineAndTheMistake) {
  EXPECT_EQ(errorOf([] { parseScript("frames 1\njump 3\n", "s.txt"); }),
            "s.txt line 2: unknown command \"jump\"; the commands are frames, key, hold, look, wheel, size and screenshot");
  EXPECT_EQ(errorOf([] { parseScript("frames many\n", "s.txt"); }),
            "s.txt line 1: frames expects a whole number in [1, 1000000], got \"many\"");
  EXPECT_EQ(errorOf([] { parseScript("hold 1 5\n", "s.txt"); }),
            "s.txt line 1: hold takes a movement key (w, a, s, d, q or e), not \"1\"");
  EXPECT_EQ(errorOf([] { parseScript("key\n", "s.txt"); }), "s.txt line 1: \"key\" takes the form \"key K\"");
  EXPECT_EQ(errorOf([] { parseScript("key f1\n", "s.txt"); }),
            "s.txt line 1: \"f1\" is not a key name; name a letter, a digit or escape");
  EXPECT_EQ(errorOf([] { parseScript("size 96\n", "s.txt"); }),
            "s.txt line 1: size expects WIDTHxHEIGHT such as 96x72, got \"96\"");
  EXPECT_EQ(errorOf([] { parseScript("# nothing\n", "s.txt"); }), "s.txt: the script has no commands");
}

// Each test's camera-path file, in its own folder (tests/common/temp_folder.h).
std::string write(const std::string& text) { return test::writeFile("path.json", text); }

TEST(CameraPath, WrittenPathReadsBackAsTheSameDoubles) {
  Camera a, b;
  a.eye = {0.1, -2.0 / 3.0, 1e-17};
  a.target = {M_PI, 5.0, 7.0};
  a.fovYDeg = 47.123456789012345;
  b.eye = {1, 2, 3};
  b.target = {1, 2, 4};
  b.up = {0, 0.6, 0.8};
  Camera defaults;
  defaults.nearDepth = 0.25;
  const auto back = readCameraPath(write(cameraPathText({a, b})), defaults);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].eye, a.eye);
  EXPECT_EQ(back[0].target, a.target);
  EXPECT_EQ(back[0].fovYDeg, a.fovYDeg);
  EXPECT_EQ(back[1].up, b.up);
  EXPECT_EQ(back[1].nearDepth, 0.25);  // the scene's, kept
}

TEST(CameraPath, UpAndFieldOfViewDefaultToTheScenes) {
  Camera defaults;
  defaults.up = {0, 0, 1};
  defaults.fovYDeg = 33;
  const auto back = readCameraPath(write(R"({"cameras": [{"eye": [0,0,0], "target": [1,0,0]}]})"), defaults);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].up, defaults.up);
  EXPECT_EQ(back[0].fovYDeg, 33.0);
}

TEST(CameraPath, AnOrthographicScenesPathKeepsItsProjectionAndZoomsByOrthoHeight) {
  Camera defaults;
  defaults.projection = Projection::Orthographic;
  defaults.orthoHeight = 8.0;
  Camera zoomed = defaults;
  zoomed.orthoHeight = 2.5;
  const auto back = readCameraPath(write(cameraPathText({defaults, zoomed})), defaults);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].projection, Projection::Orthographic);
  EXPECT_EQ(back[0].orthoHeight, 8.0);
  EXPECT_EQ(back[1].orthoHeight, 2.5);
  const auto plain = readCameraPath(write(R"({"cameras": [{"eye": [0,0,0], "target": [1,0,0]}]})"), defaults);
  EXPECT_EQ(plain[0].projection, Projection::Orthographic);
  EXPECT_EQ(plain[0].orthoHeight, 8.0);
  std::string p = write(R"({"cameras": [{"eye": [0,0,0], "target": [1,0,0], "ortho_height": -1}]})");
  EXPECT_EQ(errorOf([&] { readCameraPath(p, defaults); }),
            p + ": field cameras[0].ortho_height is -1.000000; it must be a positive number of world units");
  EXPECT_NE(errorOf([&] { readCameraPath(p, Camera{}); }).find("the scene's camera is perspective"), std::string::npos);
}

TEST(CameraPath, BadPathsNameTheFileTheCameraAndTheField) {
  const Camera d;
  std::string p = write(R"({"cameras": []})");
  EXPECT_EQ(errorOf([&] { readCameraPath(p, d); }), p + ": field cameras is empty; a camera path needs at least one camera");
  p = write(R"({"cameras": [{"eye": [0,0,0], "target": [0,0,1]}, {"eye": [0,0,0], "target": [0,0,0]}]})");
  EXPECT_EQ(errorOf([&] { readCameraPath(p, d); }),
            p + ": field cameras[1].target is the eye point; the view direction is undefined");
  p = write(R"({"cameras": [{"eye": [0,0,0], "target": [0,1,0], "up": [0,2,0]}]})");
  EXPECT_EQ(errorOf([&] { readCameraPath(p, d); }), p + ": field cameras[0].up is zero or parallel to the view direction");
  p = write(R"({"cameras": [{"eye": [0,0,0], "target": [0,0,1], "fov_y_deg": 180}]})");
  EXPECT_EQ(errorOf([&] { readCameraPath(p, d); }),
            p + ": field cameras[0].fov_y_deg is 180.000000; it must lie strictly between 0 and 180");
  p = write(R"({"cameras": [{"eye": [0,0,0], "target": [0,0,1], "fov": 50}]})");
  EXPECT_NE(errorOf([&] { readCameraPath(p, d); }).find("fov"), std::string::npos);
  p = write(R"({"cameras": [{"eye": [0,0)");
  EXPECT_NE(errorOf([&] { readCameraPath(p, d); }).find(p + ": is not a valid camera path (not JSON"), std::string::npos);
  EXPECT_EQ(errorOf([&] { readCameraPath("/nonexistent/path.json", d); }),
            "/nonexistent/path.json: cannot be opened for reading");
}

TEST(ViewerModes, EachKeyStepsThroughEveryValueAndWrapsRound) {
  std::set<char> keys;
  for (const ModeKey& m : modeKeys()) {
    EXPECT_TRUE(keys.insert(m.key).second) << "key " << m.key << " switches two modes";
    ViewModes modes;
    const std::string first = m.value(modes);
    std::set<std::string> seen{first};
    for (int i = 0; i < 16; ++i) {
      m.next(modes);
      if (m.value(modes) == first) break;
      EXPECT_TRUE(seen.insert(m.value(modes)).second) << m.mode;
    }
    EXPECT_EQ(m.value(modes), first) << m.mode << " does not come back round";
    // The help lists exactly the values the key steps through.
    std::size_t count = 1;
    for (char c : m.values) count += c == ',';
    EXPECT_EQ(count, seen.size()) << m.mode << ": " << m.values;
  }
  for (char k : {'w', 'a', 's', 'd', 'q', 'e', 'p', 'r'}) EXPECT_EQ(keys.count(k), 0u) << k << " is taken";
}

TEST(ViewerModes, RenderFlagsNameEveryModeAsRenderSpellsIt) {
  ViewModes modes;
  modes.settings.aa = AAMode::Ewa;
  modes.settings.showK = true;
  modes.format = TargetFormat::Rgba16f;
  EXPECT_EQ(renderFlags(modes),
            "--aa ewa --kernel gaussian --footprint plane --composite over --format rgba16f --backend raster --show-k");
  EXPECT_EQ(describeModes(modes),
            "aa ewa, kernel gaussian, footprint plane, composite over, format rgba16f, backend raster, k line on");
  modes.settings.backend = Backend::Compute;
  modes.settings.composite = Composite::Under;
  EXPECT_NE(renderFlags(modes).find("--composite under --format rgba16f --backend compute"), std::string::npos)
      << renderFlags(modes);
  EXPECT_NE(describeModes(modes).find("backend compute"), std::string::npos);
}

TEST(FlyCamera, MovesAlongTheViewAndTurnsAsTheScreenDoes) {
  Camera c;
  c.eye = {0, 0, -10};
  c.target = {0, 0, 0};
  c.up = {0, 1, 0};
  FlyCamera fly(c);
  fly.move(0, 0, 2);  // forward
  EXPECT_EQ(fly.camera().eye, glm::dvec3(0, 0, -8));
  EXPECT_EQ(fly.camera().target, glm::dvec3(0, 0, 2));
  fly.move(1, 0, 0);  // right on screen is forward x up (core/primitive.cpp)
  EXPECT_NEAR(fly.camera().eye.x, -1.0, 1e-12);
  fly.set(c);
  fly.turn(90, 0);  // turning right by 90 degrees looks where "right" was
  const glm::dvec3 dir = glm::normalize(fly.camera().target - fly.camera().eye);
  EXPECT_NEAR(dir.x, -1.0, 1e-12);
  EXPECT_NEAR(glm::length(fly.camera().target - fly.camera().eye), 10.0, 1e-12);
  fly.set(c);
  fly.turn(0, 200);  // looking up stops a degree short of up
  const glm::dvec3 up = glm::normalize(fly.camera().target - fly.camera().eye);
  EXPECT_NEAR(std::acos(up.y) * 180.0 / M_PI, 1.0, 1e-9);
}

}  // namespace
}  // namespace psplat

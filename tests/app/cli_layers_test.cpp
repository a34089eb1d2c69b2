// psplat render --layers and render.layers: the EXR's Z, N.X N.Y N.Z and id channels for a disc
// seen face on (its depth, its index, its shortest axis facing the eye), colour unchanged, and
// on both backends, and the refusals (a PNG, a bad name in the option or the scene file), each one
// sentence and exit 1 with no file written.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "app/image_read.h"
#include "tests/common/run_psplat.h"
#include "tests/common/temp_folder.h"

namespace {
namespace fs = std::filesystem;
using psplat::test::Outcome;
using CliLayers = psplat::test::TempFolderTest;

// Two splats on the view axis: a faint one behind (index 0) and an opaque disc in front (index
// 1, covariance flat along z: its normal is -z, toward the eye at z = -10).
const char* kDisc = R"({"camera": {"eye": [0,0,-10], "target": [0,0,0], "up": [0,1,0], "fov_y_deg": 60},
  "image": {"width": 33, "height": 25}, "spacing": 1.0, "kernel": {"type": "gaussian", "radius": 2.0},
  "render": {"aa": "none", "backend": "compute"LAYERS},
  "splats": [{"position": [0,0,5], "color": [0,1,0], "alpha": 0.2},
             {"position": [0,0,0], "color": [1,0.5,0], "alpha": 1.0, "covariance": [1, 0, 0, 1, 0, 0.0001]}]})";

std::string scene(const std::string& layers) {
  std::string text = kDisc;
  text.replace(text.find("LAYERS"), 6, layers);
  return text;
}

double at(const psplat::ImageFile& image, const std::string& channel, std::size_t pixel) {
  const auto it = std::find(image.channels.begin(), image.channels.end(), channel);
  EXPECT_NE(it, image.channels.end()) << channel;
  if (it == image.channels.end()) return -1.0;
  return image.values[pixel * image.channels.size() + std::size_t(it - image.channels.begin())];
}

TEST_F(CliLayers, TheExrCarriesDepthNormalAndIdBesideUnchangedColour) {
  const std::string file = write("disc.json", scene(""));
  for (const std::string backend : {"compute", "raster"}) {
    SCOPED_TRACE(backend);
    const std::string args = " --format rgba32f --backend " + backend;
    const Outcome plain = psplat::test::runPsplat("render " + file + args + " -o " + path("plain.exr"));
    ASSERT_EQ(plain.exitCode, 0) << plain.output;
    const Outcome r = psplat::test::runPsplat("render " + file + args + " --layers depth,normal,id -o " + path("layers.exr"));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const psplat::ImageFile image = psplat::readExr(path("layers.exr")), colour = psplat::readExr(path("plain.exr"));
    EXPECT_EQ(image.channels, (std::vector<std::string>{"R", "G", "B", "A", "N.X", "N.Y", "N.Z", "Z", "id"}));
    const std::size_t centre = 12 * 33 + 16;  // on the view axis
    for (const char* c : {"R", "G", "B", "A"}) EXPECT_EQ(at(image, c, centre), at(colour, c, centre)) << c;
    const double a = at(image, "A", centre);
    ASSERT_GT(a, 0.9);
    // The disc covers the faint splat behind it almost wholly: Z lies within 1 - a of 10 toward 15.
    EXPECT_GE(at(image, "Z", centre), 10.0);
    EXPECT_LE(at(image, "Z", centre), 10.0 + 5.0 * (1.0 - a) * 0.2 / a + 1e-4);
    EXPECT_EQ(at(image, "id", centre), 1.0);
    EXPECT_NEAR(at(image, "N.Z", centre), -a, 1e-3);  // the disc's normal, facing the eye, times alpha
    EXPECT_EQ(at(image, "Z", 0), 0.0);                // the corner: nothing drawn
    EXPECT_EQ(at(image, "id", 0), double(4294967295.0f));  // none; readExr reads every channel as float
  }
}

TEST_F(CliLayers, SceneFileLayersAreWrittenAndOnlyThose) {
  const std::string file = write("disc.json", scene(R"(, "layers": "id")"));
  const Outcome r = psplat::test::runPsplat("render " + file + " -o " + path("id.exr"));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(psplat::readExr(path("id.exr")).channels, (std::vector<std::string>{"R", "G", "B", "A", "id"}));
}

TEST_F(CliLayers, RefusalsAreOneSentenceAndWriteNothing) {
  const std::string file = write("disc.json", scene(""));
  struct Case {
    std::string args, sentence;
  } cases[] = {
      {"--layers depth -o " + path("out.png"),
       path("out.png") + ": the depth layers go into an OpenEXR file beside colour, and a PNG holds colour only; "
                         "write -o OUT.exr"},
      {"--layers depth,colour -o " + path("out.exr"),
       "--layers names the layer \"colour\" in \"depth,colour\"; the layers are depth, normal and id, separated by commas"},
  };
  for (const Case& c : cases) {
    const Outcome r = psplat::test::runPsplat("render " + file + " " + c.args);
    EXPECT_EQ(r.exitCode, 1) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find("psplat render: " + c.sentence + "\n"), std::string::npos) << r.output;
  }
  const std::string bad = write("bad.json", scene(R"(, "layers": "depth,depth")"));
  const Outcome r = psplat::test::runPsplat("render " + bad + " -o " + path("out.exr"));
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find(bad + ": field render.layers names the layer \"depth\" twice in \"depth,depth\""),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(path("out.exr")));
  EXPECT_FALSE(fs::exists(path("out.png")));
}

}  // namespace

// The files a user gets: PNG holds the 8-bit values of the image over black, EXR the float
// RGBA exactly, and a failed write leaves nothing behind: refused before it starts, failing
// half-way through writing the temporary file, or failing at the rename.
#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>

#include <sys/resource.h>

#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfInputFile.h>
#include "app/image_io.h"
#include "tests/common/png_image.h"
#include "tests/common/temp_folder.h"
#include "model/error.h"

namespace psplat {
namespace {
namespace fs = std::filesystem;

ImageData gradient() {
  ImageData image;
  image.width = 7;
  image.height = 3;
  image.rgba.resize(7 * 3 * 4);
  for (std::size_t i = 0; i < image.rgba.size(); ++i) image.rgba[i] = float(i) / 50.0f - 0.1f;  // some < 0, some > 1
  return image;
}

// `name` in the test's own folder (tests/common/temp_folder.h), removed when the test ends.
fs::path scratch(const std::string& name) { return test::tempPath(name); }

TEST(ImageIo, ExrHoldsTheFloatsExactly) {
  const ImageData image = gradient();
  const fs::path path = scratch("g.exr");
  writeImage(path.string(), image);
  Imf::InputFile file(path.c_str());
  const auto window = file.header().dataWindow();
  ASSERT_EQ(window.max.x - window.min.x + 1, 7);
  ASSERT_EQ(window.max.y - window.min.y + 1, 3);
  std::vector<float> read(image.rgba.size());
  Imf::FrameBuffer fb;
  const char* names[4] = {"R", "G", "B", "A"};
  for (int c = 0; c < 4; ++c)
    fb.insert(names[c], Imf::Slice(Imf::FLOAT, (char*)(read.data() + c), 4 * sizeof(float), 7 * 4 * sizeof(float)));
  file.setFrameBuffer(fb);
  file.readPixels(window.min.y, window.max.y);
  EXPECT_EQ(read, image.rgba);
}

TEST(ImageIo, PngHoldsRgbRoundedAndClampedToEightBits) {
  const ImageData image = gradient();
  const fs::path path = scratch("g.png");
  writeImage(path.string(), image);
  const test::PngImage png = test::readPng(path.string());
  EXPECT_EQ(png.width, 7);
  EXPECT_EQ(png.height, 3);
  EXPECT_FALSE(png.fileHasAlpha);
  ASSERT_EQ(png.pixels.size(), 7u * 3u * 3u);
  for (std::size_t p = 0; p < 21; ++p)
    for (int c = 0; c < 3; ++c) {
      const float v = image.rgba[p * 4 + c];
      EXPECT_EQ(png.pixels[p * 3 + c], std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)) << p << "," << c;
    }
}

TEST(ImageIo, AWriteRefusedBeforeItStartsLeavesNoFile) {
  const fs::path dir = test::testFolder();
  EXPECT_THROW(writeImage((dir / "missing" / "a.png").string(), gradient()), Error);
  EXPECT_THROW(writeImage((dir / "a.tiff").string(), gradient()), Error);
  EXPECT_TRUE(fs::is_empty(dir)) << "a refused write left a file in " << dir;
}

// An empty folder of the test's own, so that "nothing is left" means the folder is empty.
fs::path emptyFolder(const std::string& name) {
  const fs::path dir = scratch(name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
  return names;
}

ImageData noise(std::uint32_t side) {  // incompressible: its PNG is about 3 bytes a pixel
  ImageData image;
  image.width = image.height = side;
  image.rgba.resize(std::size_t(side) * side * 4);
  std::mt19937 random(5);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (float& v : image.rgba) v = unit(random);
  return image;
}

// Run `write` with every file this process writes limited to `bytes` (RLIMIT_FSIZE): writing
// past the limit fails with EFBIG (SIGXFSZ ignored), after the temporary file was created.
void withFileSizeLimit(rlim_t bytes, const std::function<void()>& write) {
  rlimit old{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old), 0);
  const auto oldHandler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit limited = old;
  limited.rlim_cur = bytes;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &limited), 0);
  write();
  setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, oldHandler);
}

TEST(ImageIo, AWriteThatFailsHalfWayLeavesNeitherTheTemporaryFileNorTheOutput) {
  // 64x64 noise is 12 KB of PNG and 64 KB of EXR; the limit lets each write begin, then fails it.
  const ImageData image = noise(64);
  const std::string text(100000, 'x');
  for (const char* name : {"a.png", "a.exr", "a.json"}) {
    const fs::path dir = emptyFolder(std::string("halfway_") + name);
    const std::string path = (dir / name).string();
    std::string error;
    withFileSizeLimit(1000, [&] {
      try {
        if (fs::path(name).extension() == ".json")
          writeTextFile(path, text);
        else
          writeImage(path, image);
      } catch (const Error& e) {
        error = e.what();
      }
    });
    EXPECT_NE(error.find(path), std::string::npos) << name << ": " << (error.empty() ? "no error" : error);
    EXPECT_EQ(entries(dir), std::vector<std::string>{}) << name;
  }
  // The same writes without the limit succeed: the limit, not the data, made them fail.
  const fs::path dir = emptyFolder("halfway_unlimited");
  writeImage((dir / "a.png").string(), image);
  writeImage((dir / "a.exr").string(), image);
  writeTextFile((dir / "a.json").string(), text);
  EXPECT_GT(fs::file_size(dir / "a.png"), 1000u);
  EXPECT_GT(fs::file_size(dir / "a.exr"), 1000u);
  EXPECT_EQ(fs::file_size(dir / "a.json"), text.size());
}

TEST(ImageIo, ARenameThatFailsLeavesNoTemporaryFileAndTheTargetAsItWas) {
  // The output name is a folder with a file in it: the temporary file is written in full, and
  // the rename over the folder fails (EISDIR).
  for (const char* name : {"a.png", "a.exr", "a.json"}) {
    const fs::path dir = emptyFolder(std::string("rename_") + name);
    const fs::path target = dir / name;
    fs::create_directory(target);
    std::ofstream(target / "keep") << "kept";
    std::string error;
    try {
      if (fs::path(name).extension() == ".json")
        writeTextFile(target.string(), "{}");
      else
        writeImage(target.string(), gradient());
    } catch (const Error& e) {
      error = e.what();
    }
    EXPECT_NE(error.find(target.string() + ": cannot be written"), std::string::npos)
        << name << ": " << (error.empty() ? "no error" : error);
    EXPECT_EQ(entries(dir), std::vector<std::string>{name}) << name;
    EXPECT_EQ(entries(target), std::vector<std::string>{"keep"}) << name;
  }
}

}  // namespace
}  // namespace psplat

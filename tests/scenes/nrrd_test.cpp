#include "scenes/loaders/nrrd.h"

#include <gtest/gtest.h>

#include "tests/common/test_files.h"

using namespace psplat;
using namespace psplat::test;

namespace {

std::string header(const std::string& fields) { return "NRRD0004\n# written by a test\n" + fields + "\n"; }

}  // namespace

TEST(Nrrd, ReadsAttachedRawInt16WithSpacings) {
  const std::vector<std::int16_t> v = {-1000, 0, 1, 2, 3, 4, 5, 300};
  const std::string path = writeFile("a.nrrd", header("type: int16\ndimension: 3\nsizes: 2 2 2\nspacings: 0.5 0.5 1.5\n"
                                                      "encoding: raw\nendian: little\n") + bytesOf(v));
  const Volume vol = loadNrrd(path);
  EXPECT_EQ(vol.size[0], 2u);
  EXPECT_EQ(vol.size[2], 2u);
  EXPECT_DOUBLE_EQ(vol.spacing.z, 1.5);
  EXPECT_FLOAT_EQ(vol.at(0, 0, 0), -1000.0f);
  EXPECT_FLOAT_EQ(vol.at(1, 1, 1), 300.0f);
  EXPECT_FLOAT_EQ(vol.at(1, 0, 1), 4.0f);  // index 1 + 0 * 2 + 1 * 4
}

TEST(Nrrd, ReadsBigEndianFloatAndGzip) {
  std::vector<float> v = {1.5f, -2.0f, 3.25f, 8.0f};
  std::string raw = bytesOf(v);
  for (std::size_t i = 0; i < raw.size(); i += 4) std::swap(raw[i], raw[i + 3]), std::swap(raw[i + 1], raw[i + 2]);
  const std::string path = writeFile("b.nrrd", header("type: float\ndimension: 2\nsizes: 2 2\nencoding: gzip\nendian: big\n") +
                                                   gzip(raw));
  const Volume vol = loadNrrd(path);
  EXPECT_EQ(vol.size[2], 1u);
  EXPECT_FLOAT_EQ(vol.at(0, 0, 0), 1.5f);
  EXPECT_FLOAT_EQ(vol.at(0, 1, 0), 3.25f);
}

TEST(Nrrd, ReadsDetachedHeaderWithSpaceDirectionsAndAscii) {
  writeFile("c.raw", bytesOf(std::vector<std::uint8_t>{10, 20, 30, 40, 50, 60, 70, 80}));
  const std::string path = writeFile(
      "c.nhdr", header("type: uchar\ndimension: 3\nsizes: 2 2 2\nspace: right-anterior-superior\n"
                       "space directions: (0,0.8,0) (0.8,0,0) (0,0,2)\nspace origin: (10,20,30)\nencoding: raw\n"
                       "data file: c.raw"));
  const Volume vol = loadNrrd(path);
  EXPECT_DOUBLE_EQ(vol.spacing.x, 0.8);
  EXPECT_DOUBLE_EQ(vol.spacing.z, 2.0);
  EXPECT_EQ(vol.world(1, 0, 1), glm::dvec3(10.0, 20.8, 32.0));
  EXPECT_FLOAT_EQ(vol.at(1, 1, 1), 80.0f);

  const Volume text = loadNrrd(writeFile("d.nrrd", header("type: double\ndimension: 2\nsizes: 3 1\nencoding: ascii\n") +
                                                        "1.5 -2\n7e2\n"));
  EXPECT_FLOAT_EQ(text.at(2, 0, 0), 700.0f);
}

TEST(Nrrd, FileShorterThanHeaderSaysNamesFileAndSizes) {
  const std::string path = writeFile("short.nrrd", header("type: uint16\ndimension: 3\nsizes: 4 4 4\nencoding: raw\nendian: little\n") +
                                                       std::string(100, '\0'));
  const std::string message = errorOf([&] { loadNrrd(path); });
  EXPECT_TRUE(contains(message, "short.nrrd"));
  EXPECT_TRUE(contains(message, "shorter than its header says"));
  EXPECT_TRUE(contains(message, "128 expected"));
}

TEST(Nrrd, SizesWhoseProductOverflowsAreRefusedBeforeAllocating) {
  const std::string path = writeFile("huge.nrrd", header("type: float\ndimension: 3\nsizes: 4294967296 4294967296 4294967296\n"
                                                         "encoding: raw\nendian: little\n"));
  EXPECT_TRUE(contains(errorOf([&] { loadNrrd(path); }), "overflows"));
}

TEST(Nrrd, SizesBeyondMemoryAreRefusedBeforeAllocating) {
  const std::string path = writeFile("big.nrrd", header("type: float\ndimension: 3\nsizes: 100000 100000 10000\n"
                                                        "encoding: gzip\nendian: little\n"));
  const std::string message = errorOf([&] { loadNrrd(path); });
  EXPECT_TRUE(contains(message, "big.nrrd"));
  EXPECT_TRUE(contains(message, "half this machine's memory"));
}

TEST(Nrrd, HeaderThatLiesAboutTypeOrEncodingGetsASentence) {
  EXPECT_TRUE(contains(errorOf([&] { loadNrrd(writeFile("t.nrrd", header("type: complex\ndimension: 2\nsizes: 1 1\nencoding: raw\n"))); }),
              "NRRD type \"complex\" is not supported"));
  EXPECT_TRUE(contains(errorOf([&] { loadNrrd(writeFile("e.nrrd", header("type: uchar\ndimension: 2\nsizes: 1 1\nencoding: bzip2\n") + "x")); }),
              "encoding \"bzip2\" is not supported"));
  EXPECT_TRUE(contains(errorOf([&] { loadNrrd(writeFile("s.nrrd", header("type: uchar\ndimension: 3\nsizes: 1 1\nencoding: raw\n"))); }),
              "dimension is 3 but sizes lists 2 axes"));
  EXPECT_TRUE(contains(errorOf([&] { loadNrrd(writeFile("n.nrrd", header("type: short\ndimension: 2\nsizes: 1 1\nencoding: raw\n") + "xx")); }),
              "no \"endian\" field"));
  // gzip data holding fewer bytes than the sizes say
  EXPECT_TRUE(contains(errorOf([&] {
                loadNrrd(writeFile("g.nrrd", header("type: uchar\ndimension: 2\nsizes: 4 4\nencoding: gzip\n") + gzip("abc")));
              }),
              "holds 3 bytes, but the header says 16"));
  EXPECT_TRUE(contains(errorOf([&] { loadNrrd(writeFile("m.nrrd", "P5 2 2 255\n")); }), "is not a NRRD file"));
}

TEST(Nrrd, NaNAndInfSamplesAreRefused) {
  const std::vector<float> v = {1.0f, NAN};
  const std::string path = writeFile("nan.nrrd", header("type: float\ndimension: 2\nsizes: 2 1\nencoding: raw\nendian: little\n") +
                                                     bytesOf(v));
  const std::string message = errorOf([&] { loadNrrd(path); });
  EXPECT_TRUE(contains(message, "nan.nrrd: sample 1 is NaN"));
  const std::vector<double> w = {INFINITY};
  EXPECT_TRUE(contains(errorOf([&] {
                loadNrrd(writeFile("inf.nrrd", header("type: double\ndimension: 2\nsizes: 1 1\nencoding: raw\nendian: little\n") +
                                                   bytesOf(w)));
              }),
              "sample 0 is infinite"));
}

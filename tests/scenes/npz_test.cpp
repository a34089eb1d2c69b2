// numpy .npz height fields: small archives written here (zip entries stored and deflated, .npy
// headers of several dtypes), every refusal's sentence, scene files naming an array and a
// spacing, and matplotlib's sample DEMs from Debian's python-matplotlib-data when installed.
#include "scenes/loaders/npz.h"

#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "scenes/loaders/nrrd.h"
#include "scenes/scene_loader.h"
#include "tests/common/test_files.h"

using namespace psplat;
using namespace psplat::test;

namespace {

const char* const kSampleData = "/usr/share/matplotlib/mpl-data/sample_data/";

// 3 rows of 4 heights: height (row j, column i) = 100 j + i.
std::string heights() {
  std::vector<std::int16_t> h;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 4; ++i) h.push_back(std::int16_t(100 * j + i));
  return npyFile("<i2", "(3, 4)", bytesOf(h));
}

std::string scalar(double v) { return npyFile("<f8", "()", bytesOf(std::vector<double>{v})); }

Volume parse(const std::string& bytes, const std::string& array = "elevation") {
  return parseNpzHeightField(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(), "t.npz", array);
}

std::string refusal(const std::string& bytes, const std::string& array = "elevation") {
  return errorOf([&] { parse(bytes, array); });
}

// A .npy of format 1.0 with `header` as it is, unpadded.
std::string rawNpy(const std::string& header) {
  return std::string("\x93NUMPY\x01\x00", 8) + le16(std::uint32_t(header.size())) + header;
}

std::string oneArray(const std::string& npy, bool deflate = true) { return zipArchive({{"elevation.npy", npy, deflate}}); }

}  // namespace

TEST(Npz, ReadsDeflatedAndStoredArraysRowsAlongTheSecondAxis) {
  for (bool deflate : {true, false}) {
    const Volume v = parse(zipArchive({{"other.npy", scalar(7.0), !deflate}, {"elevation.npy", heights(), deflate}}));
    EXPECT_EQ(v.origin, "t.npz");
    EXPECT_EQ(v.size, (std::array<std::size_t, 3>{4, 3, 1}));  // columns along x, rows along the second axis
    EXPECT_EQ(v.spacing, glm::dvec3(1.0));                     // no cell size in the file
    EXPECT_FLOAT_EQ(v.at(0, 0, 0), 0.0f);
    EXPECT_FLOAT_EQ(v.at(3, 0, 0), 3.0f);
    EXPECT_FLOAT_EQ(v.at(1, 2, 0), 201.0f);
  }
}

TEST(Npz, MatplotlibsCellSizeInDegreesBecomesMetres) {
  const double dx = 1.0 / 1200.0, ymin = 36.7329166666667;
  const Volume v = parse(zipArchive({{"elevation.npy", heights()}, {"dx.npy", scalar(dx)}, {"dy.npy", scalar(dx)},
                                     {"ymin.npy", scalar(ymin)}}));
  EXPECT_DOUBLE_EQ(v.spacing.x, 111200.0 * dx * std::cos(ymin * M_PI / 180.0));
  EXPECT_DOUBLE_EQ(v.spacing.y, 111200.0 * dx);
  // dx and dy without ymin, or arrays that are not scalars, are not a cell size.
  EXPECT_EQ(parse(zipArchive({{"elevation.npy", heights()}, {"dx.npy", scalar(dx)}, {"dy.npy", scalar(dx)}})).spacing,
            glm::dvec3(1.0));
  EXPECT_EQ(parse(zipArchive({{"elevation.npy", heights()}, {"dx.npy", heights()}, {"dy.npy", scalar(dx)},
                              {"ymin.npy", scalar(ymin)}})).spacing,
            glm::dvec3(1.0));
}

TEST(Npz, ReadsOtherDtypesBigEndianAndFormatVersion2) {
  std::string big = bytesOf(std::vector<float>{1.5f, -2.0f});
  for (std::size_t i = 0; i < big.size(); i += 4) std::swap(big[i], big[i + 3]), std::swap(big[i + 1], big[i + 2]);
  std::string v2 = npyFile(">f4", "(1, 2)", big);
  // Version 2.0: a 4-byte header length.
  const std::string header = v2.substr(10);
  v2 = std::string("\x93NUMPY\x02\x00", 8) + le32(std::uint32_t(header.size() - big.size())) + header;
  const Volume v = parse(zipArchive({{"topo.npy", v2}}), "topo");
  EXPECT_FLOAT_EQ(v.at(1, 0, 0), -2.0f);

  const Volume u = parse(oneArray(npyFile("|u1", "(2L, 1L)", std::string("\x05\xfa", 2))));
  EXPECT_EQ(u.size, (std::array<std::size_t, 3>{1, 2, 1}));
  EXPECT_FLOAT_EQ(u.at(0, 1, 0), 250.0f);
}

TEST(Npz, ReadsZip64SizesAndTheZip64EndOfCentralDirectory) {
  // One stored entry whose central directory record keeps its sizes and offset in a zip64
  // field, and an end record that defers to the zip64 one, as zip writers do past 4 GiB.
  const std::string npy = heights(), name = "elevation.npy";
  const std::uint32_t crc = std::uint32_t(crc32(0L, reinterpret_cast<const Bytef*>(npy.data()), uInt(npy.size())));
  auto le64 = [](std::uint64_t v) { return le32(std::uint32_t(v)) + le32(std::uint32_t(v >> 32)); };
  const std::string local = le32(0x04034b50) + le16(45) + le16(0) + le16(0) + le16(0) + le16(0x21) + le32(crc) +
                            le32(std::uint32_t(npy.size())) + le32(std::uint32_t(npy.size())) +
                            le16(std::uint32_t(name.size())) + le16(0) + name + npy;
  auto central = [&](const std::string& extra) {
    return le32(0x02014b50) + le16(45) + le16(45) + le16(0) + le16(0) + le16(0) + le16(0x21) + le32(crc) +
           le32(0xffffffffu) + le32(0xffffffffu) + le16(std::uint32_t(name.size())) +
           le16(std::uint32_t(extra.size())) + le16(0) + le16(0) + le16(0) + le32(0) + le32(0xffffffffu) + name + extra;
  };
  auto archive = [&](const std::string& directory, const std::string& locatorSignature) {
    const std::string end64 = le32(0x06064b50) + le64(44) + le16(45) + le16(45) + le32(0) + le32(0) + le64(1) +
                              le64(1) + le64(directory.size()) + le64(local.size());
    const std::string locator = locatorSignature + le32(0) + le64(local.size() + directory.size()) + le32(1);
    const std::string end = le32(0x06054b50) + le16(0) + le16(0) + le16(0xffff) + le16(0xffff) + le32(0xffffffffu) +
                            le32(0xffffffffu) + le16(0);
    return local + directory + end64 + locator + end;
  };
  const std::string zip64 = le16(1) + le16(24) + le64(npy.size()) + le64(npy.size()) + le64(0);
  const Volume v = parse(archive(central(zip64), le32(0x07064b50)));
  EXPECT_FLOAT_EQ(v.at(1, 2, 0), 201.0f);

  EXPECT_EQ(refusal(archive(central(zip64), "xxxx")),
            "t.npz: the zip's end of central directory says zip64, but no zip64 locator precedes it");
  EXPECT_EQ(refusal(archive(central(""), le32(0x07064b50))),
            "t.npz: entry \"elevation.npy\" says zip64 sizes but has no zip64 field");
  EXPECT_EQ(refusal(archive(central(le16(1) + le16(8) + le64(npy.size())), le32(0x07064b50))),
            "t.npz: the zip64 field of entry \"elevation.npy\" is too short");
}

TEST(Npz, ArraysThatAreNoHeightFieldAreRefusedWithTheirFieldAndValue) {
  std::string message = refusal(zipArchive({{"topo.npy", heights()}, {"dx.npy", scalar(1)}}));
  EXPECT_EQ(message, "t.npz: holds no array \"elevation\" (it holds topo, dx)");

  message = refusal(oneArray(npyFile("<c8", "(1, 1)", std::string(8, '\0'))));
  EXPECT_EQ(message, "t.npz: array elevation: dtype (descr) \"<c8\" is not supported; psplat reads int8, uint8, "
                     "int16, uint16, int32, uint32, float32 and float64 (\"<i2\", \">f4\", ...)");
  message = refusal(oneArray(npyFile("<i8", "(1, 1)", std::string(8, '\0'))));
  EXPECT_TRUE(contains(message, "t.npz: array elevation: dtype (descr) \"<i8\" is not supported")) << message;

  message = refusal(oneArray(npyFile("<i2", "(3, 4)", std::string(24, '\0'), "True")));
  EXPECT_EQ(message, "t.npz: array elevation: fortran_order is True; psplat reads arrays in C order (save it with "
                     "numpy.ascontiguousarray)");

  message = refusal(oneArray(rawNpy("{'descr': [('a', '<i2')], 'fortran_order': False, 'shape': (1,), }\n") + "\x01\x00"));
  EXPECT_TRUE(contains(message, "t.npz: array elevation: the .npy header's 'descr' is a list or dict, not a type "
                                "string (a structured dtype: psplat reads one number per sample)")) << message;

  message = refusal(oneArray(npyFile("<i2", "(2, 2, 2)", std::string(16, '\0'))));
  EXPECT_EQ(message, "t.npz: array elevation has shape (2, 2, 2); a height field is a 2D array (rows, columns)");
  message = refusal(oneArray(npyFile("<i2", "(0, 4)", "")));
  EXPECT_EQ(message, "t.npz: array elevation has shape (0, 4) and no samples");

  message = refusal(oneArray(npyFile("<f4", "(1, 2)", bytesOf(std::vector<float>{1.0f, NAN}))));
  EXPECT_TRUE(contains(message, "t.npz: array elevation: sample 1 is NaN; every sample must be finite")) << message;

  message = refusal(zipArchive({{"elevation.npy", heights()}, {"dx.npy", scalar(-1)}, {"dy.npy", scalar(1)},
                                {"ymin.npy", scalar(30)}}));
  EXPECT_TRUE(contains(message, "t.npz: the cell size dx = -1.000000, dy = 1.000000 (degrees) is not positive; set "
                                "the spacing in the scene file (terrain.spacing)")) << message;
}

TEST(Npz, TruncatedOrMalformedNpyIsRefused) {
  const std::string full = heights();
  std::string message = refusal(oneArray(full.substr(0, full.size() - 14)));
  EXPECT_EQ(message, "t.npz: array elevation: holds 10 bytes of samples, but shape (3, 4) of <i2 needs 24; the array "
                     "is truncated");
  message = refusal(oneArray(full + "xx"));
  EXPECT_EQ(message, "t.npz: array elevation: holds 26 bytes of samples, but shape (3, 4) of <i2 needs 24");
  message = refusal(oneArray(full.substr(0, 40)));
  EXPECT_TRUE(contains(message, "t.npz: array elevation: the .npy header says it is 118 bytes long, but only 30 "
                                "follow; the array is truncated")) << message;
  message = refusal(oneArray("NUMPY but not quite"));
  EXPECT_TRUE(contains(message, "t.npz: array elevation: is not a .npy array")) << message;
  message = refusal(oneArray(std::string("\x93NUMPY\x04\x00", 8) + "xxxxxxxx"));
  EXPECT_TRUE(contains(message, ".npy format version 4.0 is not supported; psplat reads versions 1 to 3")) << message;
  message = refusal(oneArray(rawNpy("{'descr' '<i2'}\n")));
  EXPECT_TRUE(contains(message, "t.npz: array elevation: the .npy header \"{'descr' '<i2'}?\" is not a dict numpy "
                                "writes: ':' was expected at character 9")) << message;
  message = refusal(oneArray(rawNpy("{'descr': '<i2', 'shape': ()}\n")));
  EXPECT_TRUE(contains(message, "t.npz: array elevation: the .npy header has no 'fortran_order'")) << message;
}

TEST(Npz, DamagedZipsAreRefusedNamingTheEntry) {
  const std::string good = oneArray(heights(), false);
  std::string message = refusal("PK not a zip at all, just some text");
  EXPECT_EQ(message, "t.npz: is not a zip archive (.npz): it has no end of central directory record");
  message = refusal("short");
  EXPECT_EQ(message, "t.npz: is not a zip archive (.npz): it is only 5 bytes long");

  std::string badLocal = good;
  badLocal[2] = 'X';
  message = refusal(badLocal);
  EXPECT_EQ(message, "t.npz: entry \"elevation.npy\" has no zip local header at byte 0 (the signature there is "
                     "0x04584b50, not 0x04034b50)");

  std::string renamed = good;
  renamed[30] = 'E';  // the local header's copy of the name
  message = refusal(renamed);
  EXPECT_EQ(message, "t.npz: entry \"elevation.npy\"'s local header at byte 0 names \"Elevation.npy\"; the zip is damaged");

  std::string flipped = good;
  flipped[30 + 13 + 128 + 1] ^= 1;  // a sample
  message = refusal(flipped);
  EXPECT_TRUE(contains(message, "t.npz: entry \"elevation.npy\" is corrupt: its data's CRC-32 is 0x")) << message;

  // The central directory starts after the local header (30 + 13) and the stored data.
  const std::size_t central = 30 + 13 + heights().size();
  std::string huge = good;
  huge.replace(central + 20, 4, le32(1u << 30));  // compressed size
  message = refusal(huge);
  EXPECT_EQ(message, "t.npz: entry \"elevation.npy\" holds 1073741824 bytes from byte 43, past the end of the file's " +
                         std::to_string(good.size()) + " bytes; the archive is truncated");

  std::string method = good;
  method.replace(central + 10, 2, le16(12));
  EXPECT_EQ(refusal(method), "t.npz: entry \"elevation.npy\" uses zip compression method 12; psplat reads stored (0) "
                             "and deflated (8) entries");
  std::string encrypted = good;
  encrypted.replace(central + 8, 2, le16(1));
  EXPECT_EQ(refusal(encrypted), "t.npz: entry \"elevation.npy\" is encrypted, which psplat does not read");

  std::string moved = good;
  moved.replace(good.size() - 22 + 16, 4, le32(std::uint32_t(good.size())));  // the directory's offset
  EXPECT_EQ(refusal(moved), "t.npz: the zip's central directory (59 bytes at byte " + std::to_string(good.size()) +
                                ") lies outside the file's " + std::to_string(good.size()) + " bytes; it is truncated");
  EXPECT_EQ(refusal(good.substr(0, good.size() / 2)),
            "t.npz: is not a zip archive (.npz): it has no end of central directory record");

  std::string deflated = oneArray(heights(), true);
  for (std::size_t i = 43; i < 53; ++i) deflated[i] = char(0xff);
  message = refusal(deflated);
  EXPECT_TRUE(contains(message, "t.npz: entry \"elevation.npy\": the compressed data is corrupt (zlib: ")) << message;
}

TEST(Npz, SceneFilesNameTheArrayAndTheSpacing) {
  writeFile("h.npz", zipArchive({{"topo.npy", heights()}}));
  const Scene scene = loadScene(writeFile("t.json", R"({"source": {"file": "h.npz", "array": "topo",
      "terrain": {"spacing": [10, 20], "fill_holes": false}}})"));
  ASSERT_EQ(scene.splats.size(), 12u);
  EXPECT_EQ(scene.splats.back().position, glm::dvec3(30.0, 203.0, 40.0));
  EXPECT_DOUBLE_EQ(scene.spacing, 20.0);

  EXPECT_TRUE(contains(errorOf([&] { loadScene(writeFile("a.json", R"({"source": {"file": "h.npz"}})")); }),
                       "h.npz: holds no array \"elevation\" (it holds topo)"));
  EXPECT_TRUE(contains(errorOf([&] {
                         loadScene(writeFile("b.json", R"({"source": {"file": "h.npz", "array": "topo",
                             "terrain": {"spacing": [10, -1]}}})"));
                       }),
                       "b.json: field source.terrain.spacing must be [x, z], two positive numbers (the grid spacing "
                       "along a row and between rows), got [10,-1]"));
  writeFile("v.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 1 1 1\nencoding: raw\n\n" + std::string(1, '\0'));
  EXPECT_TRUE(contains(errorOf([&] { loadScene(writeFile("c.json", R"({"source": {"file": "v.nrrd", "array": "a"}})")); }),
                       "c.json: field source.array applies to .npz files only"));
  EXPECT_TRUE(contains(errorOf([&] {
                         loadScene(writeFile("d.json", R"({"source": {"file": "h.npz", "array": "topo",
                             "transfer_function": {}}})"));
                       }),
                       "field source.transfer_function applies to 3D volumes"));
  // A NRRD height field takes terrain.spacing too.
  writeFile("p.nrrd", "NRRD0004\ntype: uchar\ndimension: 2\nsizes: 2 1\nspacings: 1 1\nencoding: raw\n\n" +
                          std::string(2, '\0'));
  const Scene nrrd = loadScene(writeFile("e.json", R"({"source": {"file": "p.nrrd", "terrain": {"spacing": [5, 7]}}})"));
  EXPECT_EQ(nrrd.splats.back().position, glm::dvec3(5.0, 0.0, 0.0));
}

TEST(DebianData, JacksboroDemHasItsShapeCellSizeAndHeights) {
  const std::string path = std::string(kSampleData) + "jacksboro_fault_dem.npz";
  if (!std::filesystem::exists(path))
    GTEST_SKIP() << path << " is not installed (Debian package python-matplotlib-data; ./setup.sh --data)";
  const Volume v = loadNpz(path, "elevation");
  EXPECT_EQ(v.size, (std::array<std::size_t, 3>{403, 344, 1}));
  // 3 arc-seconds (dx = dy = 1/1200 degree) at ymin = 36.7329 degrees, by matplotlib's conversion.
  EXPECT_NEAR(v.spacing.x, 74.266048, 1e-6);
  EXPECT_NEAR(v.spacing.y, 92.666667, 1e-6);
  EXPECT_FLOAT_EQ(v.at(0, 0, 0), 483.0f);
  EXPECT_FLOAT_EQ(v.at(402, 0, 0), 444.0f);
  EXPECT_FLOAT_EQ(v.at(0, 1, 0), 475.0f);
  EXPECT_FLOAT_EQ(v.at(200, 170, 0), 511.0f);
  EXPECT_FLOAT_EQ(v.at(402, 343, 0), 272.0f);
  EXPECT_FLOAT_EQ(*std::min_element(v.samples.begin(), v.samples.end()), 236.0f);
  EXPECT_FLOAT_EQ(*std::max_element(v.samples.begin(), v.samples.end()), 1076.0f);
}

TEST(DebianData, JacksboroDemEqualsTheSharedTerrainNrrd) {
  const std::string path = std::string(kSampleData) + "jacksboro_fault_dem.npz";
  if (!std::filesystem::exists(path))
    GTEST_SKIP() << path << " is not installed (Debian package python-matplotlib-data; ./setup.sh --data)";
  if (!std::filesystem::exists(sharedData("terrain_jacksboro_dem.nrrd")))
    GTEST_SKIP() << "shared data not found at " << sharedData("terrain_jacksboro_dem.nrrd") << ", nothing to compare with";
  const Volume a = loadNpz(path, "elevation"), b = loadNrrd(sharedData("terrain_jacksboro_dem.nrrd"));
  EXPECT_EQ(a.size, b.size);
  EXPECT_TRUE(a.samples == b.samples) << "the heights differ";
  EXPECT_EQ(b.spacing, glm::dvec3(74.5, 92.5, 1.0));  // what scenes/terrain.json gives as terrain.spacing
}

TEST(DebianData, TopobathyNpzReadsItsStoredFloatEntries) {
  const std::string path = std::string(kSampleData) + "topobathy.npz";
  if (!std::filesystem::exists(path))
    GTEST_SKIP() << path << " is not installed (Debian package python-matplotlib-data; ./setup.sh --data)";
  const Volume v = loadNpz(path, "topo");  // stored, not deflated; float32; no cell size
  EXPECT_EQ(v.size, (std::array<std::size_t, 3>{120, 91, 1}));
  EXPECT_EQ(v.spacing, glm::dvec3(1.0));
  EXPECT_FLOAT_EQ(v.at(0, 0, 0), -1405.0f);
  EXPECT_FLOAT_EQ(v.at(119, 0, 0), 99.0f);
  EXPECT_FLOAT_EQ(v.at(0, 1, 0), -1246.0f);
  EXPECT_FLOAT_EQ(v.at(119, 90, 0), 1015.0f);
}

// InVesalius projects: small ones written here (tar, gzip'd or plain, of main.plist and
// matrix.dat), every refusal's sentence, and Debian's invesalius-examples sample when installed.
#include "scenes/loaders/inv3.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "scenes/loaders/nrrd.h"
#include "scenes/scene_loader.h"
#include "tests/common/test_files.h"

using namespace psplat;
using namespace psplat::test;

namespace {

const char* const kCranium = "/usr/share/doc/invesalius-examples/examples/Cranium.inv3";

// main.plist as InVesalius writes it, with the matrix and spacing fields given.
std::string mainPlist(const std::string& matrix, const std::string& spacing = "<real>0.5</real><real>0.75</real><real>2.0</real>") {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<!DOCTYPE plist PUBLIC \"-//Apple Computer//DTD PLIST 1.0//EN\" "
         "\"http://www.apple.com/DTDs/PropertyList-1.0.dtd\">\n"
         "<plist version=\"1.0\">\n<dict>\n"
         "\t<key>annotations</key>\n\t<dict>\n\t</dict>\n"
         "\t<key>format_version</key>\n\t<integer>1</integer>\n"
         "\t<key>masks</key>\n\t<dict/>\n"
         "\t<key>name</key>\n\t<string>A &amp; B &#x263A;</string>\n" +
         matrix + (spacing.empty() ? "" : "\t<key>spacing</key>\n\t<array>" + spacing + "</array>\n") +
         "\t<key>visible</key>\n\t<true/>\n"
         "</dict>\n</plist>\n";
}

std::string matrixField(const std::string& shape = "<integer>2</integer><integer>3</integer><integer>4</integer>",
                        const std::string& dtype = "int16", const std::string& filename = "matrix.dat") {
  return "\t<key>matrix</key>\n\t<dict>\n\t\t<key>dtype</key>\n\t\t<string>" + dtype +
         "</string>\n\t\t<key>filename</key>\n\t\t<string>" + filename + "</string>\n\t\t<key>shape</key>\n\t\t<array>" +
         shape + "</array>\n\t</dict>\n";
}

// 2 slices of 3 rows of 4 columns: sample n (C order) is 10 n - 100.
std::vector<std::int16_t> samples() {
  std::vector<std::int16_t> v(24);
  for (std::size_t n = 0; n < v.size(); ++n) v[n] = std::int16_t(10 * int(n) - 100);
  return v;
}

std::string project(const std::string& plist, const std::string& matrix = bytesOf(samples())) {
  return tarArchive({tarEntry("tmpab12cd/main.plist", plist), tarEntry("tmpab12cd/matrix.dat", matrix)});
}

std::string refusal(const std::string& name, const std::string& bytes) {
  const std::string path = writeFile(name, bytes);
  return errorOf([&] { loadInv3(path); });
}

}  // namespace

TEST(Inv3, ReadsAGzipdProjectWithItsShapeSpacingAndSamples) {
  const std::string path = writeFile("p.inv3", gzip(project(mainPlist(matrixField()))));
  const Volume v = loadInv3(path);
  EXPECT_EQ(v.origin, path);
  EXPECT_EQ(v.size, (std::array<std::size_t, 3>{4, 3, 2}));  // columns, rows, slices
  EXPECT_EQ(v.components, 1u);
  EXPECT_EQ(v.spacing, glm::dvec3(0.5, 0.75, 2.0));
  EXPECT_EQ(v.position, glm::dvec3(0.0));
  EXPECT_FALSE(v.anatomical);
  ASSERT_EQ(v.samples.size(), 24u);
  EXPECT_FLOAT_EQ(v.at(0, 0, 0), -100.0f);
  EXPECT_FLOAT_EQ(v.at(3, 0, 0), -70.0f);   // the last column of the first row
  EXPECT_FLOAT_EQ(v.at(0, 1, 0), -60.0f);   // the next row
  EXPECT_FLOAT_EQ(v.at(1, 2, 1), 110.0f);   // sample (1 * 3 + 2) * 4 + 1 = 21
  EXPECT_FLOAT_EQ(v.at(3, 2, 1), 130.0f);
}

TEST(Inv3, ReadsAPlainTarWithPaxAndGnuLongNamesAndOtherTypes) {
  // InVesalius 3.1 writes an uncompressed tar unless asked to compress; Python's tarfile uses
  // pax headers for long names, GNU tar 'L' entries.
  const std::string folder(120, 'd');
  const std::string record = " path=" + folder + "/main.plist\n";  // "LENGTH path=...\n", LENGTH counting itself
  const std::string pax = std::to_string(record.size() + 3) + record;
  ASSERT_EQ(pax.size(), record.size() + 3);
  std::vector<std::uint8_t> u8 = {0, 1, 2, 250, 251, 252};
  const std::string matrix = matrixField("<integer>1</integer><integer>2</integer><integer>3</integer>", "uint8");
  const std::string archive = tarArchive({tarEntry("d/", "", '5'), tarEntry("PaxHeader", pax, 'x'),
                                          tarEntry("short", mainPlist(matrix, "<integer>1</integer><real>1e0</real><real>3.5</real>")),
                                          tarEntry("././@LongLink", folder + "/matrix.dat", 'L'),
                                          tarEntry("ignored", bytesOf(u8))});
  const Volume v = loadInv3(writeFile("plain.inv3", archive));
  EXPECT_EQ(v.size, (std::array<std::size_t, 3>{3, 2, 1}));
  EXPECT_EQ(v.spacing, glm::dvec3(1.0, 1.0, 3.5));
  EXPECT_FLOAT_EQ(v.at(2, 1, 0), 252.0f);
}

TEST(Inv3, ReadsFloatSamplesAndAMatrixNamedWithDotSlash) {
  const std::vector<float> f = {0.25f, -1.5f};
  const std::string plist =
      mainPlist(matrixField("<integer>1</integer><integer>1</integer><integer>2</integer>", "float32", "./matrix.dat"));
  const Volume v = loadInv3(writeFile("f.inv3", gzip(tarArchive({tarEntry("./p/main.plist", plist),
                                                                 tarEntry("p/matrix.dat", bytesOf(f))}))));
  EXPECT_FLOAT_EQ(v.at(1, 0, 0), -1.5f);
}

TEST(Inv3, BadGzipAndTruncatedArchivesAreRefusedNamingTheFile) {
  const std::string good = gzip(project(mainPlist(matrixField())));
  std::string corrupt = good;
  for (std::size_t i = 20; i < 60 && i < corrupt.size(); ++i) corrupt[i] = char(0xa5);
  std::string message = refusal("corrupt.inv3", corrupt);
  EXPECT_TRUE(contains(message, "corrupt.inv3: the compressed data is corrupt (zlib: ")) << message;

  message = refusal("cut.inv3", good.substr(0, good.size() / 2));
  EXPECT_TRUE(contains(message, "cut.inv3: the compressed data ends early, after ")) << message;

  // A plain tar cut inside matrix.dat: 48 bytes said, 10 there.
  const std::string plist = mainPlist(matrixField());
  const std::string tar = project(plist);
  const std::size_t matrixHeader = 512 + (plist.size() + 511) / 512 * 512;  // after main.plist's header and data
  ASSERT_EQ(tar.size(), matrixHeader + 512 + 512 + 1024);
  message = refusal("short.inv3", tar.substr(0, matrixHeader + 512 + 10));
  EXPECT_TRUE(contains(message, "short.inv3: the tar archive is truncated: entry \"tmpab12cd/matrix.dat\" holds 48 "
                                "bytes, but only 10 follow its header")) << message;

  message = refusal("half.inv3", tar.substr(0, matrixHeader + 312));
  EXPECT_TRUE(contains(message, "half.inv3: the tar archive is truncated: 312 bytes follow its last entry, less than "
                                "a 512-byte header")) << message;

  message = refusal("text.inv3", "this is not an InVesalius project");
  EXPECT_TRUE(contains(message, "text.inv3: is neither gzip'd nor a tar archive (33 bytes, less than one 512-byte tar "
                                "header)")) << message;
  message = refusal("zeros.inv3", gzip(std::string(600, 'x')));
  EXPECT_TRUE(contains(message, "zeros.inv3: the gzip'd data is not a tar archive (the first 512-byte header's "
                                "checksum does not match)")) << message;

  std::string badSum = tar;
  badSum[matrixHeader + 5] = 'X';  // matrix.dat's name, under its header's checksum
  message = refusal("sum.inv3", badSum);
  EXPECT_TRUE(contains(message, "sum.inv3: the tar header at byte " + std::to_string(matrixHeader) +
                                    " of the tar archive has a checksum that does not match; the archive is corrupt"))
      << message;
}

TEST(Inv3, MissingFilesAreRefusedNamingThem) {
  std::string message = refusal("nomain.inv3", gzip(tarArchive({tarEntry("p/matrix.dat", bytesOf(samples()))})));
  EXPECT_TRUE(contains(message, "nomain.inv3: holds no main.plist (1 files); an InVesalius project (format 1 or "
                                "later) keeps its fields there")) << message;

  message = refusal("nomatrix.inv3", gzip(tarArchive({tarEntry("p/main.plist", mainPlist(matrixField()))})));
  EXPECT_TRUE(contains(message, "nomatrix.inv3: holds no p/matrix.dat, the image that p/main.plist field "
                                "matrix.filename names")) << message;

  message = refusal("empty.inv3", gzip(std::string(1024, '\0')));
  EXPECT_TRUE(contains(message, "empty.inv3: holds no main.plist (0 files)")) << message;
}

TEST(Inv3, PlistFieldsThatDoNotFitTheImageAreRefusedWithFieldAndValue) {
  std::string message =
      refusal("product.inv3",
              gzip(project(mainPlist(matrixField("<integer>2</integer><integer>3</integer><integer>5</integer>")))));
  EXPECT_TRUE(contains(message, "product.inv3: tmpab12cd/matrix.dat holds 48 bytes, but tmpab12cd/main.plist field "
                                "matrix.shape [2, 3, 5] of int16 needs 60")) << message;

  message = refusal("dims.inv3", gzip(project(mainPlist(matrixField("<integer>3</integer><integer>4</integer>")))));
  EXPECT_TRUE(contains(message, "dims.inv3: tmpab12cd/main.plist field matrix.shape is [3, 4]; it must list 3 positive "
                                "whole numbers (slices, rows, columns)")) << message;

  message = refusal("zero.inv3", gzip(project(mainPlist(matrixField(
                                     "<integer>0</integer><integer>3</integer><integer>4</integer>")))));
  EXPECT_TRUE(contains(message, "field matrix.shape is [0, 3, 4]; it must list 3 positive whole numbers")) << message;

  message = refusal("real.inv3", gzip(project(mainPlist(matrixField(
                                     "<real>2</real><integer>3</integer><integer>4</integer>")))));
  EXPECT_TRUE(contains(message, "field matrix.shape is [2, 3, 4]; it must list 3 positive whole numbers")) << message;

  message = refusal("dtype.inv3", gzip(project(mainPlist(matrixField(
                                      "<integer>2</integer><integer>3</integer><integer>4</integer>", "complex64")))));
  EXPECT_TRUE(contains(message, "dtype.inv3: tmpab12cd/main.plist field matrix.dtype is \"complex64\"; psplat reads "
                                "int8, uint8, int16, uint16, int32, uint32, float32 and float64")) << message;

  message = refusal("spacing.inv3", gzip(project(mainPlist(matrixField(),
                                                           "<real>0.5</real><real>-1</real><real>2</real>"))));
  EXPECT_TRUE(contains(message, "spacing.inv3: tmpab12cd/main.plist field spacing is [0.5, -1, 2]; it must list 3 "
                                "positive numbers (x, y, z)")) << message;

  message = refusal("nospacing.inv3", gzip(project(mainPlist(matrixField(), ""))));
  EXPECT_TRUE(contains(message, "nospacing.inv3: tmpab12cd/main.plist has no field spacing")) << message;

  message = refusal("old.inv3", gzip(project(mainPlist(""))));
  EXPECT_TRUE(contains(message, "old.inv3: tmpab12cd/main.plist has no field matrix")) << message;

  message = refusal("kind.inv3", gzip(project(mainPlist("\t<key>matrix</key>\n\t<string>matrix.dat</string>\n"))));
  EXPECT_TRUE(contains(message, "kind.inv3: tmpab12cd/main.plist field matrix is \"matrix.dat\"; it must be a dict of "
                                "filename, shape and dtype")) << message;
}

TEST(Inv3, MalformedPlistsAreRefusedWithWhereTheyGoWrong) {
  auto plistRefusal = [](const std::string& name, const std::string& plist) {
    return refusal(name, gzip(project(plist)));
  };
  std::string message = plistRefusal("open.inv3", "<plist><dict><key>matrix</key><string>m");
  EXPECT_TRUE(contains(message, "open.inv3: tmpab12cd/main.plist is not a property list psplat reads: <string> is not "
                                "closed (at byte 39)")) << message;
  message = plistRefusal("root.inv3", "<?xml version=\"1.0\"?><dict></dict>");
  EXPECT_TRUE(contains(message, "is not a property list psplat reads: the root element is <dict>, not <plist>")) << message;
  message = plistRefusal("elem.inv3", "<plist><dict><key>a</key><float>1</float></dict></plist>");
  EXPECT_TRUE(contains(message, "<float> is not a property list element")) << message;
  message = plistRefusal("entity.inv3", "<plist><string>&nbsp;</string></plist>");
  EXPECT_TRUE(contains(message, "\"&nbsp;\" is not one of XML's predefined entities")) << message;
  message = plistRefusal("notdict.inv3", "<plist><array/></plist>");
  EXPECT_TRUE(contains(message, "notdict.inv3: tmpab12cd/main.plist holds [], not a dict")) << message;
  std::string deep = "<plist>";
  for (int i = 0; i < 500; ++i) deep += "<array>";
  message = plistRefusal("deep.inv3", deep);
  EXPECT_TRUE(contains(message, "dicts and arrays nest more than 64 deep")) << message;
}

TEST(Inv3, ClassifiesLikeTheSameSamplesInANrrd) {
  // The same 4 x 3 x 2 samples and spacing as a NRRD: the same splats through the same scene.
  writeFile("p.inv3", gzip(project(mainPlist(matrixField()))));
  writeFile("p.nrrd", "NRRD0004\ntype: int16\ndimension: 3\nsizes: 4 3 2\nspacings: 0.5 0.75 2\nencoding: raw\n"
                      "endian: little\n\n" + bytesOf(samples()));
  const std::string tf = R"("transfer_function": {"opacity": [[-50, 0], [100, 1]], "threshold": 0.01})";
  const Scene a = loadScene(writeFile("a.json", "{\"source\": {\"file\": \"p.inv3\", " + tf + "}}"));
  const Scene b = loadScene(writeFile("b.json", "{\"source\": {\"file\": \"p.nrrd\", " + tf + "}}"));
  ASSERT_FALSE(a.splats.empty());
  ASSERT_EQ(a.splats.size(), b.splats.size());
  for (std::size_t i = 0; i < a.splats.size(); ++i) {
    EXPECT_EQ(a.splats[i].position, b.splats[i].position) << i;
    EXPECT_EQ(a.splats[i].color, b.splats[i].color) << i;
    EXPECT_EQ(a.splats[i].alpha, b.splats[i].alpha) << i;
  }
  EXPECT_EQ(a.spacing, b.spacing);
  EXPECT_EQ(a.camera.eye, b.camera.eye);
}

TEST(DebianData, CraniumInv3HasTheHeadCtsShapeSpacingAndSamples) {
  if (!std::filesystem::exists(kCranium))
    GTEST_SKIP() << kCranium << " is not installed (Debian package invesalius-examples; ./setup.sh --data)";
  const Volume v = loadInv3(kCranium);
  EXPECT_EQ(v.size, (std::array<std::size_t, 3>{256, 256, 108}));
  EXPECT_EQ(v.spacing, glm::dvec3(0.9570312, 0.9570312, 1.5));  // main.plist: 0.95703119999999997
  EXPECT_FLOAT_EQ(v.at(0, 0, 0), -998.0f);
  EXPECT_FLOAT_EQ(v.at(128, 128, 54), 3.0f);
  EXPECT_FLOAT_EQ(v.at(128, 100, 54), 4.0f);
  EXPECT_FLOAT_EQ(v.at(255, 255, 107), -995.0f);
  EXPECT_FLOAT_EQ(*std::min_element(v.samples.begin(), v.samples.end()), -1024.0f);
  EXPECT_FLOAT_EQ(*std::max_element(v.samples.begin(), v.samples.end()), 2986.0f);
}

TEST(DebianData, CraniumInv3EqualsTheSharedHeadCtNrrd) {
  if (!std::filesystem::exists(kCranium))
    GTEST_SKIP() << kCranium << " is not installed (Debian package invesalius-examples; ./setup.sh --data)";
  if (!std::filesystem::exists(sharedData("ct_head.nrrd")))
    GTEST_SKIP() << "shared data not found at " << sharedData("ct_head.nrrd") << ", nothing to compare with";
  const Volume a = loadInv3(kCranium), b = loadNrrd(sharedData("ct_head.nrrd"));
  EXPECT_EQ(a.size, b.size);
  EXPECT_EQ(a.spacing, b.spacing);
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.axes, b.axes);
  EXPECT_EQ(a.anatomical, b.anatomical);
  EXPECT_TRUE(a.samples == b.samples) << "the voxels differ";
}

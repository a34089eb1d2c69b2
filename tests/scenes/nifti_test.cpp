#include "scenes/loaders/nifti.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "tests/common/test_files.h"

using namespace psplat;
using namespace psplat::test;

namespace {

// A NIfTI-1 single file: the 348-byte header, 4 bytes of extension flag, then the samples.
template <typename T>
std::string nifti(std::int16_t datatype, std::vector<std::int16_t> sizes, std::vector<float> pixdim,
                  const std::vector<T>& samples, float slope = 0.0f, float inter = 0.0f) {
  std::string h(352, '\0');
  auto put = [&](std::size_t at, auto value) { std::memcpy(h.data() + at, &value, sizeof(value)); };
  put(0, std::int32_t(348));
  put(40, std::int16_t(sizes.size()));  // dim[0]: the rank, then dim[1..]: the sizes
  for (std::size_t i = 0; i < sizes.size(); ++i) put(42 + 2 * i, sizes[i]);
  put(70, datatype);
  put(72, std::int16_t(8 * sizeof(T)));
  put(76, 1.0f);
  for (std::size_t i = 0; i < pixdim.size(); ++i) put(80 + 4 * i, pixdim[i]);
  put(108, 352.0f);
  put(112, slope);
  put(116, inter);
  std::memcpy(h.data() + 344, "n+1\0", 4);
  return h + bytesOf(samples);
}

}  // namespace

TEST(Nifti, ReadsDimsPixdimAndScaling) {
  const std::vector<std::int16_t> v = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};
  const std::string path = writeFile("a.nii", nifti<std::int16_t>(4, {3, 2, 2}, {0.9f, 0.9f, 2.5f}, v, 2.0f, -1.0f));
  const Volume vol = loadNifti(path);
  EXPECT_EQ(vol.size[0], 3u);
  EXPECT_EQ(vol.size[1], 2u);
  EXPECT_EQ(vol.size[2], 2u);
  EXPECT_DOUBLE_EQ(vol.spacing.z, 2.5);
  EXPECT_FLOAT_EQ(vol.at(0, 0, 0), -1.0f);          // 0 * 2 - 1
  EXPECT_FLOAT_EQ(vol.at(2, 1, 1), 11 * 2.0f - 1);  // the last sample
}

TEST(Nifti, ReadsGzippedFiles) {
  const std::vector<float> v = {0.25f, 0.5f, 0.75f, 1.0f};
  const std::string path = writeFile("b.nii.gz", gzip(nifti<float>(16, {2, 2, 1}, {1, 1, 1}, v)));
  const Volume vol = loadNifti(path);
  EXPECT_FLOAT_EQ(vol.at(1, 1, 0), 1.0f);
}

TEST(Nifti, ShortFileAndBadHeadersGetASentence) {
  const std::vector<std::uint8_t> v(10, 7);
  std::string file = nifti<std::uint8_t>(2, {4, 4, 4}, {1, 1, 1}, v);
  const std::string shortPath = writeFile("short.nii", file);
  EXPECT_TRUE(contains(errorOf([&] { loadNifti(shortPath); }), "short.nii: is shorter than its header says"));
  EXPECT_TRUE(contains(errorOf([&] { loadNifti(writeFile("tiny.nii", "abc")); }), "shorter than a NIfTI-1 header"));
  std::string complex = nifti<std::uint8_t>(32, {1, 1, 1}, {1, 1, 1}, v);
  EXPECT_TRUE(contains(errorOf([&] { loadNifti(writeFile("c.nii", complex)); }), "NIfTI datatype 32 is not supported"));
  std::string notNifti = file;
  std::memcpy(notNifti.data() + 344, "xyz\0", 4);
  EXPECT_TRUE(contains(errorOf([&] { loadNifti(writeFile("m.nii", notNifti)); }), "no NIfTI-1 magic"));
}

TEST(Nifti, DimensionsBeyondMemoryAreRefused) {
  const std::vector<float> v(4, 0.0f);
  const std::string path = writeFile("big.nii", nifti<float>(16, {32767, 32767, 32767}, {1, 1, 1}, v));
  EXPECT_TRUE(contains(errorOf([&] { loadNifti(path); }), "half this machine's memory"));
}

TEST(Nifti, NaNSamplesAreRefused) {
  const std::vector<float> v = {0.0f, INFINITY};
  const std::string path = writeFile("nan.nii", nifti<float>(16, {2, 1, 1}, {1, 1, 1}, v));
  EXPECT_TRUE(contains(errorOf([&] { loadNifti(path); }), "nan.nii: sample 1 is infinite"));
}

TEST(Nifti, ReadsBigEndianFiles) {
  // The same header and samples with every multi-byte field byte-swapped.
  const std::vector<std::int16_t> v = {1, 2, 3, 258};
  std::string file = nifti<std::int16_t>(4, {2, 2, 1}, {0.5f, 0.5f, 3.0f}, v);
  auto swapAt = [&](std::size_t at, std::size_t n) { std::reverse(file.begin() + std::ptrdiff_t(at), file.begin() + std::ptrdiff_t(at + n)); };
  swapAt(0, 4);
  for (std::size_t a = 0; a < 8; ++a) swapAt(40 + 2 * a, 2);
  swapAt(70, 2), swapAt(72, 2);
  for (std::size_t a = 0; a < 8; ++a) swapAt(76 + 4 * a, 4);
  swapAt(108, 4), swapAt(112, 4), swapAt(116, 4);
  for (std::size_t i = 0; i < v.size(); ++i) swapAt(352 + 2 * i, 2);
  const Volume vol = loadNifti(writeFile("big.nii", file));
  EXPECT_EQ(vol.size[0], 2u);
  EXPECT_DOUBLE_EQ(vol.spacing.x, 0.5);
  EXPECT_FLOAT_EQ(vol.at(1, 1, 0), 258.0f);
}

TEST(Nifti, AQformOrSformMakesWorldSpaceRightAnteriorSuperior) {
  const std::vector<std::uint8_t> v(8, 1);
  std::string file = nifti<std::uint8_t>(2, {2, 2, 2}, {1, 1, 1}, v);
  EXPECT_FALSE(loadNifti(writeFile("none.nii", file)).anatomical);  // neither: no orientation
  const std::int16_t one = 1;
  std::memcpy(file.data() + 252, &one, 2);  // qform_code 1, quaternion (0, 0, 0): the identity
  const Volume vol = loadNifti(writeFile("qform.nii", file));
  EXPECT_TRUE(vol.anatomical);
  EXPECT_EQ(vol.superior, glm::dvec3(0, 0, 1));
  EXPECT_EQ(vol.anterior, glm::dvec3(0, 1, 0));
}

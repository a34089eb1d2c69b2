// A folder of the running test's own for the files it writes: <TempDir>/psplat_<pid>/<suite>.<test>,
// made on first use and removed with everything in it when the test ends (a listener this header
// registers), the process's folder when the program ends. Tests that ctest runs side by side are
// separate processes, so they never share a file, and none is left behind.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace psplat::test {
namespace detail {

inline std::filesystem::path processFolder() {
  return std::filesystem::path(::testing::TempDir()) / ("psplat_" + std::to_string(::getpid()));
}

// Parameterised tests' names hold '/' ("Schemes/FilterEnergyTest.X/3"): one folder, not a tree.
inline std::filesystem::path folderOf(const ::testing::TestInfo& test) {
  std::string name = std::string(test.test_suite_name()) + "." + test.name();
  for (char& c : name)
    if (c == '/') c = '_';
  return processFolder() / name;
}

class RemoveTestFolders : public ::testing::EmptyTestEventListener {
  void OnTestEnd(const ::testing::TestInfo& test) override {
    std::error_code ignored;
    std::filesystem::remove_all(folderOf(test), ignored);
  }
  void OnTestProgramEnd(const ::testing::UnitTest&) override {
    std::error_code ignored;
    std::filesystem::remove_all(processFolder(), ignored);
  }
};

// Registered once per program, before main: gtest owns the listener.
inline const bool kRemovesTestFolders =
    (::testing::UnitTest::GetInstance()->listeners().Append(new RemoveTestFolders), true);

}  // namespace detail

// The running test's folder, made if it is not there yet.
inline std::filesystem::path testFolder() {
  const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir = test ? detail::folderOf(*test) : detail::processFolder() / "outside-a-test";
  std::filesystem::create_directories(dir);
  return dir;
}

// `name` in the running test's folder.
inline std::string tempPath(const std::string& name) { return (testFolder() / name).string(); }

// `bytes` written to `name` in the running test's folder; its path.
inline std::string writeFile(const std::string& name, const std::string& bytes) {
  const std::string path = tempPath(name);
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), std::streamsize(bytes.size()));
  return path;
}

// For fixtures whose tests name their files: path("a.png"), write("s.json", text), folder().
class TempFolderTest : public ::testing::Test {
 protected:
  static std::string path(const std::string& name) { return tempPath(name); }
  static std::string write(const std::string& name, const std::string& text) { return writeFile(name, text); }
  static std::filesystem::path folder() { return testFolder(); }
};

}  // namespace psplat::test

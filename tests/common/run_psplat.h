// Running the psplat program as a user does, for the command-line tests: its exit code and
// everything it printed, with the validation layer on. It inherits the test's environment,
// so it draws on the device ctest pins with PSPLAT_DEVICE (tests/CMakeLists.txt).
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace psplat::test {

struct Outcome {
  int exitCode;
  std::string output;  // stdout and stderr
};

inline Outcome runPsplat(const std::string& args) {
  const std::string command = std::string("PSPLAT_VALIDATION=1 ") + PSPLAT_BINARY_DIR + "/psplat " + args + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  Outcome out{-1, ""};
  if (!pipe) return out;
  std::array<char, 4096> buffer;
  while (std::size_t n = std::fread(buffer.data(), 1, buffer.size(), pipe)) out.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  out.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

}  // namespace psplat::test

// Running the psplat program as a user does, for the command-line tests: its exit code and
// everything it printed, with the validation layer on; and any other shell command the same way.
// It inherits the test's environment, so it draws on the device ctest pins with PSPLAT_DEVICE
// (tests/CMakeLists.txt).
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

// A shell command's exit code and everything it printed (stderr too).
inline Outcome runCommand(const std::string& command) {
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  Outcome out{-1, ""};
  if (!pipe) return out;
  std::array<char, 4096> buffer;
  while (std::size_t n = std::fread(buffer.data(), 1, buffer.size(), pipe)) out.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  out.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

// `environment`, when given, is put before the program: "LP_NUM_THREADS=1 LP_NATIVE_VECTOR_WIDTH=128".
inline Outcome runPsplat(const std::string& args, const std::string& environment = "") {
  return runCommand("PSPLAT_VALIDATION=1 " + environment + (environment.empty() ? "" : " ") + PSPLAT_BINARY_DIR +
                    "/psplat " + args);
}

}  // namespace psplat::test

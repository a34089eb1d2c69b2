// Running the psplat program as a user does, for the command-line tests: its exit code and
// everything it printed, with the validation layer on.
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

// `environment`, when given, is put before the program: "LP_NUM_THREADS=1 LP_NATIVE_VECTOR_WIDTH=128".
inline Outcome runPsplat(const std::string& args, const std::string& environment = "") {
  const std::string command =
      "PSPLAT_VALIDATION=1 " + environment + (environment.empty() ? "" : " ") + PSPLAT_BINARY_DIR + "/psplat " + args + " 2>&1";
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

// libFuzzer target: any bytes as an attached-header NRRD. Either a Volume or a psplat::Error;
// anything else (a crash, a sanitizer report, another exception) is a bug.
#include <algorithm>
#include <cctype>
#include <string>

#include "scenes/loaders/nrrd.h"
#include <psplat/scene.h>
#include "model/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // A detached header would read whatever file it names; keep the fuzzer inside its input.
  std::string text(reinterpret_cast<const char*>(data), size);
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (text.find("data file") != std::string::npos || text.find("datafile") != std::string::npos) return 0;
  try {
    psplat::parseNrrd(data, size, "fuzz.nrrd", "/nonexistent");
  } catch (const psplat::Error&) {
  }
  return 0;
}

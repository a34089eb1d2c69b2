// libFuzzer target: any bytes as an SPZ file (gzip versions 2 and 3, zstd version 4). Either
// Gaussians or a psplat::Error.
#include "scenes/loaders/spz.h"
#include "model/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  psplat::Scene scene;
  try {
    psplat::parseSpz(data, size, "fuzz.spz", scene);
  } catch (const psplat::Error&) {
  }
  return 0;
}

// libFuzzer target: any bytes as a PLY point set. Either splats or a psplat::Error.
#include "scenes/loaders/ply.h"
#include "model/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  psplat::Scene scene;
  try {
    psplat::parsePly(data, size, "fuzz.ply", scene);
  } catch (const psplat::Error&) {
  }
  return 0;
}

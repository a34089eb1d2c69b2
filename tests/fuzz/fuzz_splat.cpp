// libFuzzer target: any bytes as a .splat file (32-byte records). Either Gaussians or a
// psplat::Error.
#include "scenes/loaders/splat_file.h"
#include "model/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  psplat::Scene scene;
  try {
    psplat::parseSplatFile(data, size, "fuzz.splat", scene);
  } catch (const psplat::Error&) {
  }
  return 0;
}

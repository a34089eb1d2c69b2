// libFuzzer target: any bytes as an InVesalius project (gzip'd or plain tar, main.plist,
// matrix.dat). Either a Volume or a psplat::Error; anything else is a bug.
#include <cstddef>
#include <cstdint>

#include "scenes/loaders/inv3.h"
#include <psplat/scene.h>
#include "model/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    psplat::parseInv3(data, size, "fuzz.inv3");
  } catch (const psplat::Error&) {
  }
  return 0;
}

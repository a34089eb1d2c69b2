// libFuzzer target: any bytes as a .npz height field (zip of .npy arrays, array "elevation",
// with matplotlib's dx, dy, ymin), or, when they start like one, as a .npy on its own. Either a
// result or a psplat::Error; anything else is a bug.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "scenes/loaders/npz.h"
#include <psplat/scene.h>
#include "model/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    if (size >= 6 && std::memcmp(data, "\x93NUMPY", 6) == 0)
      psplat::parseNpy(data, size, "fuzz.npy");
    else
      psplat::parseNpzHeightField(data, size, "fuzz.npz", "elevation");
  } catch (const psplat::Error&) {
  }
  return 0;
}

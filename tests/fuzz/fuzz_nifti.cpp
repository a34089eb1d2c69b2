// libFuzzer target: any bytes as a .nii or .nii.gz. Either a Volume or a psplat::Error.
#include "scenes/loaders/nifti.h"
#include <psplat/scene.h>
#include "model/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    psplat::parseNifti(data, size, "fuzz.nii");
  } catch (const psplat::Error&) {
  }
  return 0;
}

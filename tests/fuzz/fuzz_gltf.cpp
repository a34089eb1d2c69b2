// libFuzzer target: any bytes as a .gltf or .glb. Either splats or a psplat::Error. Only
// data: URIs are followed, so that the fuzzer never reads files it names.
#include <string>

#include "scenes/loaders/gltf.h"
#include "model/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (std::size_t at = text.find("\"uri\""); at != std::string::npos; at = text.find("\"uri\"", at + 1)) {
    const std::size_t open = text.find('"', at + 5);
    if (open == std::string::npos || text.compare(open + 1, 5, "data:") != 0) return 0;
  }
  psplat::GltfParams params;
  params.surfaceSamples = 256;
  psplat::Scene scene;
  try {
    psplat::parseGltf(data, size, "fuzz.gltf", "/nonexistent", params, scene);
  } catch (const psplat::Error&) {
  }
  return 0;
}

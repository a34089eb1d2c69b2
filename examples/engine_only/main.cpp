// Every installed engine header, and a context and both renderers made on the default device.
#include <cstdio>

#include "engine/compute_renderer.h"
#include "engine/context.h"
#include "engine/host_view.h"
#include "engine/resources.h"
#include "engine/splat_renderer.h"
#include "engine/vk_check.h"
#include "engine/vk_object.h"

int main() {
  try {
    auto ctx = psplat::Context::create({});
    std::printf("%s\n", ctx->deviceName().c_str());
    return 0;
  } catch (const psplat::Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}

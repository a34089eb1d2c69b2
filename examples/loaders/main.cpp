// Loads a built-in scene through the installed loaders component and prints its splat count.
#include <cstdio>

#include "scenes/scene_loader.h"

int main() {
  try {
    const psplat::Scene scene = psplat::loadScene("checkerboard");
    std::printf("%zu splats\n", scene.splats.size());
    return 0;
  } catch (const psplat::Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}

// Loads a built-in scene through the installed loaders component (psplat/loaders.h, which
// throws nothing) and prints its splat count, or the sentence saying why it could not.
#include <cstdio>

#include <psplat/loaders.h>

int main() {
  const psplat::Result<psplat::Scene> scene = psplat::loaders::loadScene("checkerboard");
  if (!scene) {
    std::fprintf(stderr, "%s\n", scene.status().message().c_str());
    return 1;
  }
  std::printf("%zu splats\n", scene->splats.size());
  return 0;
}

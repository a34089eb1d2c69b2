// Loads a scene through the installed loaders component (psplat/loaders.h, which throws
// nothing) and prints its splat count, or the sentence saying why it could not (exit 1).
//   psplat_loaders_consumer [NAME_OR_PATH]      (default: the built-in checkerboard)
#include <cstdio>

#include <psplat/loaders.h>

int main(int argc, char** argv) {
  const char* name = argc > 1 ? argv[1] : "checkerboard";
  const psplat::Result<psplat::Scene> scene = psplat::loaders::loadScene(name);
  if (!scene) {
    std::fprintf(stderr, "%s\n", scene.status().message().c_str());
    return 1;
  }
  std::printf("%zu splats\n", scene->splats.size());
  return 0;
}

// Load + classify time and splat counts for the shared data sets, with the defaults and with the
// repository's scene files: each loaded `runs` times (default 5); the median and the fastest
// wall time, as a Markdown table.
//   BUILD/psplat_loader_timing [runs]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "scenes/scene_loader.h"

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  const std::string data = std::string(PSPLAT_SHARED_DIR) + "/data/", scenes = std::string(PSPLAT_SOURCE_DIR) + "/scenes/";
  struct Case {
    std::string label, path, grid;
  };
  const std::vector<Case> cases = {
      {"ct_head.nrrd (defaults)", data + "ct_head.nrrd", "256x256x108"},
      {"scenes/head_ct.json", scenes + "head_ct.json", "256x256x108"},
      {"confocal_nuclei.nrrd (defaults)", data + "confocal_nuclei.nrrd", "256x256x60"},
      {"scenes/confocal_nuclei.json", scenes + "confocal_nuclei.json", "256x256x60"},
      {"terrain_jacksboro_dem.nrrd (defaults)", data + "terrain_jacksboro_dem.nrrd", "403x344"},
      {"scenes/terrain.json", scenes + "terrain.json", "403x344"}};
  std::printf("| input | grid | splats | median ms | fastest ms |\n|---|---|---:|---:|---:|\n");
  for (const Case& c : cases) {
    if (!std::filesystem::exists(c.path)) {
      std::fprintf(stderr, "%s: not found; the shared data sets live in ../shared/data\n", c.path.c_str());
      return 1;
    }
    std::vector<double> ms;
    std::size_t splats = 0;
    for (int r = 0; r < runs; ++r) {
      const auto start = std::chrono::steady_clock::now();
      const psplat::Scene scene = psplat::loadScene(c.path);
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
      splats = scene.splats.size();
    }
    std::sort(ms.begin(), ms.end());
    std::printf("| %s | %s | %zu | %.0f | %.0f |\n", c.label.c_str(), c.grid.c_str(), splats, ms[ms.size() / 2], ms.front());
  }
  return 0;
}

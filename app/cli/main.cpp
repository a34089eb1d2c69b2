// psplat: the command-line client of the engine.
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "app/cli/commands.h"

namespace {

const char* kHelp =
    "psplat: anti-aliased perspective splatting on Vulkan (Swan et al., Perspective Splatting, 1997)\n"
    "\n"
    "usage: psplat COMMAND [options]\n"
    "\n"
    "commands:\n"
    "  render SCENE -o OUT.png|OUT.exr   render a scene file, data file or built-in scene\n"
    "  render SCENE --camera-path P.json -o FRAMES/%04d.exr   one image per camera of a path\n"
    "  flythrough SCENE -o STRIP.png     one pixel column per frame of a camera path (Fig. 9): flicker\n"
    "  bench                             measure splats/s and fragments/s against the blended-fill rate\n"
    "  hw SCENE --accum FORMAT           render through the simulated high-precision splat hardware\n"
    "  hw advise SCENE                   the fewest accumulation bits that keep a scene within tolerance\n"
    "  tradeoff SCENE --sweep KEY=V,...  time and error of every combination of choices, the Pareto front\n"
    "  view SCENE                        fly through a scene in a window, switching modes on keys\n"
    "  compare IMAGE REFERENCE           rmse, max, mean, PSNR per channel; exit 1 beyond --tolerance\n"
    "\n"
    "'psplat COMMAND --help' explains each command's options.\n"
    "Exit codes: 0 success, 1 bad input or a failed render, 2 a usage error, 3 a Vulkan validation message.\n"
    "PSPLAT_VALIDATION=1 enables the Khronos validation layer; any message it reports fails the command.\n"
    "PSPLAT_DEVICE=NAME uses the Vulkan device whose name contains NAME where --device is not given.\n";

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fputs(kHelp, stderr);
    return 2;
  }
  const std::string command = argv[1];
  if (command == "--help" || command == "-h" || command == "help") {
    std::fputs(kHelp, stdout);
    return 0;
  }
  try {
    if (command == "render") return psplat::cli::runRender(argc - 1, argv + 1);
    if (command == "bench") return psplat::cli::runBench(argc - 1, argv + 1);
    if (command == "hw") return psplat::cli::runHw(argc - 1, argv + 1);
    if (command == "flythrough") return psplat::cli::runFlythrough(argc - 1, argv + 1);
    if (command == "tradeoff") return psplat::cli::runTradeoff(argc - 1, argv + 1);
    if (command == "view") return psplat::cli::runView(argc - 1, argv + 1);
    if (command == "compare") return psplat::cli::runCompare(argc - 1, argv + 1);
  } catch (const std::exception& e) {
    // Commands report their own errors; this is the last line of defence against a crash.
    std::fprintf(stderr, "psplat %s: %s\n", command.c_str(), e.what());
    return 1;
  }
  std::fprintf(stderr, "psplat: unknown command \"%s\"; the commands are render, flythrough, bench, hw, tradeoff, view and compare (see psplat --help)\n",
               command.c_str());
  return 2;
}

// The psplat program's commands. Each returns the process exit code:
// 0 success, 1 an error in the input or while rendering, 2 a usage error, 3 a Vulkan
// validation message (a bug in psplat).
#pragma once

namespace psplat::cli {

int runRender(int argc, char** argv);  // psplat render ...   (app/cli/render_command.cpp)
int runBench(int argc, char** argv);   // psplat bench ...    (app/cli/bench_command.cpp)
int runHw(int argc, char** argv);      // psplat hw ...       (app/cli/hw_command.cpp)
int runFlythrough(int argc, char** argv);  // psplat flythrough ... (app/cli/flythrough_command.cpp)
int runTradeoff(int argc, char** argv);    // psplat tradeoff ...   (app/cli/tradeoff_command.cpp)
int runView(int argc, char** argv);        // psplat view ...       (app/cli/view_command.cpp)
// psplat compare: exit 0 within the tolerance, 1 beyond it, 2 a usage error or images that
// cannot be compared (app/cli/compare_command.cpp).
int runCompare(int argc, char** argv);

}  // namespace psplat::cli

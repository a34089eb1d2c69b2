// psplat_mpi: sort-last distributed rendering under MPI with IceT (docs/distributed.md). A program
// of its own beside psplat, so that neither psplat nor the engine a host embeds links MPI.
//   mpirun -np N build/psplat_mpi render SCENE --distributed -o OUT.exr|png [--stats FILE.json]
// Every rank loads the scene, keeps its brick of a k-d split of the splats (core/bricks.h),
// renders it on its own device to premultiplied linear RGBA floats, and the images are
// composited onto rank 0, which writes the file. Run without mpirun it is one rank.
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include <mpi.h>

#include "app/mpi/render_distributed.h"

namespace {

const char* kHelp =
    "psplat_mpi: psplat's sort-last distributed renderer on MPI and IceT (docs/distributed.md)\n"
    "\n"
    "usage: mpirun -np N psplat_mpi render SCENE --distributed -o OUT.png|OUT.exr [options]\n"
    "\n"
    "Each of the N ranks renders one brick of a k-d split of the scene's splats; IceT composites\n"
    "the images in the bricks' visibility order onto rank 0, which writes OUT. Without mpirun\n"
    "(or srun) it runs as one rank. 'psplat_mpi render --help' lists the options.\n"
    "Exit codes as psplat's: 0 success, 1 bad input or a failed rank, 2 a usage error, 3 a Vulkan\n"
    "validation message; every rank exits with the same code.\n";

int run(int argc, char** argv, int rank) {
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0 ||
      std::strcmp(argv[1], "help") == 0) {
    if (rank == 0) std::fputs(kHelp, argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  if (std::strcmp(argv[1], "render") != 0) {
    if (rank == 0)
      std::fprintf(stderr, "psplat_mpi: unknown command \"%s\"; the one command is render (see psplat_mpi --help)\n",
                   argv[1]);
    return 2;
  }
  return psplat::mpi::runDistributedRender(argc - 1, argv + 1);
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  int code = 1;
  try {
    code = run(argc, argv, rank);
  } catch (const std::exception& e) {
    // runDistributedRender agrees on failures itself; this is the last line of defence, and a
    // rank that gets here may leave the others waiting, so it aborts them all.
    std::fprintf(stderr, "psplat_mpi (rank %d): %s\n", rank, e.what());
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
  MPI_Finalize();
  return code;
}

// psplat_mpi render: the distributed render of one frame (docs/distributed.md). Called on every
// rank with the same arguments (argv[0] is "render"); returns the exit code, the same on every rank.
#pragma once

namespace psplat::mpi {

int runDistributedRender(int argc, char** argv);

}  // namespace psplat::mpi

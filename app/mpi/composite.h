// Compositing the ranks' images into one on rank 0 (docs/distributed.md): IceT's ordered blend
// for over and under, a sum for xray (this IceT has no additive mode). Every rank calls these
// together, with its own image of the whole frame: linear, premultiplied RGBA floats.
#pragma once

#include <cstdint>
#include <vector>

namespace psplat::mpi {

struct CompositeOutcome {
  std::vector<float> rgba;     // on rank 0 the composited image; elsewhere empty
  double ms = 0.0;             // this rank's wall time in the call
  std::int64_t bytesSent = 0;  // what this rank sent (IceT's ICET_BYTES_SENT; for the sum, its image)
};

// `order`: the ranks front to back (brickOrder of the view: brick i is rank i). Through
// icetCompositeImage with ICET_COMPOSITE_MODE_BLEND, ICET_ORDERED_COMPOSITE and
// icetCompositeOrder, one tile of the whole image displayed on rank 0, no depth, no OpenGL.
CompositeOutcome compositeOrdered(const std::vector<float>& rgba, int width, int height, const std::vector<int>& order);

// xray (additive, order-free): MPI_Reduce with MPI_SUM of the float images onto rank 0.
CompositeOutcome compositeSum(const std::vector<float>& rgba, int width, int height);

}  // namespace psplat::mpi

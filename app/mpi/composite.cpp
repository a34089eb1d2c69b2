#include "app/mpi/composite.h"

#include <chrono>
#include <string>

#include <IceT.h>
#include <IceTMPI.h>
#include <mpi.h>

#include "model/error.h"

namespace psplat::mpi {

namespace {

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// One IceT context for one composite, destroyed with it (its communicator too).
class IceTSession {
 public:
  IceTSession() : comm_(icetCreateMPICommunicator(MPI_COMM_WORLD)), context_(icetCreateContext(comm_)) {}
  ~IceTSession() {
    icetDestroyContext(context_);
    icetDestroyMPICommunicator(comm_);
  }
  IceTSession(const IceTSession&) = delete;
  IceTSession& operator=(const IceTSession&) = delete;

 private:
  IceTCommunicator comm_;
  IceTContext context_;
};

}  // namespace

CompositeOutcome compositeOrdered(const std::vector<float>& rgba, int width, int height, const std::vector<int>& order) {
  const auto t0 = std::chrono::steady_clock::now();
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  IceTSession session;
  icetDiagnostics(ICET_DIAG_ERRORS | ICET_DIAG_ROOT_NODE);
  icetResetTiles();
  icetAddTile(0, 0, width, height, 0);  // the whole image, displayed (collected) on rank 0
  icetSetColorFormat(ICET_IMAGE_COLOR_RGBA_FLOAT);
  icetSetDepthFormat(ICET_IMAGE_DEPTH_NONE);
  icetCompositeMode(ICET_COMPOSITE_MODE_BLEND);
  icetStrategy(ICET_STRATEGY_REDUCE);
  icetSingleImageStrategy(ICET_SINGLE_IMAGE_STRATEGY_AUTOMATIC);
  icetEnable(ICET_ORDERED_COMPOSITE);
  icetCompositeOrder(order.data());
  IceTBoolean ordering = ICET_FALSE;
  icetGetBooleanv(ICET_STRATEGY_SUPPORTS_ORDERING, &ordering);
  if (!ordering) throw Error("IceT's reduce strategy does not support ordered compositing in this IceT build");
  // No bounds are given, so every rank's image counts everywhere; the matrices only place
  // bounds, and are the identity.
  const IceTDouble identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  const IceTFloat background[4] = {0, 0, 0, 0};  // premultiplied: nothing
  const IceTImage image = icetCompositeImage(rgba.data(), nullptr, nullptr, identity, identity, background);
  if (icetGetError() != ICET_NO_ERROR) throw Error("IceT reported an error while compositing (see its message above)");
  CompositeOutcome out;
  IceTInt bytes = 0;
  icetGetIntegerv(ICET_BYTES_SENT, &bytes);
  out.bytesSent = bytes;
  if (rank == 0) {
    if (icetImageIsNull(image) || icetImageGetWidth(image) != width || icetImageGetHeight(image) != height)
      throw Error("IceT returned no " + std::to_string(width) + "x" + std::to_string(height) + " image on rank 0");
    const IceTFloat* colour = icetImageGetColorcf(image);
    out.rgba.assign(colour, colour + std::size_t(width) * std::size_t(height) * 4);
  }
  out.ms = msSince(t0);
  return out;
}

CompositeOutcome compositeSum(const std::vector<float>& rgba, int width, int height) {
  const auto t0 = std::chrono::steady_clock::now();
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  const std::size_t n = std::size_t(width) * std::size_t(height) * 4;
  CompositeOutcome out;
  if (rank == 0) out.rgba.resize(n);
  MPI_Reduce(rgba.data(), rank == 0 ? out.rgba.data() : nullptr, int(n), MPI_FLOAT, MPI_SUM, 0, MPI_COMM_WORLD);
  if (rank != 0) out.bytesSent = std::int64_t(n * sizeof(float));
  out.ms = msSince(t0);
  return out;
}

}  // namespace psplat::mpi

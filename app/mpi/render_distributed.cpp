#include "app/mpi/render_distributed.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <mpi.h>
#include <nlohmann/json.hpp>

#include "app/cli/command_line.h"
#include "app/cli/engine_flags.h"
#include "app/cli/scene_flags.h"
#include "app/image_io.h"
#include "app/mpi/composite.h"
#include "app/render.h"
#include "core/bricks.h"
#include "model/error.h"

namespace psplat::mpi {

namespace {

struct World {
  int rank = 0, size = 1;
};

// One phase's outcome on every rank together: the highest exit code any rank had (0 when none
// failed). The lowest failing rank's sentence is printed once, by rank 0.
int agreeOn(const World& world, int code, const std::string& sentence) {
  int worst = 0, first = world.size;
  const int failing = code != 0 ? world.rank : world.size;
  MPI_Allreduce(&code, &worst, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  MPI_Allreduce(&failing, &first, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  if (worst == 0) return 0;
  // The first failing rank's sentence travels to rank 0.
  std::string text = sentence;
  if (first != 0) {
    if (world.rank == first) {
      const int length = int(text.size());
      MPI_Send(&length, 1, MPI_INT, 0, 1, MPI_COMM_WORLD);
      MPI_Send(text.data(), length, MPI_CHAR, 0, 2, MPI_COMM_WORLD);
    } else if (world.rank == 0) {
      int length = 0;
      MPI_Recv(&length, 1, MPI_INT, first, 1, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      text.assign(std::size_t(length), '\0');
      MPI_Recv(text.data(), length, MPI_CHAR, first, 2, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    }
  }
  if (world.rank == 0) {
    if (world.size > 1)
      std::fprintf(stderr, "psplat_mpi render: rank %d of %d: %s\n", first, world.size, text.c_str());
    else
      std::fprintf(stderr, "psplat_mpi render: %s\n", text.c_str());
  }
  return worst;
}

// Run `phase` on this rank, catching what it throws, then agree with every rank on the outcome.
int phase(const World& world, const std::function<void()>& body) {
  int code = 0;
  std::string sentence;
  try {
    body();
  } catch (const cli::UsageError& e) {
    code = 2;
    sentence = std::string(e.what()) + " (see psplat_mpi render --help)";
  } catch (const Error& e) {
    code = 1;
    sentence = cli::flagWording(e.what());
  } catch (const std::exception& e) {
    code = 1;
    sentence = e.what();
  }
  return agreeOn(world, code, sentence);
}

// While alive, this rank's stdout and stderr go nowhere: every rank parses the same command
// line, and only rank 0 should print its help or its usage error.
class Silence {
 public:
  explicit Silence(bool on) : on_(on) {
    if (!on_) return;
    std::fflush(stdout);
    std::fflush(stderr);
    out_ = dup(1);
    err_ = dup(2);
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, 1);
    dup2(null, 2);
    close(null);
  }
  ~Silence() {
    if (!on_) return;
    std::fflush(stdout);
    std::fflush(stderr);
    dup2(out_, 1);
    dup2(err_, 2);
    close(out_);
    close(err_);
  }
  Silence(const Silence&) = delete;
  Silence& operator=(const Silence&) = delete;

 private:
  bool on_;
  int out_ = -1, err_ = -1;
};

// What each rank reports for --stats, gathered on rank 0.
struct RankStats {
  double renderMs = 0.0, compositeMs = 0.0;
  double bytesSent = 0.0;
  double splats = 0.0;
  char device[96] = {};
};

}  // namespace

int runDistributedRender(int argc, char** argv) {
  World world;
  MPI_Comm_rank(MPI_COMM_WORLD, &world.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &world.size);
  cli::setProgramName("psplat_mpi");

  cli::SceneFlags flags;
  ContextOptions contextOptions = contextOptionsFromEnvironment();
  bool distributed = false;
  cli::Command command("render", "usage: mpirun -np N psplat_mpi render SCENE --distributed [options] -o OUT.png|OUT.exr",
                       "Renders SCENE on N ranks: each renders one brick of a k-d split of the splats to float RGBA,\n"
                       "IceT composites the images in the bricks' order for the view, and rank 0 writes OUT, an\n"
                       "8-bit PNG (RGB over black) or a float OpenEXR (linear, premultiplied RGBA). --stats adds\n"
                       "each rank's splats, render ms, composite ms and bytes sent. Options override the scene file.");
  cli::addSceneFlags(command.app(), flags, {"FILE", "image to write (by rank 0), OUT.png or OUT.exr"});
  cli::addDeviceFlag(command.app(), contextOptions, "each rank's Vulkan device");
  cli::addSwitch(command.app(), "--distributed",
                 "render across the ranks (psplat_mpi always does; accepted so that the command reads as psplat's)",
                 distributed);
  std::optional<int> done;
  {
    Silence quiet(world.rank != 0);
    done = command.parse(argc, argv, [&] {
      if (flags.scene.empty()) throw cli::UsageError("no scene given");
      if (flags.output.empty()) throw cli::UsageError("no output file given (-o OUT.png or -o OUT.exr)");
    });
  }
  if (done) return *done;

  // Every rank loads the whole scene and keeps its brick (reading only the brick's part of the
  // file is a later step: docs/distributed.md).
  Scene brick;
  std::vector<int> order;
  std::size_t totalSplats = 0;
  if (const int code = phase(world, [&] {
        checkImagePath(flags.output);
        cli::checkStatsPath(flags.stats);
        const Scene scene = loadSceneWithFlags(flags);
        totalSplats = scene.splats.size();
        const BrickSplit split = splitBricks(scene.splats, world.size);
        order = brickOrder(split, scene.camera);
        brick = sceneOfSplats(scene, split.bricks[std::size_t(world.rank)].splats);
      }))
    return code;

  RenderOptions options = cli::renderOptionsFrom(flags, TargetFormat::Rgba32f);
  RenderResult result;
  RankStats mine;
  if (const int code = phase(world, [&] {
        // A test seam for the fault path (tests/app/mpi/): this rank fails as a bad brick would.
        if (const char* fail = std::getenv("PSPLAT_MPI_FAIL_RANK"); fail && std::atoi(fail) == world.rank)
          throw Error("PSPLAT_MPI_FAIL_RANK=" + std::string(fail) + " made this rank fail before rendering");
        auto ctx = Context::create(contextOptions);
        result = renderScene(*ctx, brick, options);
        if (cli::reportValidation(*ctx, "render"))
          throw Error("Vulkan validation reported messages on rank " + std::to_string(world.rank));
      }))
    return code;
  mine.renderMs = result.renderMs;
  mine.splats = double(brick.splats.size());
  std::snprintf(mine.device, sizeof mine.device, "%s", result.device.c_str());

  const int width = int(result.image.width), height = int(result.image.height);
  const Composite composite = result.settings.composite;
  CompositeOutcome composited;
  if (const int code = phase(world, [&] {
        composited = composite == Composite::Xray ? compositeSum(result.image.rgba, width, height)
                                                  : compositeOrdered(result.image.rgba, width, height, order);
      }))
    return code;
  mine.compositeMs = composited.ms;
  mine.bytesSent = double(composited.bytesSent);

  std::vector<RankStats> all(std::size_t(world.size));
  MPI_Gather(&mine, int(sizeof(RankStats)), MPI_BYTE, all.data(), int(sizeof(RankStats)), MPI_BYTE, 0, MPI_COMM_WORLD);
  return phase(world, [&] {
    if (world.rank != 0) return;
    ImageData image;
    image.width = result.image.width;
    image.height = result.image.height;
    image.format = TargetFormat::Rgba32f;
    image.rgba = std::move(composited.rgba);
    writeImage(flags.output, image);
    if (flags.stats.empty()) return;
    nlohmann::json ranks = nlohmann::json::array();
    double maxComposite = 0.0, maxRender = 0.0, bytes = 0.0;
    for (int r = 0; r < world.size; ++r) {
      const RankStats& s = all[std::size_t(r)];
      ranks.push_back({{"rank", r}, {"device", s.device}, {"splats", std::size_t(s.splats)}, {"render_ms", s.renderMs},
                       {"composite_ms", s.compositeMs}, {"bytes_sent", std::int64_t(s.bytesSent)}});
      maxComposite = std::max(maxComposite, s.compositeMs);
      maxRender = std::max(maxRender, s.renderMs);
      bytes += s.bytesSent;
    }
    const nlohmann::json stats = {
        {"scene", brick.name},
        {"ranks", world.size},
        {"width", width},
        {"height", height},
        {"splats_input", totalSplats},
        {"composite", toString(composite)},
        {"compositing", composite == Composite::Xray ? "MPI_Reduce MPI_SUM of float RGBA"
                                                     : "IceT ICET_COMPOSITE_MODE_BLEND, ICET_ORDERED_COMPOSITE"},
        {"brick_order", order},
        {"render_ms_max", maxRender},
        {"composite_ms_max", maxComposite},
        {"bytes_sent_total", std::int64_t(bytes)},
        {"per_rank", ranks},
    };
    writeTextFile(flags.stats, stats.dump(2) + "\n");
  });
}

}  // namespace psplat::mpi

// The work a frame of the modelled splat hardware does, counted per stage and per tile
// (`psplat hw SCENE --counters FILE.json`, docs/hwmodel.md "Work counters"): splats set up,
// (splat, tile) pairs, fragments generated, shaded, blended and killed by early termination,
// bytes fetched per stage from documented record sizes, and the fragments per tile (load
// imbalance); the fragment stream per tile for cycle simulators (`--trace`); and a first-order
// time and energy estimate from a per-operation cost table (`--cost-table`).
//
// One definition of a fragment per policy:
// - raster policies: a (pixel, splat) pair whose pixel centre the rasteriser's coverage holds
//   (core/raster_rules.h, inside the image): what the GPU's fragment shader is invoked for.
//   Every generated fragment is shaded; the blended ones are those the fragment stage did not
//   discard (u < 1).
// - the compute policy: a (pixel, bin-list entry) pair, as the compute backend's tile pass
//   hands every entry of a bin's list to every pixel of the bin (render --stats'
//   pixel_evaluations); early termination (`under`) skips the rest of a pixel's list
//   (skipped_evaluations); the others are shaded; the blended ones are those the pixel's
//   coverage holds, the fragment stage kept and the pixel accumulated.
// In both, fragments_generated = fragments_shaded + fragments_killed_et.
//
// Early termination is decided by the policy's simulation, not here: it reports what it
// killed (simulateCompute's ComputeCounters::skippedEvaluations today) through
// CountInputs::killedEt, so a new early-termination knob changes the decision and the count
// follows.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/compute_shared.h"
#include "hwmodel/splat_unit.h"

namespace psplat::hw {

// The byte size of each record a stage fetches (docs/hwmodel.md's table).
struct RecordBytes {
  int splat = 32;      // the vertex stage's input, gpu::GpuSplat (position, radius, colour, alpha)
  int shape = 48;      // and an ellipsoid's gpu::GpuShape
  int sortIndex = 4;   // the splat index carried with each sort key
  int tileEntry = 4;   // a (splat, tile) pair's or a bin-list entry's splat index
  int setupRecord = 32;  // the set-up a tile's rasteriser reads per splat (compute_shared.h's TileSplat)
};

struct WorkCounterOptions {
  int tileSize = 16;       // the per-tile statistics' tiles, in pixels (GSCore's and 3DGS's 16x16)
  int sortKeyBits = 64;    // the draw order's key: the float64 depth's bits (core/draw_order.h)
  int radixDigitBits = 8;  // the sort's passes: an LSD radix sort reads every key once per digit
  bool compute = false;    // the compute policy's fragments (above)
  std::uint32_t binWidth = PSPLAT_BIN_WIDTH;  // compute: the bins' shape, PSPLAT_BIN_PIXELS pixels
  int histogramBins = 16;
  RecordBytes bytes;
};

// What the policy's simulation reports, beside the draw list.
struct CountInputs {
  std::uint64_t fragmentsBlended = 0;  // SimulationResult::modelFragments
  std::uint64_t killedEt = 0;          // what early termination killed, in the policy's fragments
};

struct StageBytes {
  std::uint64_t vertex = 0, sort = 0, binning = 0, fragment = 0, blend = 0;
  std::uint64_t total() const { return vertex + sort + binning + fragment + blend; }
};

struct TileStatistics {
  int tileSize = 16;
  std::uint32_t tilesX = 0, tilesY = 0;
  std::vector<std::uint64_t> fragments;  // fragments_generated per tile, row by row
  double mean = 0.0;                     // over every tile of the image
  std::uint64_t max = 0;
  // histogram[i] tiles with fragments in [edges[i], edges[i + 1]) (the last bin closed).
  std::vector<std::uint64_t> edges, histogram;
};

struct WorkCounters {
  bool compute = false;
  std::uint64_t splatsSetUp = 0, tilePairs = 0;
  std::uint64_t fragmentsGenerated = 0, fragmentsShaded = 0, fragmentsBlended = 0, fragmentsKilledEt = 0;
  std::uint64_t binEntries = 0;  // compute: the bins' list entries (render --stats' tile_entries)
  int sortKeyBits = 64, sortPasses = 8;
  StageBytes bytes;
  TileStatistics perTile;
};

// Count the work of drawing `list` with `config` (its formats, table format, sub-pixel bits and
// point size) under `options`. Throws Error for a tile size outside 1..4096 or a bin width the
// compute backend lacks.
WorkCounters countWork(const DrawList& list, const SplatUnitConfig& config, const WorkCounterOptions& options,
                       const CountInputs& inputs);

// The fragment stream of one tile, in the order the rasteriser emits it: splats in draw order,
// each one's covered pixels row by row. alpha is the fragment stage's output (negative:
// discarded).
struct TraceFragment {
  std::uint32_t x, y, drawIndex, splat;  // drawIndex into list.items, splat into scene.splats
  float alpha;
};
// Calls `tile(tx, ty, fragments)` for every tile holding a fragment, row by row.
void traceFragments(const DrawList& list, KernelType kernel, const SplatUnitConfig& config, int tileSize,
                    const std::function<void(std::uint32_t, std::uint32_t, const std::vector<TraceFragment>&)>& tile);

// A per-operation cost: time in nanoseconds and energy in picojoules.
struct OperationCost {
  double ns = 0.0, pj = 0.0;
};
struct CostTable {
  OperationCost setup, sortKey, alphaEval, blend, compare, byteFetched;
  std::string source;  // where the numbers come from
};
// The default table (docs/hwmodel.md says where its numbers come from).
CostTable defaultCostTable();

struct CostEstimate {
  // Operation counts: set-ups, sort-key passes (keys x passes), alpha evaluations (shaded
  // fragments), blends, compares (one coverage or termination test per generated fragment),
  // bytes fetched.
  std::uint64_t setups = 0, sortKeys = 0, alphaEvals = 0, blends = 0, compares = 0, bytes = 0;
  double timeNs = 0.0, energyPj = 0.0;
};
CostEstimate estimateCost(const WorkCounters& counters, const CostTable& table);

}  // namespace psplat::hw

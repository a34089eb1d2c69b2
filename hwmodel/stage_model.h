// What the model's stages do with the stage knobs (hwmodel/stage_knobs.h), not part of the
// model's interface: the vertex stage's set-up stored in the set-up format, the fragment
// stage's table or function for the alpha evaluation, and the depth-key sort's order.
#pragma once

#include <cstdint>
#include <vector>

#include "hwmodel/splat_unit.h"

namespace psplat::hw {

// Every set-up value the rasterizer and the fragment stage read (not alphaScale, whose format
// is --attenuation-format's), rounded to nearest even in `format`, sign apart: a sphere's depth,
// centre, k, radius and sprite half-size, and with `ellipsoid` the conic and whitened axes too.
void storeSetup(f32::SplatSetup& setup, const NumberFormat& format, bool ellipsoid = true);

// The fragment stage's frame and table for config.knobs.alphaEval: the table's entries (the
// default: config.lutEntries), the u^2 table of a piecewise-linear evaluation, or none for the
// exact footprint; each entry rounded as modelTable rounds.
void modelAlphaStage(const DrawList& list, KernelType kernel, const SplatUnitConfig& config, FrameConstants& frame,
                     std::vector<float>& table);

// The footprint's value at u < 1 for an alpha evaluation other than the table.
float evaluateFootprint(const FrameConstants& frame, const std::vector<float>& table, float u);

// The splats at list positions `positions`, in the order an N-bit linear depth key sorts them:
// the key is floor((d - dmin) / (dmax - dmin) * 2^N) over their own depth range, clamped to
// 2^N - 1; `over` draws greater keys first, equal keys in input order (a stable radix sort over
// the scene's splats), and `under` draws exactly that order reversed (smaller keys first, equal
// keys in reverse input order), as the engine's 64-bit order does. xray, which does not sort, and
// the 64-bit key keep `positions` as they are.
std::vector<std::uint32_t> depthKeyOrder(const DrawList& list, const std::vector<std::uint32_t>& positions, int bits);

// The model's order of each tile's splats under the sort knobs (tiles: the draw list's order per
// tile); empty when it is the draw list's.
std::vector<std::vector<std::uint32_t>> modelTileOrders(const DrawList& list, const StageKnobs& knobs,
                                                        const std::vector<std::vector<std::uint32_t>>& tiles);

}  // namespace psplat::hw

// The work counters' files (`psplat hw --counters, --tile-heatmap, --trace, --cost-table`,
// docs/hwmodel.md "Work counters"): the counters as JSON, the fragments per tile as a picture
// with its colour scale and numbers, the fragment stream per tile as text, and the cost table
// read from JSON with its first-order estimate.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "hwmodel/work_counters.h"

namespace psplat {

// The `--counters` document: every counter, the record sizes the bytes come from, per_tile.
nlohmann::json countersJson(const hw::WorkCounters& counters, const hw::RecordBytes& bytes);

// Fragments per tile, one cell a tile, on a colour scale from 0 to the largest count, with the
// scale's numbers, the mean and the max. Throws Error when the file cannot be written.
void writeTileHeatmap(const std::string& path, const hw::TileStatistics& tiles, const std::string& title);

// The fragment stream per tile (docs/hwmodel.md gives the format). Throws Error when the file
// cannot be written.
void writeTrace(const std::string& path, const hw::DrawList& list, KernelType kernel, const hw::SplatUnitConfig& config,
                int tileSize, const std::string& sceneName, const std::string& policy);

// A cost table: the default with the operations `path` names replaced. Its form:
// {"setup": {"ns": 1, "pj": 90}, "sort_key": ..., "alpha_eval": ..., "blend": ..., "compare": ...,
//  "byte_fetched": ..., "source": "..."}. Throws Error naming the file, the field and the value
// for anything else.
hw::CostTable readCostTable(const std::string& path);

// The estimate and the table it came from.
nlohmann::json costJson(const hw::CostEstimate& estimate, const hw::CostTable& table);

}  // namespace psplat

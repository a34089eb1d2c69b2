#include "app/counters_output.h"

#include "app/cairo_png.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <cairo.h>

#include "core/atomic_file.h"
#include "model/error.h"

namespace psplat {

nlohmann::json countersJson(const hw::WorkCounters& c, const hw::RecordBytes& b) {
  const hw::TileStatistics& t = c.perTile;
  nlohmann::json histogram = nlohmann::json::array();
  for (std::size_t i = 0; i < t.histogram.size(); ++i)
    histogram.push_back({{"from", t.edges[i]}, {"to", t.edges[i + 1]}, {"tiles", t.histogram[i]}});
  nlohmann::json j = {
      {"policy_fragments", c.compute ? "pixel x bin-list entry (compute backend)" : "covered pixel x splat (rasteriser)"},
      {"splats_set_up", c.splatsSetUp},
      {"tile_pairs", c.tilePairs},
      {"fragments_generated", c.fragmentsGenerated},
      {"fragments_shaded", c.fragmentsShaded},
      {"fragments_blended", c.fragmentsBlended},
      {"fragments_killed_et", c.fragmentsKilledEt},
      {"sort_key_bits", c.sortKeyBits},
      {"sort_passes", c.sortPasses},
      {"bytes_fetched",
       {{"vertex", c.bytes.vertex}, {"sort", c.bytes.sort}, {"binning", c.bytes.binning},
        {"fragment", c.bytes.fragment}, {"blend", c.bytes.blend}, {"total", c.bytes.total()}}},
      {"record_bytes",
       {{"splat", b.splat}, {"shape", b.shape}, {"sort_index", b.sortIndex}, {"tile_entry", b.tileEntry},
        {"setup_record", b.setupRecord}}},
      {"per_tile",
       {{"tile_size", t.tileSize}, {"tiles_x", t.tilesX}, {"tiles_y", t.tilesY}, {"mean", t.mean}, {"max", t.max},
        {"histogram", histogram}}},
  };
  if (c.compute) {
    j["bin_entries"] = c.binEntries;
    // The compute backend's own names (render --stats), equal to the two above.
    j["pixel_evaluations"] = c.fragmentsGenerated;
    j["skipped_evaluations"] = c.fragmentsKilledEt;
  }
  return j;
}

namespace {

// A perceptual ramp (dark blue, purple, orange, pale yellow) at t in [0, 1].
void ramp(double t, double rgb[3]) {
  static const double stops[5][3] = {{0.05, 0.03, 0.2}, {0.35, 0.1, 0.5}, {0.75, 0.2, 0.35}, {0.98, 0.55, 0.1}, {0.99, 0.95, 0.6}};
  t = std::clamp(t, 0.0, 1.0) * 4.0;
  const int i = std::min(3, int(t));
  const double f = t - i;
  for (int c = 0; c < 3; ++c) rgb[c] = stops[i][c] + (stops[i + 1][c] - stops[i][c]) * f;
}

void text(cairo_t* cr, double x, double y, const std::string& s, double alignX, double size) {
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_move_to(cr, x - alignX * e.width - e.x_bearing, y - 0.5 * e.height - e.y_bearing);
  cairo_show_text(cr, s.c_str());
}

}  // namespace

void writeTileHeatmap(const std::string& path, const hw::TileStatistics& t, const std::string& title) {
  if (t.tilesX == 0 || t.tilesY == 0) throw Error(path + ": the image has no tiles to draw");
  const int cell = std::clamp(int(720 / std::max(t.tilesX, t.tilesY)), 1, 32);
  const int mapW = cell * int(t.tilesX), mapH = cell * int(t.tilesY);
  const int left = 20, top = 50, scaleW = 24, width = left + mapW + 30 + scaleW + 110;
  const int height = std::max(top + mapH + 40, top + 260);
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  const double top0 = double(std::max<std::uint64_t>(t.max, 1));
  double rgb[3];
  for (std::uint32_t ty = 0; ty < t.tilesY; ++ty)
    for (std::uint32_t tx = 0; tx < t.tilesX; ++tx) {
      ramp(double(t.fragments[std::size_t(ty) * t.tilesX + tx]) / top0, rgb);
      cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
      cairo_rectangle(cr, left + tx * cell, top + ty * cell, cell, cell);
      cairo_fill(cr);
    }
  // The scale: a bar from 0 (bottom) to max (top) with five numbers.
  const int sx = left + mapW + 30, sh = std::max(mapH, 200);
  for (int y = 0; y < sh; ++y) {
    ramp(1.0 - double(y) / (sh - 1), rgb);
    cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
    cairo_rectangle(cr, sx, top + y, scaleW, 1);
    cairo_fill(cr);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, sx + 0.5, top + 0.5, scaleW, sh);
  cairo_stroke(cr);
  for (int i = 0; i <= 4; ++i) {
    const double y = top + sh - 1 - (sh - 1) * i / 4.0;
    char label[32];
    std::snprintf(label, sizeof label, "%.0f", top0 * i / 4.0);
    cairo_move_to(cr, sx + scaleW, y), cairo_line_to(cr, sx + scaleW + 5, y), cairo_stroke(cr);
    text(cr, sx + scaleW + 8, y, label, 0.0, 12);
  }
  char line[256];
  std::snprintf(line, sizeof line, "%s: fragments per %dx%d tile, mean %.1f, max %llu", title.c_str(), t.tileSize,
                t.tileSize, t.mean, static_cast<unsigned long long>(t.max));
  text(cr, left, 24, line, 0.0, 14);
  cairo_destroy(cr);
  writeSurfacePng(surface, path);
}

void writeTrace(const std::string& path, const hw::DrawList& list, KernelType kernel, const hw::SplatUnitConfig& config,
                int tileSize, const std::string& sceneName, const std::string& policy) {
  writeFileAtomically(path, [&](const std::string& temporary) {
    std::FILE* out = std::fopen(temporary.c_str(), "w");
    if (!out) throw Error(path + ": cannot be written");
    std::fprintf(out, "# psplat trace 1: scene %s, %dx%d, tile %d, policy %s, %zu splats in draw order\n",
                 sceneName.c_str(), int(list.frame.view.width), int(list.frame.view.height), tileSize, policy.c_str(),
                 list.items.size());
    std::fprintf(out, "# tile TX TY FRAGMENTS, then per fragment: X Y DRAW_INDEX SPLAT ALPHA (-1: discarded)\n");
    hw::traceFragments(list, kernel, config, tileSize,
                       [&](std::uint32_t tx, std::uint32_t ty, const std::vector<hw::TraceFragment>& fragments) {
                         std::fprintf(out, "tile %u %u %zu\n", tx, ty, fragments.size());
                         for (const hw::TraceFragment& f : fragments)
                           std::fprintf(out, "%u %u %u %u %.9g\n", f.x, f.y, f.drawIndex, f.splat, double(f.alpha));
                       });
    const bool failed = std::ferror(out) != 0;
    if (std::fclose(out) != 0 || failed) throw Error(path + ": cannot be written");
  });
}

hw::CostTable readCostTable(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::exception& e) {
    throw Error(path + ": not JSON (" + e.what() + ")");
  }
  if (!j.is_object()) throw Error(path + ": a cost table is a JSON object of operations");
  hw::CostTable t = hw::defaultCostTable();
  t.source = path;
  const std::pair<const char*, hw::OperationCost*> ops[] = {{"setup", &t.setup},         {"sort_key", &t.sortKey},
                                                             {"alpha_eval", &t.alphaEval}, {"blend", &t.blend},
                                                             {"compare", &t.compare},     {"byte_fetched", &t.byteFetched}};
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (it.key() == "source") {
      if (!it->is_string()) throw Error(path + ": \"source\" is " + it->dump() + "; it must be a string");
      t.source = it->get<std::string>();
      continue;
    }
    hw::OperationCost* op = nullptr;
    for (const auto& [name, cost] : ops)
      if (it.key() == name) op = cost;
    if (!op)
      throw Error(path + ": \"" + it.key() +
                  "\" is not an operation; the table's are setup, sort_key, alpha_eval, blend, compare, byte_fetched");
    if (!it->is_object()) throw Error(path + ": \"" + it.key() + "\" is " + it->dump() + "; it must be {\"ns\": N, \"pj\": N}");
    for (auto f = it->begin(); f != it->end(); ++f) {
      const std::string field = it.key() + "." + f.key();
      if (f.key() != "ns" && f.key() != "pj") throw Error(path + ": \"" + field + "\" is not a field; an operation has ns and pj");
      if (!f->is_number() || !(f->get<double>() >= 0.0) || !std::isfinite(f->get<double>()))
        throw Error(path + ": \"" + field + "\" is " + f->dump() + "; it must be a number at least 0");
      (f.key() == "ns" ? op->ns : op->pj) = f->get<double>();
    }
  }
  return t;
}

nlohmann::json costJson(const hw::CostEstimate& e, const hw::CostTable& t) {
  auto op = [](const hw::OperationCost& c) { return nlohmann::json{{"ns", c.ns}, {"pj", c.pj}}; };
  return {{"time_ns", e.timeNs},
          {"energy_pj", e.energyPj},
          {"operations",
           {{"setup", e.setups}, {"sort_key", e.sortKeys}, {"alpha_eval", e.alphaEvals}, {"blend", e.blends},
            {"compare", e.compares}, {"byte_fetched", e.bytes}}},
          {"table",
           {{"setup", op(t.setup)}, {"sort_key", op(t.sortKey)}, {"alpha_eval", op(t.alphaEval)}, {"blend", op(t.blend)},
            {"compare", op(t.compare)}, {"byte_fetched", op(t.byteFetched)}, {"source", t.source}}}};
}

}  // namespace psplat

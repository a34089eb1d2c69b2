#include "app/plot.h"

#include "app/cairo_png.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <cairo.h>

#include "core/atomic_file.h"
#include <psplat/scene.h>
#include "model/error.h"

namespace psplat {
namespace {

struct LogAxis {
  double lo, hi;  // decades, log10
  double at(double v, double from, double to) const { return from + (std::log10(v) - lo) / (hi - lo) * (to - from); }
};

LogAxis axisFor(const std::vector<double>& values) {
  double lo = *std::min_element(values.begin(), values.end()), hi = *std::max_element(values.begin(), values.end());
  double a = std::floor(std::log10(lo) * 2.0) / 2.0, b = std::ceil(std::log10(hi) * 2.0) / 2.0;  // half decades
  if (b - a < 1.0) a -= 0.5, b += 0.5;
  return {a, b};
}

std::string tickText(double v) {
  char text[32];
  if (v >= 1e-2 && v < 1e5) std::snprintf(text, sizeof text, "%.3g", v);
  else std::snprintf(text, sizeof text, "%.2g", v);
  return text;
}

void text(cairo_t* cr, double x, double y, const std::string& s, double alignX, double alignY, double size) {
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_move_to(cr, x - alignX * e.width - e.x_bearing, y - alignY * e.height - e.y_bearing);
  cairo_show_text(cr, s.c_str());
}

void marker(cairo_t* cr, double x, double y, int series, bool filled) {
  cairo_new_path(cr);
  if (series == 0) cairo_arc(cr, x, y, 4.5, 0, 2 * M_PI);
  else cairo_rectangle(cr, x - 4.5, y - 4.5, 9, 9);
  if (filled) cairo_fill_preserve(cr);
  cairo_stroke(cr);
}

}  // namespace

void writeScatterPlot(const std::string& path, const std::vector<PlotPoint>& all, const PlotSpec& spec) {
  std::vector<PlotPoint> points;
  for (const PlotPoint& p : all)
    if (p.x > 0.0 && p.y > 0.0 && std::isfinite(p.x) && std::isfinite(p.y)) points.push_back(p);
  if (points.empty()) throw Error(path + ": nothing to plot: no row has a positive, finite cost and error");
  std::vector<double> xs, ys;
  for (const PlotPoint& p : points) xs.push_back(p.x), ys.push_back(p.y);
  const LogAxis ax = axisFor(xs), ay = axisFor(ys);

  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, spec.width, spec.height);
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  const double left = 90, right = spec.width - 30, top = 50, bottom = spec.height - 70;
  auto px = [&](double v) { return ax.at(v, left, right); };
  auto py = [&](double v) { return ay.at(v, bottom, top); };

  // Grid and ticks at every half decade.
  cairo_set_line_width(cr, 1.0);
  for (double d = ax.lo; d <= ax.hi + 1e-9; d += 0.5) {
    const double v = std::pow(10.0, d), x = px(v);
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_move_to(cr, x, top), cairo_line_to(cr, x, bottom), cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, x, bottom + 8, tickText(v), 0.5, 0.0, 12);
  }
  for (double d = ay.lo; d <= ay.hi + 1e-9; d += 0.5) {
    const double v = std::pow(10.0, d), y = py(v);
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_move_to(cr, left, y), cairo_line_to(cr, right, y), cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, left - 8, y, tickText(v), 1.0, 0.5, 12);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_rectangle(cr, left, top, right - left, bottom - top);
  cairo_stroke(cr);
  text(cr, 0.5 * (left + right), spec.height - 22, spec.xLabel, 0.5, 0.5, 14);
  cairo_save(cr);
  cairo_translate(cr, 22, 0.5 * (top + bottom));
  cairo_rotate(cr, -M_PI / 2);
  text(cr, 0, 0, spec.yLabel, 0.5, 0.5, 14);
  cairo_restore(cr);
  text(cr, 0.5 * (left + right), 24, spec.title, 0.5, 0.5, 16);

  // The front, joined in cost order, then every point, then the front's labels.
  std::vector<PlotPoint> front;
  for (const PlotPoint& p : points)
    if (p.highlighted) front.push_back(p);
  std::sort(front.begin(), front.end(), [](const PlotPoint& a, const PlotPoint& b) { return a.x < b.x; });
  cairo_set_source_rgb(cr, 0.85, 0.2, 0.1);
  cairo_set_line_width(cr, 2.0);
  for (std::size_t i = 0; i < front.size(); ++i)
    i == 0 ? cairo_move_to(cr, px(front[i].x), py(front[i].y)) : cairo_line_to(cr, px(front[i].x), py(front[i].y));
  if (front.size() > 1) cairo_stroke(cr);
  cairo_new_path(cr);
  cairo_set_line_width(cr, 1.5);
  for (const PlotPoint& p : points) {
    if (p.highlighted) cairo_set_source_rgb(cr, 0.85, 0.2, 0.1);
    else cairo_set_source_rgb(cr, 0.2, 0.35, 0.7);
    marker(cr, px(p.x), py(p.y), p.series, p.highlighted);
  }
  // Labels beside their points, moved down or up a line at a time until they overlap no other.
  cairo_set_source_rgb(cr, 0.3, 0.1, 0.05);
  cairo_set_font_size(cr, 11);
  struct Box {
    double x0, y0, x1, y1;
  };
  std::vector<Box> placed;
  for (const PlotPoint& p : front) {
    cairo_text_extents_t e;
    cairo_text_extents(cr, p.label.c_str(), &e);
    const double x = std::min(px(p.x) + 8, right - e.width - 4);
    for (int attempt = 0; attempt < 40; ++attempt) {
      const double shift = (attempt % 2 ? 1 : -1) * 14.0 * ((attempt + 1) / 2);
      const double y = py(p.y) - 4 + shift;
      const Box b{x, y - e.height, x + e.width, y};
      const bool clear = std::none_of(placed.begin(), placed.end(), [&](const Box& o) {
        return b.x0 < o.x1 && o.x0 < b.x1 && b.y0 < o.y1 + 2 && o.y0 < b.y1 + 2;
      });
      if (!clear && attempt < 39) continue;
      text(cr, x, y, p.label, 0.0, 1.0, 11);
      placed.push_back(b);
      break;
    }
  }

  // Legend.
  double ly = top + 14;
  auto legend = [&](int series, bool filled, const std::string& name, double r, double g, double b) {
    if (name.empty()) return;
    cairo_set_source_rgb(cr, r, g, b);
    marker(cr, right - 190, ly, series, filled);
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, right - 176, ly, name, 0.0, 0.5, 12);
    ly += 20;
  };
  const bool used[2] = {std::any_of(points.begin(), points.end(), [](const PlotPoint& p) { return p.series == 0; }),
                        std::any_of(points.begin(), points.end(), [](const PlotPoint& p) { return p.series == 1; })};
  legend(0, true, spec.frontName, 0.85, 0.2, 0.1);
  if (used[0]) legend(0, false, spec.seriesNames[0], 0.2, 0.35, 0.7);
  if (used[1]) legend(1, false, spec.seriesNames[1], 0.2, 0.35, 0.7);

  cairo_destroy(cr);
  writeSurfacePng(surface, path);
}

}  // namespace psplat

// A scatter plot as a PNG a person can read: log-scaled axes with ticks, units and a title, one
// marker per point, the Pareto front drawn and its points labelled, and a legend. Drawn with
// cairo (Debian's libcairo2) and its toy text API (any sans-serif font fontconfig finds).
#pragma once

#include <string>
#include <vector>

namespace psplat {

struct PlotPoint {
  double x = 0.0, y = 0.0;  // both > 0 (log axes); points that are not are left out, and counted
  std::string label;
  bool highlighted = false;  // on the Pareto front: drawn filled, joined and labelled
  int series = 0;            // 0 or 1: two marker styles (e.g. device rows and model rows)
};

struct PlotSpec {
  std::string title, xLabel, yLabel;
  std::string seriesNames[2] = {"", ""};
  std::string frontName = "Pareto front";
  int width = 960, height = 640;
};

// Throws Error when the file cannot be written (written to a temporary name, then renamed).
void writeScatterPlot(const std::string& path, const std::vector<PlotPoint>& points, const PlotSpec& spec);

}  // namespace psplat

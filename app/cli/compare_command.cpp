// psplat compare A B: A against the reference B (docs/cli.md, docs/ci.md). Exit 0 when no pixel
// differs by more than --tolerance, 1 when some do, 2 for a usage error or images that cannot
// be compared (unreadable, different sizes or channels): a CI gate can tell the three apart.
#include <cmath>
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "app/cli/command_line.h"
#include "app/cli/commands.h"
#include "app/compare.h"
#include "app/image_io.h"
#include "model/error.h"

namespace psplat::cli {
namespace {

// JSON has no infinity: a PSNR of identical images is written as null.
nlohmann::json finite(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json toJson(const std::string& a, const std::string& b, const ImageComparison& c, double tolerance,
                      const std::string& diff) {
  nlohmann::json channels = nlohmann::json::array();
  for (std::size_t i = 0; i < c.channels.size(); ++i) {
    const metrics::ChannelErrors& e = c.difference.channels[i];
    channels.push_back({{"name", c.channels[i]}, {"rmse", e.rmse}, {"max", finite(e.maxAbs)}, {"mean", finite(e.meanAbs)},
                        {"psnr_db", finite(e.psnrDb)}});
  }
  const metrics::ImageErrors& all = c.difference.all;
  const metrics::Rect& box = c.difference.beyondBox;
  nlohmann::json j = {
      {"image", a},
      {"reference", b},
      {"width", c.width},
      {"height", c.height},
      {"values", c.unpremultiplied ? "unpremultiplied" : "as stored"},
      {"channels", channels},
      {"all", {{"rmse", all.rmse}, {"max", finite(all.maxAbs)}, {"psnr_db", finite(all.psnrDb)}}},
      {"tolerance", tolerance},
      {"pixels", std::uint64_t(c.width) * c.height},
      {"pixels_beyond", c.difference.pixelsBeyond},
      {"beyond_box", c.difference.pixelsBeyond ? nlohmann::json{box.x0, box.y0, box.x1, box.y1} : nlohmann::json(nullptr)},
      {"within_tolerance", c.withinTolerance()},
  };
  if (!diff.empty()) j["diff"] = diff;
  return j;
}

void printText(const std::string& a, const std::string& b, const ImageComparison& c, double tolerance) {
  std::printf("%s against %s: %ux%u, values %s\n", a.c_str(), b.c_str(), c.width, c.height,
              c.unpremultiplied ? "unpremultiplied" : "as stored");
  std::printf("  %-8s %12s %12s %12s %10s\n", "channel", "rmse", "max", "mean", "psnr_db");
  auto row = [](const std::string& name, double rmse, double max, double mean, double psnr) {
    char meanText[32] = "", psnrText[32] = "inf";
    if (!std::isnan(mean)) std::snprintf(meanText, sizeof meanText, "%.6g", mean);
    if (std::isfinite(psnr)) std::snprintf(psnrText, sizeof psnrText, "%.2f", psnr);
    std::printf("  %-8s %12.6g %12.6g %12s %10s\n", name.c_str(), rmse, max, meanText, psnrText);
  };
  for (std::size_t i = 0; i < c.channels.size(); ++i) {
    const metrics::ChannelErrors& e = c.difference.channels[i];
    row(c.channels[i], e.rmse, e.maxAbs, e.meanAbs, e.psnrDb);
  }
  row("all", c.difference.all.rmse, c.difference.all.maxAbs, NAN, c.difference.all.psnrDb);
  const std::uint64_t pixels = std::uint64_t(c.width) * c.height;
  if (c.withinTolerance()) {
    std::printf("within tolerance %g: no pixel of %llu differs by more\n", tolerance, (unsigned long long)pixels);
  } else {
    const metrics::Rect& box = c.difference.beyondBox;
    std::printf("beyond tolerance %g: %zu of %llu pixels, in x %d-%d, y %d-%d\n", tolerance, c.difference.pixelsBeyond,
                (unsigned long long)pixels, box.x0, box.x1 - 1, box.y0, box.y1 - 1);
  }
}

}  // namespace

int runCompare(int argc, char** argv) {
  std::string image, reference, diff;
  double tolerance = 0.0, diffScale = 0.0;
  bool json = false, unpremultiplyValues = false;
  Command command("compare", "usage: psplat compare IMAGE REFERENCE [--tolerance T] [--diff OUT.png] [--json]",
                  "Compares IMAGE with REFERENCE (PNG or OpenEXR, the same size and channels) channel by channel:\n"
                  "rmse, max, mean absolute difference and PSNR (peak 1), and the pixels where some channel\n"
                  "differs by more than the tolerance. Exit 0 within the tolerance, 1 beyond it, 2 for a usage\n"
                  "error or images that cannot be compared.");
  addPositional(command.app(), "IMAGE", "the image to check (.png or .exr)", image);
  addPositional(command.app(), "REFERENCE", "the image it should match, e.g. a golden image", reference);
  addValueOption(command.app(), "--tolerance", "T",
                 "largest difference of any channel a pixel may have (default 0: the same values)", [&](const std::string& v) {
                   std::size_t used = 0;
                   try {
                     tolerance = std::stod(v, &used);
                   } catch (const std::exception&) {
                     used = 0;
                   }
                   if (used != v.size() || !(tolerance >= 0.0) || !std::isfinite(tolerance))
                     throw Error("--tolerance takes a number of at least 0, not \"" + v + "\"");
                 });
  addValueOption(command.app(), "--diff", "OUT.png",
                 "write each pixel's largest channel difference on a colour scale (black 0, yellow the scale)",
                 [&](const std::string& v) { diff = v; });
  addValueOption(command.app(), "--diff-scale", "D", "the difference drawn yellow in --diff (default: the largest)",
                 [&](const std::string& v) {
                   std::size_t used = 0;
                   try {
                     diffScale = std::stod(v, &used);
                   } catch (const std::exception&) {
                     used = 0;
                   }
                   if (used != v.size() || !(diffScale > 0.0) || !std::isfinite(diffScale))
                     throw Error("--diff-scale takes a number above 0, not \"" + v + "\"");
                 });
  addSwitch(command.app(), "--unpremultiply",
            "compare straight colour (colour / alpha) of premultiplied images (EXR) instead of the stored values",
            unpremultiplyValues);
  addSwitch(command.app(), "--json", "print the measures as JSON on stdout instead of a table", json);
  if (const auto done = command.parse(argc, argv, [&] {
        if (image.empty() || reference.empty()) throw UsageError("compare needs two images, IMAGE and REFERENCE");
        if (!diff.empty() && diff.size() >= 4 && diff.substr(diff.size() - 4) != ".png")
          throw UsageError("--diff writes a PNG; give it a .png name, not \"" + diff + "\"");
      }))
    return *done;

  try {
    if (!diff.empty()) checkImagePath(diff);
    const ImageComparison c = compareImageFiles(image, reference, {tolerance, unpremultiplyValues});
    if (!diff.empty()) writePng(diff, differencePicture(c, diffScale));
    if (json)
      std::printf("%s\n", toJson(image, reference, c, tolerance, diff).dump(2).c_str());
    else
      printText(image, reference, c, tolerance);
    return c.withinTolerance() ? 0 : 1;
  } catch (const Error& e) {
    std::fprintf(stderr, "psplat compare: %s\n", e.what());
    return 2;
  }
}

}  // namespace psplat::cli

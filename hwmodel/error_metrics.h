// How far the model's image lies from the float64 reference, and the per-pixel error image.
#pragma once

#include <string>

#include "hwmodel/splat_unit.h"
#include "model/error.h"

namespace psplat::hw {

struct ErrorMetrics {
  double maxAbsError = 0.0;  // over every channel of every pixel, premultiplied values
  double rmsError = 0.0;
  double psnrDb = 0.0;       // 20 log10(1 / rms), peak 1; +inf when the images agree
  std::size_t vanishedSplats = 0;
  // From a pass that stopped at a tile past a bound (SplatUnitConfig::stopReference): the maximum
  // is that of the tiles drawn, a lower bound of the whole image's, past the bound; the rms and
  // PSNR are unknown (NaN).
  bool partial = false;
  // Error in units of one step of an 8-bit output (1/255), as advise's tolerance reads it.
  double maxErrorLsb8() const { return maxAbsError * 255.0; }
};

ErrorMetrics measureError(const SimulationResult& result);
// The error of a pass that stopped early (SimulationResult::stopped), as far as it is known.
ErrorMetrics stoppedError(double stoppedAtLsb8);
// The same from the decoded model image, the reference image and the number of vanished splats.
ErrorMetrics measureError(const std::vector<double>& model, const std::vector<double>& reference,
                          std::size_t vanishedSplats);

// Write model - reference as float32 RGBA OpenEXR (the signed error of each channel).
// Throws Error when the file cannot be written.
void writeErrorExr(const std::string& path, const SimulationResult& result);

}  // namespace psplat::hw

// Built-in scenes that are generated rather than read: named by a scene file's
// "generator": {"type": NAME, ...} or by NAME alone on the command line.
#pragma once

#include <string>
#include <vector>

#include "scenes/json_fields.h"
#include <psplat/scene.h>

namespace psplat {

// Names accepted by runGenerator, for help texts and messages.
std::vector<std::string> generatorNames();
bool isGeneratorName(const std::string& name);

// Fill scene.splats from the generator object `spec` (its "type" picks the generator) and set
// the generator's own camera, image and kernel defaults, which explicit scene fields override.
void runGenerator(const JsonFields& spec, Scene& scene);

// The paper's Fig. 7: a columns x rows sheet of splats in the y = 0 plane, alternate
// square x square blocks red and white, seen from a low camera running to the horizon.
struct CheckerboardParams {
  std::uint32_t columns = 498;  // along x, away from the camera
  std::uint32_t rows = 398;     // along z
  std::uint32_t square = 10;    // squares are square x square samples
  float alpha = 1.0f;
};
void generateCheckerboard(const CheckerboardParams& params, Scene& scene);

}  // namespace psplat

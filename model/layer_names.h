// The names of the layers (core/layers.h defines them): which an output asks for, as the
// command line (--layers) and scene files (render.layers) spell them.
#pragma once

#include <string>

namespace psplat {

// Which layers an output asks for (--layers depth,normal,id; render.layers).
struct LayerSet {
  bool depth = false, normal = false, id = false;
  bool any() const { return depth || normal || id; }
  bool operator==(const LayerSet&) const = default;
};
// "depth,normal,id", any of them, in any order, each once; throws Error naming `what` (the
// option or field) and the value for an unknown or repeated name, or an empty list.
LayerSet parseLayers(const std::string& list, const std::string& what);
std::string toString(const LayerSet& layers);  // "depth,normal,id" as given to parseLayers

}  // namespace psplat

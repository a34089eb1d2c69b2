// Data files that become splats: volumes, height fields, point sets, glTF (scenes/loaders/).
// A scene file names one as "source": {"file": PATH, ...}; the command line may name the file
// itself.
#pragma once

#include <string>

#include "scenes/json_fields.h"
#include <psplat/scene.h>

namespace psplat {

// True when `path`'s extension belongs to a data format psplat loads.
bool isDataFile(const std::string& path);

// Fill scene.splats (and, where the source implies them, spacing, kernel and a framing camera)
// from a "source" object of a scene file. `baseDir` resolves relative paths.
void loadSource(const JsonFields& source, Scene& scene, const std::string& baseDir);

// The same for a data file named on its own, with every option at its default.
void loadDataFile(const std::string& path, Scene& scene);

}  // namespace psplat

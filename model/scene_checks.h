// What the scene model's users who take names and files from people need: parsing the enums'
// names and validating a scene. Both throw psplat::Error with one sentence. Internal to psplat's
// libraries and application (the public header, psplat/scene.h, holds the types only).
#pragma once

#include <string>

#include <psplat/scene.h>

#include "model/error.h"

namespace psplat {

// Parse a user-given name; throw Error naming `what` (e.g. "--kernel") and the value.
KernelType parseKernelType(const std::string& name, const std::string& what);
AAMode parseAAMode(const std::string& name, const std::string& what);
Composite parseComposite(const std::string& name, const std::string& what);
FootprintMode parseFootprintMode(const std::string& name, const std::string& what);
Backend parseBackend(const std::string& name, const std::string& what);
// perspective or orthographic; fisheye and equirectangular are refused by name (not drawn yet).
Projection parseProjection(const std::string& name, const std::string& what);

// Throw Error unless the scene can be rendered: finite camera and splats, non-degenerate view,
// positive sizes. `origin` names the file or built-in for the message.
void validateScene(const Scene& scene, const std::string& origin);

}  // namespace psplat

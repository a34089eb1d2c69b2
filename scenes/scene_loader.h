// Turning what a user names into a Scene: a built-in generator name ("checkerboard"), a JSON
// scene file (docs/scene-format.md), or a data file that a loader in scenes/ understands.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include <psplat/scene.h>

namespace psplat {

// Load and validate. Throws Error with one sentence naming the file, field and value.
Scene loadScene(const std::string& nameOrPath);

// Parse a scene document. `origin` names it in messages; relative file names inside it are
// resolved against `baseDir`.
Scene parseSceneJson(const nlohmann::json& document, const std::string& origin, const std::string& baseDir);

// The direction a framing camera looks along and its up vector (unit, orthogonal): +z with +y up
// unless the data say otherwise (a volume with an anatomical orientation is seen from anterior,
// superior up: docs/scene-format.md#camera).
struct FramingView {
  glm::dvec3 forward{0.0, 0.0, 1.0};
  glm::dvec3 up{0.0, 1.0, 0.0};
};

// Place the camera so the splats' bounding sphere fills the view: used when a scene gives no
// camera. Splats far outside the others (scenes/robust_extent.h) are left out of the bounding
// box; returns how many were, for the caller's warning (frameSplats itself warns of nothing).
std::size_t frameSplats(Scene& scene, const FramingView& view = {});

// The warning for `count` of the scene's splats left out of the framing, naming `origin`.
std::string framingWarning(const Scene& scene, std::size_t count, const std::string& origin);

}  // namespace psplat

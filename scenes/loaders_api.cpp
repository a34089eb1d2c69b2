// The loaders' public facade (psplat/loaders.h) over scenes/scene_loader.h: psplat::Error and
// the standard library's exceptions become a Status; nothing is thrown out of these calls.
#include <psplat/loaders.h>

#include <new>

#include <nlohmann/json.hpp>

#include "model/error.h"
#include "scenes/generators.h"
#include "scenes/scene_loader.h"

namespace psplat::loaders {
namespace {

// The exception being handled, as a Status.
Status currentStatus() {
  try {
    throw;
  } catch (const Error& e) {
    return {e.kind() == Error::Kind::HostMemory ? StatusCode::OutOfHostMemory : StatusCode::InvalidArgument, e.what()};
  } catch (const std::bad_alloc&) {
    return {StatusCode::OutOfHostMemory, "psplat ran out of host memory while loading the scene"};
  } catch (const std::exception& e) {
    return {StatusCode::InvalidArgument, std::string("psplat failed to load the scene: ") + e.what()};
  } catch (...) {
    return {StatusCode::InvalidArgument, "psplat failed to load the scene with an exception that is not a std::exception"};
  }
}

}  // namespace

Result<Scene> loadScene(const std::string& nameOrPath) {
  try {
    return psplat::loadScene(nameOrPath);
  } catch (...) {
    return currentStatus();
  }
}

Result<Scene> parseScene(const std::string& json, const std::string& origin, const std::string& baseDir) {
  try {
    nlohmann::json document;
    try {
      document = nlohmann::json::parse(json);
    } catch (const nlohmann::json::parse_error& e) {
      return Status(StatusCode::InvalidArgument, origin + ": is not valid JSON (at byte " + std::to_string(e.byte) + ")");
    }
    return psplat::parseSceneJson(document, origin, baseDir);
  } catch (...) {
    return currentStatus();
  }
}

std::vector<std::string> builtInScenes() {
  try {
    return generatorNames();
  } catch (...) {
    return {};
  }
}

}  // namespace psplat::loaders

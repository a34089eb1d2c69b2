// Whether the data file a scene file in scenes/ reads is there, for the tests of the data scenes.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

namespace psplat::test {

// The data file that scenes/`sceneFile` reads (its source.file, relative to scenes/) when it is
// not there; empty when it is or the scene reads none. Tests of the data scenes skip naming it:
// head_ct.json and terrain.json read Debian packages' files (./setup.sh --data),
// confocal_nuclei.json the shared data beside the repository.
inline std::string missingSceneData(const std::string& sceneFile) {
  const std::filesystem::path scenes = std::filesystem::path(PSPLAT_SOURCE_DIR) / "scenes";
  std::ifstream in(scenes / sceneFile);
  const nlohmann::json document = nlohmann::json::parse(in, nullptr, false);
  if (!document.is_object() || !document.contains("source") || !document["source"].contains("file")) return "";
  std::filesystem::path file = document["source"]["file"].get<std::string>();
  if (file.is_relative()) file = scenes / file;
  return std::filesystem::exists(file) ? "" : file.lexically_normal().string();
}

}  // namespace psplat::test

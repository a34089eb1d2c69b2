// Small glTF documents written by the loader tests: base64 data: URIs, a document with one
// buffer, one buffer view and the given accessors and primitive, and a .glb around a document.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace psplat::test {

inline std::string base64(const std::string& in) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < in.size(); i += 3) {
    std::uint32_t n = std::uint32_t(std::uint8_t(in[i])) << 16;
    if (i + 1 < in.size()) n |= std::uint32_t(std::uint8_t(in[i + 1])) << 8;
    if (i + 2 < in.size()) n |= std::uint8_t(in[i + 2]);
    out += table[(n >> 18) & 63];
    out += table[(n >> 12) & 63];
    out += i + 1 < in.size() ? table[(n >> 6) & 63] : '=';
    out += i + 2 < in.size() ? table[n & 63] : '=';
  }
  return out;
}

inline std::string dataUri(const std::string& bytes) { return "data:application/octet-stream;base64," + base64(bytes); }

// A glTF document with one buffer holding `bytes`, one buffer view over all of it, the given
// accessors, one mesh of `primitive` and one node (translated by 10 in x) drawing it.
inline nlohmann::json document(const std::string& bytes, const std::vector<nlohmann::json>& accessors,
                               const nlohmann::json& primitive) {
  return {{"asset", {{"version", "2.0"}}},
          {"buffers", {{{"byteLength", bytes.size()}, {"uri", dataUri(bytes)}}}},
          {"bufferViews", {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", bytes.size()}}}},
          {"accessors", accessors},
          {"meshes", {{{"primitives", {primitive}}}}},
          {"nodes", {{{"mesh", 0}, {"translation", {10.0, 0.0, 0.0}}}}},
          {"scenes", {{{"nodes", {0}}}}},
          {"scene", 0}};
}

inline nlohmann::json accessor(std::size_t offset, std::size_t count, const char* type, int componentType,
                               bool normalized = false, int bufferView = 0) {
  return {{"bufferView", bufferView}, {"byteOffset", offset}, {"count", count}, {"type", type},
          {"componentType", componentType}, {"normalized", normalized}};
}

// A .glb of `doc` (its JSON chunk padded with spaces) and `bin` as its BIN chunk (padded with zeros).
inline std::string glb(const nlohmann::json& doc, std::string bin) {
  std::string text = doc.dump();
  while (text.size() % 4) text += ' ';
  while (bin.size() % 4) bin += '\0';
  auto u32 = [](std::uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
  return "glTF" + u32(2) + u32(std::uint32_t(12 + 8 + text.size() + 8 + bin.size())) + u32(std::uint32_t(text.size())) +
         "JSON" + text + u32(std::uint32_t(bin.size())) + std::string("BIN\0", 4) + bin;
}

}  // namespace psplat::test

#include "scenes/loaders/gltf_files.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include "model/error.h"

namespace psplat {
namespace {

using nlohmann::json;

// An image set aside: tinygltf sees this URI, which the file callbacks say is never there.
constexpr const char* kSetAside = "psplat-set-aside-image:";

// The JSON of a .gltf or a .glb (its first chunk); empty when there is none to find. Sets
// `glbVersion` to the .glb header's version (0 for a .gltf).
std::string gltfJsonText(const std::uint8_t* data, std::size_t size, std::uint32_t& glbVersion) {
  glbVersion = 0;
  if (size < 4 || std::memcmp(data, "glTF", 4) != 0) return std::string(reinterpret_cast<const char*>(data), size);
  if (size < 20) return "";
  std::uint32_t length = 0;
  std::memcpy(&glbVersion, data + 4, 4);
  std::memcpy(&length, data + 12, 4);
  if (glbVersion == 1) return "";  // KHR_binary_glTF: glTF 1.0, told by the version alone
  if (std::memcmp(data + 16, "JSON", 4) != 0 || length > size - 20) return "";
  return std::string(reinterpret_cast<const char*>(data + 20), length);
}

bool names(const json& doc, const char* key, const std::string& name) {
  if (!doc.contains(key) || !doc[key].is_array()) return false;
  for (const auto& v : doc[key])
    if (v.is_string() && v.get<std::string>() == name) return true;
  return false;
}

// glTF 1.0 files and compressed geometry psplat does not decode, which tinygltf would refuse
// with a message that does not say why, or load as an empty scene.
void refuseUnreadable(const json& doc, std::uint32_t glbVersion, const std::string& origin) {
  const std::string version1 = origin + ": is glTF 1.0; psplat reads glTF 2.0";
  if (glbVersion == 1) throw Error(version1 + " (its .glb header has version 1)");
  // glTF 1.0: asset.version "1.0" (or "1.0.x"); without an asset, its dictionaries keyed by id
  // where 2.0 has arrays, or a scene named by a string.
  const auto asset = doc.find("asset");
  if (asset != doc.end() && asset->is_object() && asset->contains("version") && (*asset)["version"].is_string()) {
    const std::string version = (*asset)["version"].get<std::string>();
    if (version == "1" || version.rfind("1.", 0) == 0) throw Error(version1 + " (asset.version is \"" + version + "\")");
  } else {
    for (const char* key : {"accessors", "buffers", "bufferViews", "meshes", "nodes", "scenes", "materials"})
      if (doc.contains(key) && doc[key].is_object())
        throw Error(version1 + " (it has no asset.version, and its \"" + key + "\" is an object keyed by name)");
    if (doc.contains("scene") && doc["scene"].is_string())
      throw Error(version1 + " (it has no asset.version, and its \"scene\" is a name)");
  }
  // Compressed geometry: refused by name where the file needs it (extensionsRequired, or a
  // compressed primitive with an accessor that has no uncompressed bufferView to fall back on).
  const std::string notDecoded = ", which psplat does not decode; export the file without it";
  for (const char* name : {"KHR_draco_mesh_compression", "EXT_meshopt_compression"})
    if (names(doc, "extensionsRequired", name)) throw Error(origin + ": uses " + name + notDecoded);
  if (!doc.contains("meshes") || !doc["meshes"].is_array()) return;
  const json* accessors = doc.contains("accessors") && doc["accessors"].is_array() ? &doc["accessors"] : nullptr;
  const auto lacksData = [&](const json& index) {
    if (!index.is_number_integer() || !accessors) return false;
    const long long i = index.get<long long>();
    return i >= 0 && std::size_t(i) < accessors->size() && (*accessors)[std::size_t(i)].is_object() &&
           !(*accessors)[std::size_t(i)].contains("bufferView");
  };
  for (const auto& mesh : doc["meshes"]) {
    if (!mesh.is_object() || !mesh.contains("primitives") || !mesh["primitives"].is_array()) continue;
    for (const auto& p : mesh["primitives"]) {
      if (!p.is_object() || !p.contains("extensions") || !p["extensions"].is_object() ||
          !p["extensions"].contains("KHR_draco_mesh_compression"))
        continue;
      bool missing = p.contains("indices") && lacksData(p["indices"]);
      if (p.contains("attributes") && p["attributes"].is_object())
        for (const auto& a : p["attributes"].items()) missing = missing || lacksData(a.value());
      if (missing) throw Error(origin + ": uses KHR_draco_mesh_compression" + notDecoded);
    }
  }
}

// A URI's scheme ("http"), empty for a relative reference. One letter is a Windows drive.
std::string schemeOf(const std::string& uri) {
  if (uri.rfind("//", 0) == 0) return "//";
  const std::size_t colon = uri.find(':');
  if (colon == std::string::npos || colon < 2) return "";
  for (std::size_t i = 0; i < colon; ++i)
    if (!(std::isalnum(static_cast<unsigned char>(uri[i])) || uri[i] == '+' || uri[i] == '-' || uri[i] == '.'))
      return "";
  std::string s = uri.substr(0, colon);
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool isNetwork(const std::string& scheme) {
  return scheme == "//" || scheme == "http" || scheme == "https" || scheme == "ftp" || scheme == "ftps";
}

std::string percentDecoded(const std::string& uri) {
  std::string out;
  for (std::size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit(static_cast<unsigned char>(uri[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(uri[i + 2]))) {
      out += char(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += uri[i];
    }
  }
  return out;
}

// The media type and encoding of a data: URI ("application/octet-stream;base64"), and the number
// of bytes its base64 text decodes to, as tinygltf's decoder counts them.
std::string dataHeader(const std::string& uri) {
  const std::size_t comma = uri.find(',');
  return comma == std::string::npos ? uri.substr(5) : uri.substr(5, comma - 5);
}
std::size_t dataBytes(const std::string& uri) {
  const std::size_t comma = uri.find(',');
  if (comma == std::string::npos) return 0;
  std::size_t n = 0;
  for (std::size_t i = comma + 1; i < uri.size(); ++i, ++n)
    if (!(std::isalnum(static_cast<unsigned char>(uri[i])) || uri[i] == '+' || uri[i] == '/')) break;
  return n * 3 / 4;
}

std::string quoted(const std::string& uri) {
  return "\"" + (uri.size() > 120 ? uri.substr(0, 120) + "..." : uri) + "\"";
}

std::string joined(const std::string& baseDir, const std::string& relative) {
  return baseDir.empty() ? relative : (std::filesystem::path(baseDir) / relative).string();
}

// Bytes in the file at `path`; -1: not there, -2: there but not readable.
long long fileBytes(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return -1;
  std::ifstream in(path, std::ios::binary);
  const auto size = std::filesystem::file_size(path, ec);
  return in && !ec ? static_cast<long long>(size) : -2;
}

// Buffers: refused as the header says; byteLength raised to the bytes there where it is less.
bool prepareBuffers(json& doc, const std::string& origin, const std::string& baseDir, bool glb) {
  if (!doc.contains("buffers") || !doc["buffers"].is_array()) return false;
  bool changed = false;
  for (std::size_t i = 0; i < doc["buffers"].size(); ++i) {
    json& b = doc["buffers"][i];
    if (!glb && b.is_object() && !b.contains("uri"))  // tinygltf: two lines, the last "File not found : "
      throw Error(origin + ": buffer " + std::to_string(i) + " has no uri; only a .glb's buffer (its BIN chunk) may have none");
    if (!b.is_object() || !b.contains("uri") || !b["uri"].is_string() || !b.contains("byteLength") ||
        !b["byteLength"].is_number_unsigned())
      continue;  // tinygltf names what is missing; no uri in a .glb: the BIN chunk
    const std::string uri = b["uri"].get<std::string>();
    const std::size_t byteLength = b["byteLength"].get<std::size_t>();
    const std::string at = origin + ": buffer " + std::to_string(i);
    const std::string scheme = schemeOf(uri);
    long long bytes = 0;
    std::string holder;
    if (scheme == "data") {
      const std::string header = dataHeader(uri);
      if (header != "application/octet-stream;base64" && header != "application/gltf-buffer;base64")
        throw Error(at + "'s data: URI is not base64 application/octet-stream or application/gltf-buffer (it begins " +
                    quoted("data:" + header + ",") + ")");
      bytes = static_cast<long long>(dataBytes(uri));
      holder = "'s data: URI";
    } else if (isNetwork(scheme)) {
      throw Error(at + " needs the network (its uri is " + quoted(uri) +
                  "); psplat reads only files beside the glTF file and data: URIs");
    } else if (!scheme.empty()) {
      throw Error(at + "'s uri " + quoted(uri) + " has the scheme \"" + scheme +
                  ":\", which psplat does not read; it reads files beside the glTF file and data: URIs");
    } else {
      const std::string path = joined(baseDir, percentDecoded(uri));
      bytes = fileBytes(path);
      holder = "'s file " + quoted(uri);
      if (bytes == -1) throw Error(at + holder + " is not there (psplat looked for " + path + ")");
      if (bytes == -2) throw Error(at + holder + " cannot be read (" + path + ")");
    }
    if (bytes == 0) throw Error(at + holder + " holds no bytes");
    if (std::size_t(bytes) < byteLength)
      throw Error(at + holder + " holds " + std::to_string(bytes) + " bytes, fewer than its byteLength of " +
                  std::to_string(byteLength));
    if (std::size_t(bytes) > byteLength) b["byteLength"] = std::size_t(bytes), changed = true;
  }
  return changed;
}

// Images: those tinygltf would refuse the file for, or cannot have, set aside with the reason.
bool prepareImages(json& doc, const std::string& baseDir, std::map<int, std::string>& problems) {
  if (!doc.contains("images") || !doc["images"].is_array()) return false;
  const auto member = [](const json& array, const json& index) -> const json* {
    if (!index.is_number_unsigned() || !array.is_array() || index.get<std::size_t>() >= array.size()) return nullptr;
    const json& o = array[index.get<std::size_t>()];
    return o.is_object() ? &o : nullptr;
  };
  const auto size = [](const json& o, const char* key) {
    return o.contains(key) && o[key].is_number_unsigned() ? o[key].get<std::size_t>() : std::size_t(0);
  };
  bool changed = false;
  for (std::size_t i = 0; i < doc["images"].size(); ++i) {
    json& image = doc["images"][i];
    if (!image.is_object()) continue;
    std::string problem;
    if (image.contains("bufferView") && !image.contains("uri")) {
      // tinygltf reads the view's bytes without checking that they lie inside its buffer.
      const json* view = doc.contains("bufferViews") ? member(doc["bufferViews"], image["bufferView"]) : nullptr;
      const json* buffer = view && view->contains("buffer") && doc.contains("buffers")
                               ? member(doc["buffers"], (*view)["buffer"]) : nullptr;
      if (!buffer || size(*view, "byteOffset") > size(*buffer, "byteLength") ||
          size(*view, "byteLength") > size(*buffer, "byteLength") - size(*view, "byteOffset"))
        problem = "has a buffer view that is not inside its buffer";
    } else if (image.contains("uri") && image["uri"].is_string() && !image.contains("bufferView")) {
      const std::string uri = image["uri"].get<std::string>();
      const std::string scheme = schemeOf(uri);
      if (scheme == "data") {
        const std::string header = dataHeader(uri);
        const std::string type = header.substr(0, header.find(';'));
        static const char* known[] = {"image/jpeg", "image/png", "image/bmp", "image/gif", "application/octet-stream",
                                      "text/plain", "application/gltf-buffer"};
        bool decodable = header.size() > 7 && header.compare(header.size() - 7, 7, ";base64") == 0 && dataBytes(uri) > 0;
        decodable = decodable && std::find(std::begin(known), std::end(known), type) != std::end(known);
        if (type == "image/webp") problem = "is WebP, which psplat does not decode";
        else if (type == "image/ktx2") problem = "is KTX2 (Basis Universal), which psplat does not decode";
        else if (!decodable) problem = "is a data: URI of type " + quoted(header) + ", which psplat does not decode";
      } else if (isNetwork(scheme)) {
        problem = "needs the network (its uri is " + quoted(uri) + ")";
      } else if (!scheme.empty()) {
        problem = "has the uri " + quoted(uri) + ", whose scheme psplat does not read";
      } else {
        const std::string path = joined(baseDir, percentDecoded(uri));
        const long long bytes = fileBytes(path);
        // Kept for the warning only: tinygltf itself goes on without the pixels.
        if (bytes == -1) problems[int(i)] = "is not there (psplat looked for " + path + ")";
        else if (bytes == -2) problems[int(i)] = "cannot be read (" + path + ")";
      }
    }
    if (problem.empty()) continue;
    problems[int(i)] = problem;
    image.erase("bufferView");
    image["uri"] = kSetAside + std::to_string(i);
    changed = true;
  }
  return changed;
}

// Indices with no buffer view (zeros and their sparse values), which tinygltf refuses: handed
// to it as the primitive's extension kIndicesAside instead.
bool prepareIndices(json& doc) {
  if (!doc.contains("meshes") || !doc["meshes"].is_array() || !doc.contains("accessors") || !doc["accessors"].is_array())
    return false;
  bool changed = false;
  for (auto& mesh : doc["meshes"]) {
    if (!mesh.is_object() || !mesh.contains("primitives") || !mesh["primitives"].is_array()) continue;
    for (auto& p : mesh["primitives"]) {
      if (!p.is_object() || !p.contains("indices") || !p["indices"].is_number_unsigned()) continue;
      const std::size_t i = p["indices"].get<std::size_t>();
      if (i >= doc["accessors"].size() || !doc["accessors"][i].is_object() || doc["accessors"][i].contains("bufferView"))
        continue;
      if (!p.contains("extensions") || !p["extensions"].is_object()) p["extensions"] = json::object();
      p["extensions"][kIndicesAside] = {{"accessor", i}};
      p.erase("indices");
      changed = true;
    }
  }
  return changed;
}

// A .glb with its JSON chunk replaced by `text` and the rest (the BIN chunk) as it was.
std::vector<std::uint8_t> rebuiltGlb(const std::uint8_t* data, std::size_t size, std::string text) {
  std::uint32_t version = 0, length = 0, jsonLength = 0;
  std::memcpy(&version, data + 4, 4);
  std::memcpy(&length, data + 8, 4);
  std::memcpy(&jsonLength, data + 12, 4);
  while (text.size() % 4) text += ' ';
  const std::size_t restBegin = 20 + std::size_t(jsonLength), restEnd = std::min<std::size_t>(length, size);
  const std::size_t rest = restEnd > restBegin ? restEnd - restBegin : 0;
  std::vector<std::uint8_t> out(20 + text.size() + rest);
  const std::uint32_t total = std::uint32_t(out.size()), chunk = std::uint32_t(text.size());
  std::memcpy(out.data(), "glTF", 4);
  std::memcpy(out.data() + 4, &version, 4);
  std::memcpy(out.data() + 8, &total, 4);
  std::memcpy(out.data() + 12, &chunk, 4);
  std::memcpy(out.data() + 16, "JSON", 4);
  std::memcpy(out.data() + 20, text.data(), text.size());
  if (rest) std::memcpy(out.data() + 20 + text.size(), data + restBegin, rest);
  return out;
}

// What an image that stb_image could not decode is, from its first bytes.
std::string undecodable(const unsigned char* bytes, int size, const std::string& error) {
  const auto starts = [&](std::size_t at, const char* magic) {
    const std::size_t n = std::strlen(magic);
    return std::size_t(size) >= at + n && std::memcmp(bytes + at, magic, n) == 0;
  };
  if (starts(0, "RIFF") && starts(8, "WEBP")) return "is WebP, which psplat does not decode";
  if (starts(0, "\xABKTX 20\xBB")) return "is KTX2 (Basis Universal), which psplat does not decode";
  if (starts(0, "DDS ")) return "is DDS, which psplat does not decode";
  if (error.find("mismatch") != std::string::npos) return "does not have the width and height its glTF declares";
  return "is in no format psplat decodes (PNG, JPEG, BMP, GIF, TGA, PSD, HDR or PNM)";
}

bool lenientImage(tinygltf::Image* image, const int index, std::string*, std::string* warn, int width, int height,
                  const unsigned char* bytes, int size, void* user) {
  std::string error;
  if (tinygltf::LoadImageData(image, index, &error, warn, width, height, bytes, size, nullptr)) return true;
  static_cast<GltfPrepared*>(user)->imageProblems[index] = undecodable(bytes, size, error);
  image->image.clear();
  return true;
}

bool fileExists(const std::string& path, void* user) {
  return path.find(kSetAside) == std::string::npos && tinygltf::FileExists(path, user);
}

}  // namespace

GltfPrepared prepareGltf(const std::uint8_t* data, std::size_t size, const std::string& origin,
                         const std::string& baseDir) {
  GltfPrepared out;
  std::uint32_t glbVersion = 0;
  const std::string text = gltfJsonText(data, size, glbVersion);
  if (glbVersion == 1) refuseUnreadable(json::object(), glbVersion, origin);
  json doc = json::parse(text, nullptr, false);
  if (!doc.is_object()) return out;  // tinygltf names the JSON error
  refuseUnreadable(doc, glbVersion, origin);
  const bool buffers = prepareBuffers(doc, origin, baseDir, glbVersion != 0);
  const bool images = prepareImages(doc, baseDir, out.imageProblems);
  const bool indices = prepareIndices(doc);
  if (doc.contains("extensionsRequired") && doc["extensionsRequired"].is_array())
    for (const auto& e : doc["extensionsRequired"])
      if (e.is_string() && !names(json{{"k", {"KHR_mesh_quantization", "KHR_gaussian_splatting", "EXT_texture_webp",
                                                "KHR_texture_basisu", "KHR_texture_transform"}}},
                                  "k", e.get<std::string>()))
        out.unknownRequired.push_back(e.get<std::string>());
  if (!buffers && !images && !indices) return out;
  const std::string rewritten = doc.dump();
  if (glbVersion != 0) out.rewritten = rebuiltGlb(data, size, rewritten);
  else out.rewritten.assign(rewritten.begin(), rewritten.end());
  return out;
}

void useLenientImages(tinygltf::TinyGLTF& gltf, GltfPrepared& prepared) {
  gltf.SetImageLoader(&lenientImage, &prepared);
  gltf.SetFsCallbacks({&fileExists, &tinygltf::ExpandFilePath, &tinygltf::ReadWholeFile, &tinygltf::WriteWholeFile, nullptr});
}

bool isSetAside(const std::string& uri) { return uri.rfind(kSetAside, 0) == 0; }

std::string oneSentence(const std::string& tinygltfError) {
  std::string out, line;
  const auto flush = [&] {
    while (!line.empty() && (line.back() == ' ' || line.back() == '.' || line.back() == '\r')) line.pop_back();
    if (line.size() > 160) line = line.substr(0, 160) + "...";
    if (!line.empty()) out += (out.empty() ? "" : "; ") + line;
    line.clear();
  };
  for (char c : tinygltfError) {
    if (c == '\n') flush();
    else line += c;
  }
  flush();
  return out;
}

}  // namespace psplat

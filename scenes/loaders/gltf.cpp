#include "scenes/loaders/gltf.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <optional>
#include <utility>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include "model/ellipsoid.h"
#include "scenes/loaders/mesh_sampling.h"
#include "scenes/loaders/ply.h"
#include "scenes/loaders/raw_data.h"
#include "scenes/robust_extent.h"
#include "model/error.h"

namespace psplat {
namespace {

constexpr const char* kGaussianPrefix = "KHR_gaussian_splatting:";

// One accessor's elements as floats (`components` per element), every byte range checked
// against its buffer view and buffer. Integer data are normalised when the accessor says so.
struct AccessorData {
  std::size_t count = 0;
  int components = 0;
  std::vector<double> values;  // double: exact for every 32-bit index
  float at(std::size_t element, int component) const { return float(index(element, component)); }
  double index(std::size_t element, int component) const {
    return values[element * std::size_t(components) + std::size_t(component)];
  }
};

AccessorData readAccessor(const tinygltf::Model& model, int index, const std::string& origin, const std::string& what) {
  const std::string at = origin + ": " + what;
  if (index < 0 || std::size_t(index) >= model.accessors.size())
    throw Error(at + " names accessor " + std::to_string(index) + ", which does not exist");
  const tinygltf::Accessor& a = model.accessors[std::size_t(index)];
  if (a.sparse.isSparse) throw Error(at + " uses a sparse accessor, which psplat does not read");
  const int componentSize = tinygltf::GetComponentSizeInBytes(std::uint32_t(a.componentType));
  const int components = tinygltf::GetNumComponentsInType(std::uint32_t(a.type));
  if (componentSize <= 0 || components <= 0 || components > 4)
    throw Error(at + " has an accessor of unsupported type or component type");
  AccessorData out;
  out.count = a.count;
  out.components = components;
  const std::size_t elementBytes = std::size_t(componentSize) * std::size_t(components);
  requireMemory(checkedProduct(checkedProduct(a.count, std::size_t(components), origin, what), sizeof(double), origin, what),
                origin, what);
  if (a.bufferView < 0 || std::size_t(a.bufferView) >= model.bufferViews.size())
    throw Error(at + " has an accessor without a valid buffer view");
  const tinygltf::BufferView& view = model.bufferViews[std::size_t(a.bufferView)];
  if (view.buffer < 0 || std::size_t(view.buffer) >= model.buffers.size())
    throw Error(at + " has a buffer view naming buffer " + std::to_string(view.buffer) + ", which does not exist");
  const std::vector<unsigned char>& buffer = model.buffers[std::size_t(view.buffer)].data;
  const std::size_t stride = view.byteStride ? view.byteStride : elementBytes;
  if (stride < elementBytes) throw Error(at + " has a byte stride smaller than its elements");
  if (view.byteOffset > buffer.size() || view.byteLength > buffer.size() - view.byteOffset)
    throw Error(at + " has a buffer view reaching past the end of its buffer (" + std::to_string(buffer.size()) +
                " bytes)");
  if (a.count > 0) {
    const std::size_t span = checkedProduct(a.count - 1, stride, origin, what);
    if (a.byteOffset > view.byteLength || span > view.byteLength - a.byteOffset ||
        elementBytes > view.byteLength - a.byteOffset - span)
      throw Error(at + " has an accessor of " + std::to_string(a.count) + " elements reaching past the end of its " +
                  std::to_string(view.byteLength) + "-byte buffer view");
  }
  out.values.resize(a.count * std::size_t(components));
  const unsigned char* base = buffer.data() + view.byteOffset + a.byteOffset;
  for (std::size_t e = 0; e < a.count; ++e)
    for (int c = 0; c < components; ++c) {
      const unsigned char* p = base + e * stride + std::size_t(c * componentSize);
      double v = 0.0;
      switch (a.componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: { std::int8_t x; std::memcpy(&x, p, 1); v = a.normalized ? std::max(x / 127.0f, -1.0f) : x; break; }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: { std::uint8_t x; std::memcpy(&x, p, 1); v = a.normalized ? x / 255.0f : x; break; }
        case TINYGLTF_COMPONENT_TYPE_SHORT: { std::int16_t x; std::memcpy(&x, p, 2); v = a.normalized ? std::max(x / 32767.0f, -1.0f) : x; break; }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { std::uint16_t x; std::memcpy(&x, p, 2); v = a.normalized ? x / 65535.0f : x; break; }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: { std::uint32_t x; std::memcpy(&x, p, 4); v = x; break; }
        case TINYGLTF_COMPONENT_TYPE_FLOAT: { float x; std::memcpy(&x, p, 4); v = x; break; }
        default: throw Error(at + " has an accessor of component type " + std::to_string(a.componentType) + ", which psplat does not read");
      }
      if (!std::isfinite(v)) throw Error(at + " element " + std::to_string(e) + " is not finite");
      out.values[e * std::size_t(components) + std::size_t(c)] = v;
    }
  return out;
}

glm::dmat4 localMatrix(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) return glm::make_mat4(node.matrix.data());
  glm::dmat4 m(1.0);
  if (node.translation.size() == 3) m = glm::translate(m, glm::make_vec3(node.translation.data()));
  if (node.rotation.size() == 4)
    m *= glm::mat4_cast(glm::dquat(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]));
  if (node.scale.size() == 3) m = glm::scale(m, glm::make_vec3(node.scale.data()));
  return m;
}

struct Loader {
  const tinygltf::Model& model;
  const std::string& origin;
  const GltfParams& params;
  Scene& scene;
  std::vector<SurfaceMesh> surfaces;
  bool gaussian = false;
  std::size_t pointsFirst = 0;
  std::vector<std::pair<std::size_t, SplatShape>> shapes;  // (splat index, ellipsoid) of each Gaussian

  const AccessorData* attribute(const tinygltf::Primitive& p, const std::string& name, AccessorData& storage,
                                const std::string& what) {
    const auto it = p.attributes.find(name);
    if (it == p.attributes.end()) return nullptr;
    storage = readAccessor(model, it->second, origin, what + " " + name);
    return &storage;
  }

  void addPoints(const tinygltf::Primitive& p, const glm::dmat4& m, const std::string& what) {
    AccessorData pos, col, scale, opacity, sh, rot;
    if (!attribute(p, "POSITION", pos, what)) throw Error(origin + ": " + what + " has no POSITION");
    if (pos.components != 3) throw Error(origin + ": " + what + " POSITION is not VEC3");
    const std::string g = kGaussianPrefix;
    const bool isGaussian = p.extensions.count("KHR_gaussian_splatting") || p.attributes.count(g + "SCALE");
    const AccessorData* c = attribute(p, "COLOR_0", col, what);
    const AccessorData *s = nullptr, *o = nullptr, *dc = nullptr, *r = nullptr;
    if (isGaussian) {
      s = attribute(p, g + "SCALE", scale, what);
      o = attribute(p, g + "OPACITY", opacity, what);
      dc = attribute(p, g + "SH_DEGREE_0_COEF_0", sh, what);
      r = attribute(p, g + "ROTATION", rot, what);
      if (!s || !o) throw Error(origin + ": " + what + " uses KHR_gaussian_splatting but lacks SCALE or OPACITY");
      if (r && r->components != 4) throw Error(origin + ": " + what + " " + g + "ROTATION is not VEC4");
      gaussian = true;
    }
    for (const AccessorData* a : {c, s, o, dc, r})
      if (a && a->count != pos.count)
        throw Error(origin + ": " + what + " has attributes of different lengths (" + std::to_string(a->count) +
                    " and " + std::to_string(pos.count) + " POSITION)");
    const glm::dmat3 m3(m);
    std::size_t skipped = 0;
    std::string firstSkipped;
    for (std::size_t e = 0; e < pos.count; ++e) {
      Splat splat;
      splat.position = glm::dvec3(m * glm::dvec4(pos.at(e, 0), pos.at(e, 1), pos.at(e, 2), 1.0));
      if (c) {
        splat.color = glm::clamp(glm::vec3(c->at(e, 0), c->components > 1 ? c->at(e, 1) : c->at(e, 0),
                                           c->components > 2 ? c->at(e, 2) : c->at(e, 0)), 0.0f, 1.0f);
        if (c->components == 4) splat.alpha = std::clamp(c->at(e, 3), 0.0f, 1.0f);
      }
      if (isGaussian) {
        if (dc) splat.color = glm::vec3(glm::clamp(0.5 + kShC0 * glm::dvec3(dc->at(e, 0), dc->at(e, 1), dc->at(e, 2)), 0.0, 1.0));
        splat.alpha = std::clamp(o->at(e, 0), 0.0f, 1.0f);
        // SCALE is linear (standard deviations, as ratified); ROTATION is x, y, z, w. The
        // support, 3 sigma along the rotated axes, is carried through the node transform.
        const glm::dvec3 sigma(s->at(e, 0), s->at(e, std::min(1, s->components - 1)),
                               s->at(e, std::min(2, s->components - 1)));
        glm::dmat3 rotation(1.0);
        std::string bad;
        if (r) {
          const glm::dquat q(r->index(e, 3), r->index(e, 0), r->index(e, 1), r->index(e, 2));
          const double largest = std::max({std::abs(q.w), std::abs(q.x), std::abs(q.y), std::abs(q.z)});
          if (!(largest > 1e-12)) bad = "a zero ROTATION quaternion";
          else rotation = glm::mat3_cast(glm::normalize(q / largest));
        }
        std::optional<SplatShape> shape;
        if (bad.empty()) {
          const glm::dmat3 support = m3 * rotation * glm::dmat3(kGaussianSupportSigmas * sigma.x, 0.0, 0.0, 0.0,
                                                                 kGaussianSupportSigmas * sigma.y, 0.0, 0.0, 0.0,
                                                                 kGaussianSupportSigmas * sigma.z);
          std::string why;
          shape = shapeFromLinearMap(support, &why);
          if (!shape) bad = "a SCALE (" + std::to_string(sigma.x) + ", " + std::to_string(sigma.y) + ", " +
                            std::to_string(sigma.z) + ") whose support through the node transform " + why;
        }
        if (!bad.empty()) {
          if (skipped++ == 0) firstSkipped = "element " + std::to_string(e) + ", has " + bad;
          continue;
        }
        splat.radius = float(largestRadius(*shape));
        shapes.emplace_back(scene.splats.size(), *shape);
      }
      scene.splats.push_back(splat);
    }
    if (skipped == pos.count && skipped > 0)
      throw Error(origin + ": " + what + ": none of its " + std::to_string(pos.count) +
                  " Gaussian records makes a usable Gaussian; the first, " + firstSkipped);
    if (skipped > 0)
      scene.warnings.push_back(origin + ": " + what + ": " + std::to_string(skipped) + " of " +
                               std::to_string(pos.count) + " Gaussian records were skipped; the first, " + firstSkipped);
  }

  void addTriangles(const tinygltf::Primitive& p, const glm::dmat4& m, const std::string& what) {
    AccessorData pos, nor, uv, col, idx;
    if (!attribute(p, "POSITION", pos, what) || pos.components != 3)
      throw Error(origin + ": " + what + " has no VEC3 POSITION");
    SurfaceMesh mesh;
    const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(glm::dmat3(m)));
    for (std::size_t e = 0; e < pos.count; ++e)
      mesh.positions.push_back(glm::dvec3(m * glm::dvec4(pos.at(e, 0), pos.at(e, 1), pos.at(e, 2), 1.0)));
    if (attribute(p, "NORMAL", nor, what) && nor.count == pos.count && nor.components == 3)
      for (std::size_t e = 0; e < nor.count; ++e)
        mesh.normals.push_back(glm::vec3(normalMatrix * glm::dvec3(nor.at(e, 0), nor.at(e, 1), nor.at(e, 2))));
    if (attribute(p, "TEXCOORD_0", uv, what) && uv.count == pos.count && uv.components == 2)
      for (std::size_t e = 0; e < uv.count; ++e) mesh.uvs.push_back({uv.at(e, 0), uv.at(e, 1)});
    if (attribute(p, "COLOR_0", col, what) && col.count == pos.count && col.components >= 3)
      for (std::size_t e = 0; e < col.count; ++e)
        mesh.colors.push_back({col.at(e, 0), col.at(e, 1), col.at(e, 2), col.components == 4 ? col.at(e, 3) : 1.0f});
    std::vector<std::uint32_t> order;
    if (p.indices >= 0) {
      idx = readAccessor(model, p.indices, origin, what + " indices");
      for (std::size_t e = 0; e < idx.count; ++e) {
        const double i = idx.index(e, 0);
        if (!(i >= 0.0 && i < double(pos.count)) || i != std::floor(i))
          throw Error(origin + ": " + what + " index " + std::to_string(e) + " is " + std::to_string(i) +
                      ", outside its " + std::to_string(pos.count) + " vertices");
        order.push_back(std::uint32_t(i));
      }
    } else {
      for (std::size_t e = 0; e < pos.count; ++e) order.push_back(std::uint32_t(e));
    }
    if (p.mode == TINYGLTF_MODE_TRIANGLE_STRIP || p.mode == TINYGLTF_MODE_TRIANGLE_FAN) {
      for (std::size_t e = 2; e < order.size(); ++e) {
        const bool fan = p.mode == TINYGLTF_MODE_TRIANGLE_FAN;
        mesh.indices.push_back(fan ? order[0] : order[e - 2]);
        mesh.indices.push_back(order[e - 1]);
        mesh.indices.push_back(order[e]);
      }
    } else {
      mesh.indices.assign(order.begin(), order.end() - std::ptrdiff_t(order.size() % 3));
    }
    if (p.material >= 0 && std::size_t(p.material) < model.materials.size()) {
      const tinygltf::PbrMetallicRoughness& pbr = model.materials[std::size_t(p.material)].pbrMetallicRoughness;
      if (pbr.baseColorFactor.size() == 4)
        mesh.baseColor = glm::vec4(glm::make_vec4(pbr.baseColorFactor.data()));
      const int t = pbr.baseColorTexture.index;
      if (t >= 0 && std::size_t(t) < model.textures.size() && pbr.baseColorTexture.texCoord == 0) {
        const int source = model.textures[std::size_t(t)].source;
        if (source >= 0 && std::size_t(source) < model.images.size()) {
          const tinygltf::Image& image = model.images[std::size_t(source)];
          if (image.bits == 8 && image.width > 0 && image.height > 0 && image.component >= 1 && image.component <= 4 &&
              image.image.size() >= std::size_t(image.width) * std::size_t(image.height) * std::size_t(image.component))
            mesh.texture = {image.width, image.height, image.component, &image.image};
          else
            scene.warnings.push_back(origin + ": " + what + " base colour texture is not an 8-bit image; it is ignored");
        }
      }
    }
    surfaces.push_back(std::move(mesh));
  }

  void drawMesh(int meshIndex, const glm::dmat4& m) {
    const tinygltf::Mesh& mesh = model.meshes[std::size_t(meshIndex)];
    for (std::size_t i = 0; i < mesh.primitives.size(); ++i) {
      const tinygltf::Primitive& p = mesh.primitives[i];
      const std::string what = "mesh " + std::to_string(meshIndex) + " primitive " + std::to_string(i);
      if (p.mode == TINYGLTF_MODE_POINTS) addPoints(p, m, what);
      else if (p.mode == TINYGLTF_MODE_TRIANGLES || p.mode == TINYGLTF_MODE_TRIANGLE_STRIP ||
               p.mode == TINYGLTF_MODE_TRIANGLE_FAN || p.mode < 0)
        addTriangles(p, m, what);
      else scene.warnings.push_back(origin + ": " + what + " draws lines, which psplat does not splat");
    }
  }

  void visit(int nodeIndex, const glm::dmat4& parent, int depth) {
    if (nodeIndex < 0 || std::size_t(nodeIndex) >= model.nodes.size())
      throw Error(origin + ": glTF names node " + std::to_string(nodeIndex) + ", which does not exist");
    if (depth > 64) throw Error(origin + ": glTF node hierarchy is deeper than 64 (a cycle?)");
    const tinygltf::Node& node = model.nodes[std::size_t(nodeIndex)];
    const glm::dmat4 m = parent * localMatrix(node);
    if (node.mesh >= 0) {
      if (std::size_t(node.mesh) >= model.meshes.size())
        throw Error(origin + ": glTF node " + std::to_string(nodeIndex) + " names a mesh that does not exist");
      drawMesh(node.mesh, m);
    }
    for (int child : node.children) visit(child, m, depth + 1);
  }
};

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

// What tinygltf would refuse with a message that does not say why, or load as an empty scene:
// glTF 1.0 files and compressed geometry psplat does not decode.
void refuseUnreadable(const std::uint8_t* data, std::size_t size, const std::string& origin) {
  std::uint32_t glbVersion = 0;
  const std::string text = gltfJsonText(data, size, glbVersion);
  const std::string version1 = origin + ": is glTF 1.0; psplat reads glTF 2.0";
  if (glbVersion == 1) throw Error(version1 + " (its .glb header has version 1)");
  const nlohmann::json doc = nlohmann::json::parse(text, nullptr, false);
  if (!doc.is_object()) return;  // tinygltf names the JSON error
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
  const char* compressions[] = {"KHR_draco_mesh_compression", "EXT_meshopt_compression"};
  const auto names = [&](const char* key, const char* name) {
    if (!doc.contains(key) || !doc[key].is_array()) return false;
    for (const auto& v : doc[key])
      if (v.is_string() && v.get<std::string>() == name) return true;
    return false;
  };
  const std::string notDecoded = ", which psplat does not decode; export the file without it";
  for (const char* name : compressions)
    if (names("extensionsRequired", name)) throw Error(origin + ": uses " + name + notDecoded);
  if (!doc.contains("meshes") || !doc["meshes"].is_array()) return;
  const nlohmann::json* accessors = doc.contains("accessors") && doc["accessors"].is_array() ? &doc["accessors"] : nullptr;
  const auto lacksData = [&](const nlohmann::json& index) {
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

}  // namespace

void parseGltf(const std::uint8_t* data, std::size_t size, const std::string& origin, const std::string& baseDir,
               const GltfParams& params, Scene& scene) {
  if (size > 0xffffffffu) throw Error(origin + ": is larger than the 4 GiB a glTF file may be");
  refuseUnreadable(data, size, origin);
  tinygltf::TinyGLTF gltf;
  tinygltf::Model model;
  std::string err, warn;
  const bool binary = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
  const bool ok = binary ? gltf.LoadBinaryFromMemory(&model, &err, &warn, data, unsigned(size), baseDir)
                         : gltf.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(data),
                                                    unsigned(size), baseDir);
  if (!ok) {
    while (!err.empty() && (err.back() == '\n' || err.back() == ' ')) err.pop_back();
    throw Error(origin + ": is not a glTF file psplat can read: " + (err.empty() ? warn : err));
  }
  Loader loader{model, origin, params, scene, {}, false, scene.splats.size(), {}};
  const int sceneIndex = model.defaultScene >= 0 ? model.defaultScene : 0;
  if (std::size_t(sceneIndex) < model.scenes.size()) {
    for (int n : model.scenes[std::size_t(sceneIndex)].nodes) loader.visit(n, glm::dmat4(1.0), 0);
  } else if (!model.nodes.empty()) {
    // No scene: the node trees, each from its root (a node that is no other node's child).
    std::vector<bool> child(model.nodes.size(), false);
    for (const tinygltf::Node& node : model.nodes)
      for (int c : node.children)
        if (c >= 0 && std::size_t(c) < child.size()) child[std::size_t(c)] = true;
    bool anyRoot = false;
    for (std::size_t n = 0; n < model.nodes.size(); ++n)
      if (!child[n]) {
        anyRoot = true;
        loader.visit(int(n), glm::dmat4(1.0), 0);
      }
    if (!anyRoot) loader.visit(0, glm::dmat4(1.0), 0);  // every node is a child: a cycle, which visit names
  } else if (!model.meshes.empty()) {
    // Neither a scene nor nodes: every mesh, untransformed, as other viewers draw such a file.
    for (std::size_t m = 0; m < model.meshes.size(); ++m) loader.drawMesh(int(m), glm::dmat4(1.0));
    scene.warnings.push_back(origin + ": has meshes but no scene and no nodes; its " + std::to_string(model.meshes.size()) +
                             (model.meshes.size() == 1 ? " mesh is" : " meshes are") + " drawn untransformed");
  }
  const std::size_t points = scene.splats.size() - loader.pointsFirst;
  std::size_t farPoints = 0;
  if (points > 0)
    for (const bool far : setPointSpacing(scene, loader.pointsFirst, loader.gaussian)) farPoints += far ? 1 : 0;
  if (loader.gaussian) scene.kernel.type = KernelType::Gaussian;
  if (!loader.surfaces.empty())
    sampleSurface(loader.surfaces, params.surfaceSamples, params.seed, params.shading, origin, scene);
  // One shape per splat once any has one: the Gaussians' ellipsoids, spheres for the rest (points
  // without SCALE, surface splats, splats already in the scene), of the kernel radius set above.
  for (const auto& [index, shape] : loader.shapes) {
    addSphereShapes(scene, index);
    scene.shapes.push_back(shape);
  }
  completeShapes(scene);
  if (scene.splats.empty()) scene.warnings.push_back(origin + ": the glTF scene holds no points or triangles to splat");
  // The default camera frames the splats near the others (scenes/robust_extent.h): one warning
  // for those it leaves out, and for the points the spacing estimate left out.
  const std::vector<bool> far = farOutFlags(scene, loader.pointsFirst, scene.splats.size());
  std::size_t farCount = 0, firstFar = far.size();
  for (std::size_t i = far.size(); i-- > 0;)
    if (far[i]) ++farCount, firstFar = i;
  if (farCount > 0 || farPoints > 0) {
    std::string message = origin + ": ";
    if (farCount > 0)
      message += std::to_string(farCount) + " of " + std::to_string(far.size()) +
                 " splats lie far outside the others (more than " + std::to_string(int(kFarOutIqrs)) +
                 " inter-quartile ranges beyond the quartiles); the first is at " +
                 describePosition(scene.splats[loader.pointsFirst + firstFar].position) +
                 ". They are kept, but the default camera frames the others";
    if (farPoints > 0)
      message += std::string(farCount > 0 ? "; " : "") + "the spacing of its " + std::to_string(points) +
                 " points leaves out the " + std::to_string(farPoints) + " that lie far outside the other points";
    scene.warnings.push_back(message);
  }
}

void loadGltf(const std::string& path, const GltfParams& params, Scene& scene) {
  const Bytes bytes = readFileBytes(path);
  parseGltf(bytes.data(), bytes.size(), path, std::filesystem::path(path).parent_path().string(), params, scene);
}

}  // namespace psplat

#include "scenes/loaders/gltf.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <optional>
#include <utility>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <tiny_gltf.h>

#include "model/ellipsoid.h"
#include "model/view_colour.h"
#include "scenes/loaders/gltf_accessor.h"
#include "scenes/loaders/gltf_files.h"
#include "scenes/loaders/mesh_sampling.h"
#include "scenes/loaders/ply.h"
#include "scenes/loaders/raw_data.h"
#include "scenes/loaders/sh_rotation.h"
#include "scenes/robust_extent.h"
#include "model/error.h"

namespace psplat {
namespace {

constexpr const char* kGaussianPrefix = "KHR_gaussian_splatting:";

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
  const GltfPrepared& prepared;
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
    // View-dependent colour: SH_DEGREE_l_COEF_n (VEC3) for every n of each degree l up to the highest.
    std::vector<AccessorData> shData;
    std::uint32_t shDegree = 0;
    if (isGaussian)
      for (std::uint32_t l = 1; l <= kMaxShDegree; ++l) {
        std::vector<AccessorData> degree(2 * l + 1);
        bool all = true;
        for (std::uint32_t n = 0; n <= 2 * l && all; ++n)
          all = attribute(p, g + "SH_DEGREE_" + std::to_string(l) + "_COEF_" + std::to_string(n), degree[n], what);
        if (!all) break;
        for (const AccessorData& a : degree)
          if (a.components != 3 || a.count != pos.count)
            throw Error(origin + ": " + what + " has a spherical-harmonic attribute of degree " + std::to_string(l) +
                        " that is not VEC3 with one element per POSITION");
        shData.insert(shData.end(), degree.begin(), degree.end());
        shDegree = l;
      }
    std::vector<float> shCoefficients;  // Scene::sh's order, for the splats kept
    const std::size_t firstSplat = scene.splats.size();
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
        if (dc) {  // kept unclamped where the harmonics add to it
          const glm::dvec3 base = 0.5 + kShC0 * glm::dvec3(dc->at(e, 0), dc->at(e, 1), dc->at(e, 2));
          splat.color = glm::vec3(shDegree > 0 ? base : glm::clamp(base, 0.0, 1.0));
        }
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
        for (const AccessorData& a : shData)
          for (int channel = 0; channel < 3; ++channel) shCoefficients.push_back(a.at(e, channel));
      }
      scene.splats.push_back(splat);
    }
    if (shDegree > 0) {
      // Seen in world direction d, a splat shows its local colour at R^T d: R, the node's rotation.
      const glm::dmat3 rotation = rotationPart(m3);
      double turn = 0.0;
      for (int i = 0; i < 3; ++i) turn += glm::length(rotation[i] - glm::dmat3(1.0)[i]);
      if (turn > 1e-12) rotateSh(shCoefficients, shDegree, rotation);
      setSh(scene, firstSplat, shDegree, shCoefficients);
    }
    if (skipped == pos.count && skipped > 0)
      throw Error(origin + ": " + what + ": none of its " + std::to_string(pos.count) +
                  " Gaussian records makes a usable Gaussian; the first, " + firstSkipped);
    if (skipped > 0)
      scene.warnings.push_back(origin + ": " + what + ": " + std::to_string(skipped) + " of " +
                               std::to_string(pos.count) + " Gaussian records were skipped; the first, " + firstSkipped);
  }

  // The texture's image: its source, or where it has none the image of an extension that gives
  // one (EXT_texture_webp, KHR_texture_basisu). One psplat cannot use is a warning naming it and
  // why, and the material's base colour stands alone.
  void baseColorTexture(int t, const std::string& what, SurfaceMesh& mesh) {
    if (std::size_t(t) >= model.textures.size()) return;
    const tinygltf::Texture& texture = model.textures[std::size_t(t)];
    int source = texture.source;
    for (const auto& [name, extension] : texture.extensions)
      if (source < 0 && extension.Has("source")) source = extension.Get("source").GetNumberAsInt();
    if (source < 0 || std::size_t(source) >= model.images.size()) return;
    const tinygltf::Image& image = model.images[std::size_t(source)];
    if (image.bits == 8 && image.width > 0 && image.height > 0 && image.component >= 1 && image.component <= 4 &&
        image.image.size() >= std::size_t(image.width) * std::size_t(image.height) * std::size_t(image.component)) {
      mesh.texture = {image.width, image.height, image.component, &image.image};
      return;
    }
    const auto problem = prepared.imageProblems.find(source);
    const std::string why = problem != prepared.imageProblems.end() ? problem->second
                            : image.image.empty()                   ? "could not be read"
                                                                    : "is not an 8-bit image";
    const std::string file = image.uri.empty() || isSetAside(image.uri) ? "" : " (\"" + image.uri + "\")";
    scene.warnings.push_back(origin + ": " + what + ": image " + std::to_string(source) + file +
                             " of its base colour texture " + why + "; the material's base colour is used");
  }

  // KHR_texture_transform (gltfpack dequantises texture coordinates with it): uv' = offset +
  // R(rotation) * (scale * uv), R as the extension's matrix [cos sin; -sin cos].
  static void transformUvs(const tinygltf::ExtensionMap& extensions, std::vector<glm::vec2>& uvs) {
    const auto it = extensions.find("KHR_texture_transform");
    if (it == extensions.end() || !it->second.IsObject()) return;
    const tinygltf::Value& t = it->second;
    const auto pair = [&](const char* key, glm::dvec2 fallback) {
      if (!t.Has(key) || !t.Get(key).IsArray() || t.Get(key).ArrayLen() != 2) return fallback;
      return glm::dvec2(t.Get(key).Get(0).GetNumberAsDouble(), t.Get(key).Get(1).GetNumberAsDouble());
    };
    const glm::dvec2 offset = pair("offset", {0.0, 0.0}), scale = pair("scale", {1.0, 1.0});
    const double r = t.Has("rotation") && t.Get("rotation").IsNumber() ? t.Get("rotation").GetNumberAsDouble() : 0.0;
    for (glm::vec2& uv : uvs) {
      const glm::dvec2 s = scale * glm::dvec2(uv);
      uv = glm::vec2(offset + glm::dvec2(std::cos(r) * s.x + std::sin(r) * s.y, -std::sin(r) * s.x + std::cos(r) * s.y));
    }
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
    int indices = p.indices;
    if (const auto aside = p.extensions.find(kIndicesAside); aside != p.extensions.end())
      indices = aside->second.Get("accessor").GetNumberAsInt();
    if (indices >= 0) {
      idx = readAccessor(model, indices, origin, what + " indices");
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
      if (pbr.baseColorTexture.index >= 0 && pbr.baseColorTexture.texCoord == 0) {
        baseColorTexture(pbr.baseColorTexture.index, what, mesh);
        transformUvs(pbr.baseColorTexture.extensions, mesh.uvs);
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

}  // namespace

void parseGltf(const std::uint8_t* data, std::size_t size, const std::string& origin, const std::string& baseDir,
               const GltfParams& params, Scene& scene) {
  if (size > 0xffffffffu) throw Error(origin + ": is larger than the 4 GiB a glTF file may be");
  GltfPrepared prepared = prepareGltf(data, size, origin, baseDir);
  if (!prepared.rewritten.empty()) data = prepared.rewritten.data(), size = prepared.rewritten.size();
  tinygltf::TinyGLTF gltf;
  useLenientImages(gltf, prepared);
  tinygltf::Model model;
  std::string err, warn;
  const bool binary = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
  const bool ok = binary ? gltf.LoadBinaryFromMemory(&model, &err, &warn, data, unsigned(size), baseDir)
                         : gltf.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(data),
                                                    unsigned(size), baseDir);
  if (!ok) throw Error(origin + ": is not a glTF file psplat can read: " + oneSentence(err.empty() ? warn : err));
  for (const std::string& e : prepared.unknownRequired)
    scene.warnings.push_back(origin + ": requires the extension " + e + ", which psplat does not implement; it is drawn without it");
  Loader loader{model, origin, params, prepared, scene, {}, false, scene.splats.size(), {}};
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
  completeSh(scene);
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

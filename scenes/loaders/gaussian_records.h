// The 3D Gaussian splatting records of the compact splat formats (SPZ, .splat) as psplat splats:
// each record, once decoded to numbers, becomes a splat and its ellipsoid exactly as a 3DGS PLY
// record does (scenes/loaders/ply.h): standard deviations along the axes of a rotation, support
// at 3 sigma, the splat's radius its largest semi-axis, the Gaussian kernel. A record that makes
// no Gaussian is skipped and one warning counts the skipped records and names the first; a file
// whose every record is skipped is an Error.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <psplat/scene.h>

namespace psplat {

// One decoded record.
struct GaussianRecord {
  glm::dvec3 position{0.0};
  glm::dvec3 sigma{1.0};                  // standard deviations along the rotation's axes
  glm::dquat rotation{1.0, 0.0, 0.0, 0.0};  // w, x, y, z; normalised by the sink
  glm::dvec3 color{1.0};                  // straight colour, clamped to [0, 1] by the sink
  double alpha = 1.0;                     // opacity in [0, 1]
};

// Collects a file's records and appends them to a scene at the end.
class GaussianSink {
 public:
  // `origin` names the file in messages; `recordName` what one record is called there ("point").
  // With view-dependent colour of `shDegree` (1 to 3), each record brings its coefficients
  // (model/view_colour.h's shFloatsPerSplat, Scene::sh's order) and its base colour is kept
  // unclamped; without, the colour is clamped to [0, 1].
  GaussianSink(const std::string& origin, std::string recordName, std::size_t expected, std::uint32_t shDegree = 0);

  // Record `index` of the file; skipped (and counted) when it makes no Gaussian.
  void add(std::size_t index, const GaussianRecord& record, const float* sh = nullptr);

  // The splats appended to `scene` (splats already there become spheres), the Gaussian kernel,
  // the spacing from the new splats, and the warnings. Throws Error when every record was skipped.
  void finish(Scene& scene);

 private:
  std::string origin_, recordName_;
  std::vector<Splat> splats_;
  std::vector<SplatShape> shapes_;
  std::vector<std::size_t> recordOf_;
  std::uint32_t shDegree_ = 0;
  std::vector<float> sh_;
  std::size_t records_ = 0, skipped_ = 0;
  std::string firstSkipped_;
};

}  // namespace psplat

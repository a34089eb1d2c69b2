// A sampled scalar field on a regular grid: what NRRD and NIfTI files hold. Sample (i, j, k)
// lies at origin + i*axes[0]*spacing[0] + j*axes[1]*spacing[1] + k*axes[2]*spacing[2]; i varies
// fastest in `samples`. A 2D raster (a height field) has size[2] == 1; a raster of colours has
// `components` == 3 interleaved values per sample.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace psplat {

struct Volume {
  std::string origin;  // file name, for messages
  std::array<std::size_t, 3> size{1, 1, 1};
  std::size_t components = 1;
  glm::dvec3 spacing{1.0};
  glm::dvec3 position{0.0};                                    // world position of sample (0,0,0)
  std::array<glm::dvec3, 3> axes{glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1)};  // unit
  std::vector<float> samples;
  // Whether world space is a patient space (a NRRD `space` such as left-posterior-superior, a
  // NIfTI qform or sform, whose world is right-anterior-superior), and then the unit world
  // directions toward the patient's superior and anterior.
  bool anatomical = false;
  glm::dvec3 superior{0.0, 0.0, 1.0};
  glm::dvec3 anterior{0.0, 1.0, 0.0};

  std::size_t count() const { return size[0] * size[1] * size[2]; }
  std::size_t index(std::size_t i, std::size_t j, std::size_t k) const { return (k * size[1] + j) * size[0] + i; }
  float at(std::size_t i, std::size_t j, std::size_t k) const { return samples[index(i, j, k) * components]; }
  glm::dvec3 world(double i, double j, double k) const {
    return position + axes[0] * (i * spacing.x) + axes[1] * (j * spacing.y) + axes[2] * (k * spacing.z);
  }
};

}  // namespace psplat

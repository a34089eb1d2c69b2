// Points far outside the others: the garbage records of a scan (coordinates near 1e30, say) that
// would otherwise make a framing camera and a spacing estimate describe them instead of the data.
// The rule, one for every loader that derives a camera or a spacing from the data
// (docs/loaders.md, "Data that is a little wrong"):
//
//   S = the largest of the three per-axis inter-quartile ranges of the positions;
//   a point is far out when on any axis it lies more than kFarOutIqrs * S below that axis's first
//   quartile or above its third.
//
// S is the largest range, not each axis's own, so that a flat scan (all z equal: a zero range
// along z) does not make every point off its plane far out. With fewer than kFarOutMinPoints
// points, or S = 0 (more than half of them coincide), no point is far out.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include <psplat/scene.h>

namespace psplat {

constexpr double kFarOutIqrs = 10.0;
constexpr std::size_t kFarOutMinPoints = 16;

// One flag per point: true where the point is far out by the rule above.
std::vector<bool> farOutFlags(const std::vector<glm::dvec3>& points);

// The same for scene.splats[first, end).
std::vector<bool> farOutFlags(const Scene& scene, std::size_t first, std::size_t end);

// "(x, y, z)" and a number with four significant digits, for messages.
std::string describePosition(const glm::dvec3& p);
std::string shortNumber(double v);

// scene.spacing for the splats from `first` on: half the median of their positive radii when
// they carry radii (radius = 2 spacings), else the bounding-box diagonal over sqrt(N), as for N
// points spread over a surface. The kernel radius becomes two spacings. Splats far out by the
// rule above are left out of both estimates; the result flags them, one flag per splat from
// `first` on, for the caller's warning. The PLY and glTF point loaders use it.
std::vector<bool> setPointSpacing(Scene& scene, std::size_t first, bool perSplatRadii);

}  // namespace psplat

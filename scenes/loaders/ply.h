// PLY point sets (ascii, binary_little_endian, binary_big_endian): the vertex element's x y z,
// optional red green blue (uchar or float) and alpha, nx ny nz, and a per-point radius (`radius`,
// or `psz`, a point size taken as a diameter; one that is not a positive number takes the
// scene's kernel radius, and a warning counts them); or the 3D Gaussian splatting layout
// (f_dc_0..2, opacity as a logit, scale_0..2 as logs, rot_0..3), whose anisotropic Gaussians
// become ellipsoids in scene.shapes. Other elements (faces) are skipped. A header line that
// starts with no PLY keyword is read as a comment, with a warning.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <psplat/scene.h>
#include "scenes/robust_extent.h"

namespace psplat {

// Append the file's points to scene.splats (and, for Gaussian splatting, their ellipsoids to
// scene.shapes, splats already in the scene getting spheres). A Gaussian splatting file selects
// the gaussian kernel. Sets scene.spacing from the points' density where no per-point radius is given.
void parsePly(const std::uint8_t* data, std::size_t size, const std::string& origin, Scene& scene);

void loadPly(const std::string& path, Scene& scene);

// The points' spacing comes from setPointSpacing (scenes/robust_extent.h), robust to far-out ones.

// 3D Gaussian splatting: each record's Gaussian, of standard deviations exp(scale_0..2) along the
// axes of the rotation rot_0..rot_3 (w, x, y, z, normalised here; axis-aligned without rot_*),
// becomes an ellipsoid in scene.shapes (support at 3 sigma: psplat's gaussian kernel has
// sigma = radius / 3), and the splat's radius its largest semi-axis. A record whose scales or
// rotation make no Gaussian (not finite, a zero quaternion) or whose colour or opacity is not a
// number is skipped, and one warning counts the skipped records and names the first; a file
// whose every record is skipped is an Error. Colour is 0.5 + C0 * f_dc with C0 = 0.28209479
// (the degree-0 spherical harmonic); opacity is the logistic of the stored logit.
constexpr double kShC0 = 0.28209479177387814;

}  // namespace psplat

// The `.splat` format of web Gaussian-splat viewers: no header, one 32-byte little-endian record
// per Gaussian: position (3 float32), standard deviations along the rotation's axes (3 float32,
// linear, not logs), colour and opacity (4 uint8: straight RGB and alpha over 255), and the
// rotation quaternion w, x, y, z (4 uint8, each (b - 128) / 128, normalised). The coordinates are
// the PLY capture's the file was converted from. Each record becomes an ellipsoid
// (scenes/loaders/gaussian_records.h); the scene takes the Gaussian kernel.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include <psplat/scene.h>

namespace psplat {

constexpr std::size_t kSplatRecordBytes = 32;

void parseSplatFile(const std::uint8_t* data, std::size_t size, const std::string& origin, Scene& scene);
void loadSplatFile(const std::string& path, Scene& scene);

}  // namespace psplat

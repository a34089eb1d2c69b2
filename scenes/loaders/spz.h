// SPZ, the compressed Gaussian-splat format (github.com/nianticlabs/spz, its README's "File
// Format"), read from that public description:
//  - versions 2 and 3: one gzip stream holding a 16-byte header (magic "NGSP", version,
//    point count, SH degree, fractional bits, flags, a reserved byte) and then, attribute by
//    attribute, every point's positions (3 x 24-bit signed fixed point with the header's
//    fractional bits), alphas (uint8 over 255), colours (uint8: (c / 255 - 0.5) / 0.15 is the
//    degree-0 SH coefficient), scales (uint8: c / 16 - 10 is log sigma), rotations (version 2:
//    x, y, z as c / 127.5 - 1, w >= 0 from the unit length; version 3: the "smallest three", a
//    32-bit word of the largest component's index and three 10-bit signed magnitudes over
//    sqrt(2)), and the SH coefficients of degrees 1 and up (int8 around 128, over 128);
//  - version 4: the same header fields in 32 plain bytes (with the stream count and the table
//    of contents' offset), vendor extension records, a table of (compressed, uncompressed) sizes
//    and one zstd stream per attribute.
// Coordinates are read as stored (SPZ's stated convention is right-up-back; `ply_to_spz` keeps a
// PLY capture's own axes). The header's antialiased flag (trained with Mip-Splatting) sets
// Scene::aa to Mip with a warning saying so; a scheme the user chooses wins. The SH coefficients
// of degrees 1 to 3 become the scene's view-dependent colour (Scene::sh); degree 4's are left
// out with a warning. Bad magic, versions, fields, truncated or corrupt streams and point counts
// that do not match the streams' lengths are refused with a sentence naming the file and the
// field; nothing is added to the scene then.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include <psplat/scene.h>

namespace psplat {

void parseSpz(const std::uint8_t* data, std::size_t size, const std::string& origin, Scene& scene);
void loadSpz(const std::string& path, Scene& scene);

}  // namespace psplat

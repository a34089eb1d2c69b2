// Driver defects psplat works around, decided from the device alone: pure functions of the
// device's name, so that they are tested without a device. The engine never prints; a renderer
// lists what it applies (SplatRenderer::workarounds, FrameStats::workarounds) and the program
// says so.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace psplat {

// The name of the lavapipe vector-width workaround in FrameStats::workarounds and in
// `psplat render --stats` (docs/lavapipe.md#vector-widths).
inline constexpr const char* kLavapipeVectorWidthWorkaround = "lavapipe-vector-width-shader-cache";

// The SIMD width llvmpipe compiles for, read from a lavapipe device's name,
// "llvmpipe (LLVM 15.0.6, 128 bits)" -> 128. 0 for any other device, and for a name that starts
// with "llvmpipe" but does not end in ", N bits)" with N of 1 to 5 digits, not 0.
std::uint32_t llvmpipeVectorBits(std::string_view deviceName);

// What the raster renderer (SplatRenderer) works around on the device of this name: on
// lavapipe, kLavapipeVectorWidthWorkaround. Mesa 22.3's on-disk shader cache keys llvmpipe's
// code without the vector width, so a vertex shader compiled at 256 bits is loaded at 128 and
// overruns the vertex buffer; splat.vert's kLaneBits, set to llvmpipeVectorBits, gives each width
// its own cache entry. Empty on every other device.
std::vector<std::string> rasterWorkarounds(std::string_view deviceName);

}  // namespace psplat

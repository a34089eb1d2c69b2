// core/splat_math.glsl as C++ in the namespace that includes this, whose `real` (float or
// double) it is written in: the names the GLSL source takes from its includer. Included twice
// by core/splat_math.h, inside psplat::f32 and psplat::f64, so it has no include guard; nothing
// else includes it.
using vec2 = glm::vec<2, real>;
using vec3 = glm::vec<3, real>;
using uint = std::uint32_t;
using gpu::FrameParams;
using std::abs;
using std::max;
using std::min;
using std::sqrt;
#include "core/splat_math.glsl"
#include "core/spherical_harmonics.glsl"

// One header for GLSL and C++: the splat records the vertex stage reads, the per-frame
// parameters, kernel / anti-aliasing / footprint-mapping / shape ids, and specialization-constant
// ids. Both sides include this file so the layouts cannot drift.
#ifndef PSPLAT_SPLAT_SHARED_H
#define PSPLAT_SPLAT_SHARED_H

#ifdef __cplusplus
#include <cstdint>
#include <glm/glm.hpp>
namespace psplat::gpu {
using vec4 = glm::vec4;
using uint = std::uint32_t;
#endif

// Kernel ids (specialization constant PSPLAT_SPEC_KERNEL). Each id owns one footprint table in
// the footprint buffer, `lutSize` floats long, at offset id * lutSize.
#define PSPLAT_KERNEL_GAUSSIAN 0
#define PSPLAT_KERNEL_CUBIC 1
#define PSPLAT_KERNEL_COUNT 2

// Anti-aliasing schemes (specialization constant PSPLAT_SPEC_AA); core/splat_math.glsl defines each.
#define PSPLAT_AA_NONE 0  // standard splatting: world-size splats, no attenuation
#define PSPLAT_AA_SWAN 1  // Swan et al.: constant screen size beyond k (Eq. 4), alpha * (k/d)^2 (Eq. 12)
#define PSPLAT_AA_EWA 2   // Zwicker et al. 2001: footprint convolved with a unit-variance screen Gaussian
#define PSPLAT_AA_MIP 3   // Yu et al. 2024 (Mip-Splatting's 2D filter): variance 0.1 px^2

// Pixel -> footprint coordinate mappings (specialization constant PSPLAT_SPEC_FOOTPRINT).
#define PSPLAT_FOOTPRINT_PLANE 0  // footprint parallel to the view plane (Westover)
#define PSPLAT_FOOTPRINT_RAY 1    // footprint perpendicular to the centre ray (the paper's condition 1)
#define PSPLAT_FOOTPRINT_EXACT 2  // each pixel's own ray (condition 2): the exact line integral

// Projections (FrameParams::principal.z; psplat::Projection). Orthographic: FrameParams::viewport.z
// is m, pixels a world unit at every depth, and viewport.w is m s (the pixels one spacing covers,
// k's place in the paper's rule); the ray and exact mappings are the plane mapping there.
#define PSPLAT_PROJECTION_PERSPECTIVE 0
#define PSPLAT_PROJECTION_ORTHOGRAPHIC 1

// Kernel shapes (specialization constant PSPLAT_SPEC_SHAPE).
#define PSPLAT_SHAPE_SPHERE 0     // radius per splat
#define PSPLAT_SHAPE_ELLIPSOID 1  // three axes and semi-axes per splat (binding PSPLAT_BINDING_SHAPES)

// Specialization-constant ids.
#define PSPLAT_SPEC_KERNEL 0
#define PSPLAT_SPEC_AA 1
#define PSPLAT_SPEC_FOOTPRINT 2
#define PSPLAT_SPEC_PATH 3
#define PSPLAT_SPEC_SHAPE 4
// splat.vert only: llvmpipe's vector width, else 0 (engine/device_workarounds.h; 5-9 are
// core/compute_shared.h's).
#define PSPLAT_SPEC_LANE_BITS 10
// splat.vert's view-dependent colour: 0 where the scene has none, else 1 + the degree drawn (0 to 3).
#define PSPLAT_SPEC_SH_DEGREE 11

// Draw paths (specialization constant PSPLAT_SPEC_PATH). A point sprite is one vertex; splats
// wider than the device's largest point, or whose centre lies off screen (a point is clipped by
// its centre), are drawn as a quad of two triangles instead. Both paths cover the same pixels.
#define PSPLAT_PATH_POINT 0
#define PSPLAT_PATH_QUAD 1

// Descriptor bindings (set 0). Every binding is always written: lavapipe 22.3 crashes on an
// unwritten binding even when the pipeline never reads it.
#define PSPLAT_BINDING_SPLATS 0
#define PSPLAT_BINDING_FOOTPRINT 1
#define PSPLAT_BINDING_SHAPES 2
// View-dependent colour (splat.vert, kShDegree > 0): Scene::sh as it is, float32, FrameParams::lut.w
// floats a splat (core/spherical_harmonics.glsl).
#define PSPLAT_BINDING_SH 4
// The raster backend's layers pass (engine/splat_layers.h), set 1: the two layer attachments as
// input attachments, and per scene splat vec4(depth, normal) (core/layers.h).
#define PSPLAT_BINDING_LAYER_SUMS 0
#define PSPLAT_BINDING_LAYER_STATE 1
#define PSPLAT_BINDING_LAYER_SPLATS 2

// One splat as the device stores it (std430, 32 bytes), uploaded once.
// relPosition.xyz: world position minus the scene's origin (core/primitive.h's sceneOrigin),
// rounded to float32 on the CPU from float64; the vertex stage subtracts FrameParams::eye.
// (core/primitive.h's gpuSplat returns the difference, relative to the eye, in this field.)
// relPosition.w: world-space kernel radius r of this splat (for an ellipsoid: its largest semi-axis);
// stored as 0 for the scene kernel's radius, which the vertex stage takes from FrameParams::lut.y.
// colorAlpha: straight (not premultiplied) colour and the splat's peak opacity.
struct GpuSplat {
  vec4 relPosition;
  vec4 colorAlpha;
};

// An ellipsoidal kernel (std430, 48 bytes), at the same index as its GpuSplat: axis[i].xyz is
// a unit axis, axis[i].w the support semi-axis along it (world units; 3 sigma for a Gaussian).
struct GpuShape {
  vec4 axis[3];
};

// The raster backend's draw order (binding PSPLAT_BINDING_ORDER): one word per drawn splat, its
// index in the scene, with PSPLAT_ORDER_AT_K set for the splats the paper's line at k marks.
#define PSPLAT_BINDING_ORDER 3
#define PSPLAT_ORDER_AT_K 0x80000000u

// Per-draw parameters (push constants, 128 bytes: all Vulkan guarantees).
struct FrameParams {
  vec4 right;     // xyz: eye-space +x in world coordinates
  vec4 down;      // xyz: eye-space +y (image rows grow downward)
  vec4 forward;   // xyz: eye-space +z, the viewing direction; w: near-plane depth
  vec4 viewport;  // x: width px, y: height px, z: focal length in pixels (D/p), w: k (Eq. 3);
                  // orthographic: z m px a world unit, w m s
  vec4 lut;       // x: entries per footprint table, y: the scene kernel's radius (k_i = k r_i / y),
                  // z: the kernel's per-axis variance in units of its radius squared, w: the
                  // view-dependent colour's floats a splat (binding PSPLAT_BINDING_SH; 0 without)
  vec4 filterParams;  // x: the screen filter's variance in px^2 (ewa, mip); y, z: a host's depth of a
                      // centre at eye depth d is y + z / d (engine/host_view.h; else 0, 0); w: 0
  vec4 eye;       // xyz: the eye minus the scene's origin, float32 (core/primitive.h's eyeOffset);
                  // w: the grey of the splats at k (0 black; 1 white in X-ray mode)
  vec4 principal;  // xy: the principal point's offset from the image centre, px, x right and y down
                   // (Camera::principalOffset; 0, 0 for a centred view axis); z: the projection
                   // (PSPLAT_PROJECTION_*); w: 0
};

#ifdef __cplusplus
static_assert(sizeof(GpuSplat) == 32, "GpuSplat must match std430");
static_assert(sizeof(GpuShape) == 48, "GpuShape must match std430");
static_assert(sizeof(FrameParams) == 128, "FrameParams must match the push-constant block");
}  // namespace psplat::gpu
#endif

#endif

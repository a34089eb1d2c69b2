// The splat primitive of the paper's Section 7: a point sprite (or a quad, for splats wider
// than the largest point) that scales itself by its eye-space depth. The mathematics is
// core/splat_math.glsl's; this stage reads the splat and hands its set-up to the rasterizer.
#include "splat_common.glsl"

layout(std430, set = 0, binding = PSPLAT_BINDING_SPLATS) readonly buffer Splats { GpuSplat splats[]; };
layout(std430, set = 0, binding = PSPLAT_BINDING_SHAPES) readonly buffer Shapes { GpuShape shapes[]; };
// The frame's draw order: scene indices, back to front (or front to back for under).
layout(std430, set = 0, binding = PSPLAT_BINDING_ORDER) readonly buffer Order { uint order[]; };

// View-dependent colour (core/spherical_harmonics.glsl): Scene::sh, frame.lut.w floats a splat.
layout(std430, set = 0, binding = PSPLAT_BINDING_SH) readonly buffer Sh { float sh[]; };
// 0: the scene has none; else 1 + the degree drawn (1: the base colour, clamped at 0).
layout(constant_id = PSPLAT_SPEC_SH_DEGREE) const uint kShTerms = 0u;

// llvmpipe's vector width, 0 on other devices: see the end of main().
layout(constant_id = PSPLAT_SPEC_LANE_BITS) const uint kLaneBits = 0u;

layout(location = 0) flat out vec2 outCenter;  // sub-pixel centre, framebuffer pixels
layout(location = 1) flat out float outRadius; // sphere: footprint radius, pixels
layout(location = 2) flat out vec4 outColor;   // straight colour, alpha after Eq. 12 or the filter
layout(location = 3) flat out vec4 outConic0;  // ellipsoid, plane mapping: t0, t1
layout(location = 4) flat out vec3 outConic1;  // t2, 1/det
layout(location = 5) flat out vec4 outWhite0;  // ellipsoid, ray and exact mappings: A w_c, d/f
layout(location = 6) flat out vec4 outWhite1;  // A right, lambda_c
layout(location = 7) flat out vec3 outWhite2;  // A down
#ifdef PSPLAT_LAYERS
// The layers pass (splat_layers.vert, engine/splat_layers.h): per scene splat its depth along the
// view axis and its normal facing the eye (core/layers.h), rounded once from float64 by the CPU.
layout(std430, set = 1, binding = PSPLAT_BINDING_LAYER_SPLATS) readonly buffer LayerSplats { vec4 layerSplats[]; };
layout(location = 8) flat out vec4 outLayer;  // depth, normal
layout(location = 9) flat out uint outId;     // the splat's index in the scene
#endif

void main() {
  const uint entry = order[kPath == PSPLAT_PATH_QUAD ? gl_InstanceIndex : gl_VertexIndex];
  const uint index = entry & ~PSPLAT_ORDER_AT_K;
  GpuSplat s = splats[index];
  // Stored relative to the scene's origin; the eye's offset from it makes it eye-relative, one
  // float32 subtraction per axis (core/primitive.h's gpuSplat makes the same on the CPU).
  precise vec3 rel = s.relPosition.xyz - frame.eye.xyz;
  s.relPosition.xyz = rel;
  if (!(s.relPosition.w > 0.0)) s.relPosition.w = frame.lut.y;  // the scene kernel's radius
  if (kShTerms > 0u) {  // the colour seen from the eye, as core/primitive.h's viewColour32
    float basis[15];
    shBasis(shDirection(rel), basis);
    const uint first = index * uint(frame.lut.w);
    vec3 colour = s.colorAlpha.rgb;
    for (uint i = 0u; i < shCoefficients(kShTerms - 1u); ++i)
      colour = shAdd(colour, vec3(sh[first + 3u * i], sh[first + 3u * i + 1u], sh[first + 3u * i + 2u]), basis[i]);
    s.colorAlpha.rgb = shClamp(colour);
  }
  if ((entry & PSPLAT_ORDER_AT_K) != 0u) s.colorAlpha = vec4(vec3(frame.eye.w), 1.0);
  const SplatFrame f = splatFrame();
  SplatSetup setup;
  if (kShape == PSPLAT_SHAPE_ELLIPSOID) {
    const GpuShape g = shapes[index];
    setup = setupEllipsoid(s.relPosition.xyz, g.axis[0].xyz, g.axis[1].xyz, g.axis[2].xyz,
                           vec3(g.axis[0].w, g.axis[1].w, g.axis[2].w), f, kAA, kFootprint);
  } else {
    setup = setupSphere(s.relPosition.xyz, s.relPosition.w, f, kAA, kFootprint);
  }

  vec2 position = setup.center;
  if (kPath == PSPLAT_PATH_QUAD) {
    const vec2 corners[6] = vec2[6](vec2(-1, -1), vec2(1, -1), vec2(-1, 1), vec2(-1, 1), vec2(1, -1), vec2(1, 1));
    position += corners[gl_VertexIndex] * setup.cover;
  }
  // Depth: a host's projection depth of the centre, z = a + b / d (HostCamera's depthScale and
  // depthOffset); the whole footprint is tested at it. Without a host view a = b = 0: z = 0.
  const float depth = dot(s.relPosition.xyz, f.forward);
  // Orthographic (parallelRays): z = a + b d, affine in the depth.
  const float z = parallelRays(f) ? frame.filterParams.y + frame.filterParams.z * depth
                                  : frame.filterParams.y + frame.filterParams.z / depth;
  gl_Position = vec4(position / vec2(f.width, f.height) * 2.0 - 1.0, z, 1.0);
  gl_PointSize = 2.0 * setup.cover;
  outCenter = setup.center;
  outRadius = setup.radius;
  precise float alpha = s.colorAlpha.a * setup.alphaScale;
  outColor = vec4(s.colorAlpha.rgb, alpha);
  outConic0 = vec4(setup.t0, setup.t1);
  outConic1 = vec3(setup.t2, setup.invDet);
  outWhite0 = vec4(setup.awc, setup.depthOverFocal);
  outWhite1 = vec4(setup.ar, setup.lambdaC);
  outWhite2 = setup.ad;
#ifdef PSPLAT_LAYERS
  outLayer = layerSplats[index];
  outId = index;
#endif
  // Mesa 22.3's on-disk shader cache keys llvmpipe's code without the vector width: a vertex
  // shader cached at 256 bits and loaded at 128 writes 8 vertices a step into a buffer sized for
  // steps of 4, corrupting the heap when a draw's vertex count modulo 8 is 1 to 4
  // (docs/lavapipe.md#vector-widths). A test on kLaneBits that no vertex passes (no index is
  // ~kLaneBits) makes each width's shader a cache entry of its own.
  if (kLaneBits != 0u && uint(gl_VertexIndex) == ~kLaneBits) gl_PointSize = 0.0;
}

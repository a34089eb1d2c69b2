// The per-pixel layers beside colour (issue 20, docs/rendering.md "Layers"), defined once for
// the reference, the compute backend and the CPU side of both backends. Each splat carries:
//  - depth: its centre's depth along the view axis, dot(position - eye, forward) (eye units);
//  - normal: Splat::normal where the splat has one (a volume's gradient, a PLY's nx ny nz), else
//    an ellipsoid's shortest axis (Scene::shapes; the first of equal shortest ones), else zero
//    (a sphere without a normal); flipped to face the eye: dot(normal, eye - position) >= 0.
//    World space, unit length (or zero);
//  - id: its index in Scene::splats.
// Per pixel, with a_i the splat's alpha there (after its footprint, Eq. 12 or the filter's
// compensation) and T_i the transmittance in front of it (1 for xray):
//  - Z = sum(depth_i a_i T_i) / sum(a_i T_i), the expected depth; 0 where nothing is drawn;
//  - N = sum(normal_i a_i T_i), blended like colour (premultiplied: N / A is the mean normal);
//  - id = argmax_i a_i T_i, the splat contributing most to the pixel; ties go to the splat nearer
//    the eye (drawn later in over and xray, earlier in under); kNoSplat where nothing is drawn.
// core/composite.glsl composites them per pixel in float32 as colour is.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include <psplat/scene.h>
#include <psplat/settings.h>

#include "model/layer_names.h"

namespace psplat {

struct View;

inline constexpr std::uint32_t kNoSplat = 0xffffffffu;

// A splat's layer values, in double (the reference) and rounded once to float32 (the backends).
double layerDepth(const View& view, const glm::dvec3& position);
glm::dvec3 layerNormal(const Scene& scene, std::size_t index, const glm::dvec3& eye);


}  // namespace psplat

// The splats a frame draws, in the order it draws them (core/draw_order.h, the engine's own
// order), with the float32 inputs the engine's vertex stage reads (shaders/splat.vert), so the
// hardware model and the float64 reference see exactly what the GPU sees.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/draw_order.h"
#include "core/splat_shared.h"
#include <psplat/scene.h>

namespace psplat::hw {

using psplat::DrawPath;

struct DrawItem {
  std::uint32_t index = 0;  // into scene.splats
  DrawPath path = DrawPath::Point;
  ProjectedSplat projected;  // float64 projection of the splat (its reference geometry)
  glm::dvec3 color{1.0};     // after --show-k
  double alpha = 1.0;
  gpu::GpuSplat splatF{};    // as uploaded: float32(position - eye), radius, colour and alpha
  gpu::GpuShape shapeF{};    // as uploaded, for ellipsoids
};

struct DrawList {
  PrimitiveFrame frame;
  Composite composite = Composite::Over;
  std::size_t splatsInput = 0;
  std::vector<DrawItem> items;  // in draw order
};

// The draw order of the scene's own aa, footprint, kernel and composite, with the model's
// per-splat values.
DrawList prepareDrawList(const Scene& scene, bool showK, double maxPointSize);

// The primitive settings a scene asks for.
PrimitiveSettings sceneSettings(const Scene& scene);

}  // namespace psplat::hw

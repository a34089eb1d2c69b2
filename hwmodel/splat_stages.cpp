// The splat unit's stages, one splat and one pixel at a time: the vertex stage (its coverage by
// the rasterizer's rules, core/raster_rules.h) and the fragment stage's footprint and table
// arithmetic, in float32 as lavapipe computes them (splat_unit.h declares them). The frame's
// simulation, tile by tile with the blend unit, is splat_unit.cpp and its parts (simulation.h).
#include "hwmodel/splat_unit.h"

#include "hwmodel/stage_model.h"

#include <cmath>
#include <cstdint>

namespace psplat::hw {

BlendOperator blendOperatorFor(Composite composite) {
  if (composite == Composite::Under) return BlendOperator::Under;
  return composite == Composite::Over ? BlendOperator::OverPremultiplied : BlendOperator::Additive;
}

FrameConstants frameConstants(const DrawList& list, int lutEntries) {
  FrameConstants f;
  f.params = frameParams(list.frame, lutEntries);
  f.math = splatFrame32(f.params);
  f.aa = std::uint32_t(list.frame.settings.aa);
  f.mapping = std::uint32_t(list.frame.settings.footprint);
  f.ellipsoids = list.frame.ellipsoids;
  return f;
}

VertexOutput shadeVertex(const DrawItem& item, const FrameConstants& frame, const SplatUnitConfig& config) {
  VertexOutput v;
  const glm::vec3 rel(item.splatF.relPosition);
  if (frame.ellipsoids) {
    const gpu::GpuShape& g = item.shapeF;
    v.setup = f32::setupEllipsoid(rel, glm::vec3(g.axis[0]), glm::vec3(g.axis[1]), glm::vec3(g.axis[2]),
                                  glm::vec3(g.axis[0].w, g.axis[1].w, g.axis[2].w), frame.math, frame.aa, frame.mapping);
  } else {
    v.setup = f32::setupSphere(rel, item.splatF.relPosition.w, frame.math, frame.aa, frame.mapping);
  }
  static const NumberFormat kBinary32 = binary32Format();
  if (!(config.knobs.setupFormat == kBinary32)) storeSetup(v.setup, config.knobs.setupFormat, frame.ellipsoids);
  float attenuation = v.setup.alphaScale;
  if (!(config.attenuationFormat == kBinary32))
    attenuation = float(config.attenuationFormat.decode(config.attenuationFormat.encode(attenuation, config.rounding)));
  v.colorAlpha = glm::vec4(glm::vec3(item.splatF.colorAlpha), item.splatF.colorAlpha.a * attenuation);

  const SpriteCoverage c = spriteCoverage(v.setup, item.path != DrawPath::Point, frame.math.width, frame.math.height,
                                          config.subpixelBits, float(config.maxPointSize));
  v.loX = c.loX, v.hiX = c.hiX, v.loY = c.loY, v.hiY = c.hiY;
  return v;
}

std::vector<float> modelTable(const std::vector<double>& table, const SplatUnitConfig& config) {
  std::vector<float> out(table.size());
  for (std::size_t i = 0; i < table.size(); ++i)
    out[i] = float(config.tableFormat.decode(config.tableFormat.encode(double(float(table[i])), config.rounding)));
  return out;
}

float shadeFragment(const VertexOutput& v, float pixelX, float pixelY, const FrameConstants& frame,
                    const std::vector<float>& table) {
  const glm::vec2 coordinate = footprintCoordinate32(frame.math, frame.ellipsoids, FootprintMode(frame.mapping),
                                                     v.setup, {pixelX, pixelY});
  const float u = coordinate.x;
  if (!(u < 1.0f)) return -1.0f;
  float value;
  if (frame.alphaEval.mode != AlphaEvalMode::Table) {
    value = evaluateFootprint(frame, table, u);
  } else {
    const f32::TablePosition at = f32::tablePosition(u, std::uint32_t(table.size()));
    value = f32::interpolateTable(table[at.index], table[at.index + 1], at.fraction);
  }
  if (frame.ellipsoids) value = value * coordinate.y;  // the exact mapping's lambda_c / lambda_p
  return v.colorAlpha.a * value;
}

}  // namespace psplat::hw

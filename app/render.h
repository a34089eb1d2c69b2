// One call from a scene to an image: what the psplat program does, and what tests and the
// hardware model's GPU comparison use. Hosts that draw into their own frames use SplatRenderer.
#pragma once

#include <optional>
#include <string>

#include "engine/context.h"
#include "app/headless.h"
#include "engine/splat_renderer.h"
#include <psplat/scene.h>

namespace psplat {

struct RenderOptions {
  // Unset: the scene's own choice.
  std::optional<AAMode> aa;
  std::optional<FootprintMode> footprint;
  std::optional<Composite> composite;
  std::optional<KernelType> kernel;
  std::optional<Backend> backend;
  TargetFormat format = TargetFormat::Rgba8;
  int lutEntries = kDefaultLutEntries;
  bool showK = false;
  double filterScale = 1.0;  // see PrimitiveSettings::filterScale
  bool spheres = false;      // see PrimitiveSettings::spheres
  int tileSize = 0;          // see RenderSettings::tileSize
  int binPixels = 0;         // see RenderSettings::binPixels
  int binWidth = 0;          // see RenderSettings::binWidth
  bool layers = false;       // see RenderSettings::layers: RenderResult::layers
};

struct RenderResult {
  ImageData image;
  FrameStats stats;
  RenderSettings settings;  // what was drawn, after the scene's defaults were applied
  std::string device;
  double renderMs = 0.0;    // prepare + draw, excluding read-back
  HeadlessTimings timings;
  PixelLayers layers;       // with RenderOptions::layers (compute backend); else empty
};

RenderSettings resolveSettings(const Scene& scene, const RenderOptions& options);

RenderResult renderScene(Context& ctx, const Scene& scene, const RenderOptions& options);

}  // namespace psplat

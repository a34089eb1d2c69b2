// What a frame is drawn with (RenderSettings) and what it reports (FrameStats): part of psplat's
// public API (psplat/psplat.h includes it), without Vulkan, so that psplat's own Vulkan-free
// parts (core/, hwmodel/) share the same settings.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <psplat/scene.h>

namespace psplat {

inline constexpr int kDefaultLutEntries = 4096;

struct RenderSettings {
  AAMode aa = AAMode::Swan;
  FootprintMode footprint = FootprintMode::Plane;
  KernelType kernel = KernelType::Gaussian;
  Composite composite = Composite::Over;
  int lutEntries = kDefaultLutEntries;  // footprint table entries per kernel, at least 2
  double filterScale = 1.0;  // the AA filter's width against its default (1)
  bool spheres = false;      // draw ellipsoids as their bounding spheres
  bool showK = false;        // draw the splats at depth k black (the paper's line at k)
  Backend backend = Backend::Raster;  // the headless and one-call paths choose the renderer by it
  int tileSize = 0;          // compute backend: tile side in pixels; 0: its default (8)
  // Compute backend: pixels per bin, 8, 16, 32 or 64; 0: the device's subgroup size clamped to
  // [8, 64] (8 on lavapipe). Its default shape is 4x2, 4x4, 8x4 or 8x8; binWidth 8, 4 or 2 makes
  // it that wide (binPixels / binWidth high), 0 keeps the default shape.
  int binPixels = 0;
  int binWidth = 0;
  // The highest degree of view-dependent colour drawn (Scene::sh), 0 to 3: 0 draws every splat's
  // base colour, cheapest; a scene of lower degree draws its own.
  int shDegree = 3;
  // Also the layers of core/layers.h per pixel (docs/rendering.md, "Layers"): the expected depth,
  // the normal and the id of the splat contributing most, read after the frame's fence with
  // Renderer::readLayers. Both backends draw them; the raster backend needs
  // VK_EXT_rasterization_order_attachment_access (a psplat-made context enables it where the device has it).
  bool layers = false;
};

// The layers of one frame (RenderSettings::layers; docs/rendering.md, "Layers"), row 0 at the
// top: per pixel the expected depth Z along the view axis (0 where nothing is drawn), the normal
// N (3 floats, premultiplied: blended like colour) and the id of the splat contributing most
// (4294967295 where none does).
struct PixelLayers {
  std::uint32_t width = 0, height = 0;
  std::vector<float> depth, normal;
  std::vector<std::uint32_t> id;
};

struct FrameStats {
  std::size_t splatsInput = 0;
  std::size_t splatsDrawn = 0;  // after culling
  std::size_t pointPath = 0;    // drawn as point sprites
  std::size_t quadPath = 0;     // drawn as quads (wider than the largest point, or centre off screen)
  bool ellipsoids = false;      // the scene's kernels are ellipsoids
  double k = 0.0;               // Eq. 3, world units
  double focalPx = 0.0;         // D/p
  double prepareMs = 0.0;       // CPU: cull, sort, upload
  // The compute backend's prepare by stage (CPU, ms; zero for the raster backend): the sort
  // into draw order, the classification and set-up of every splat, and the bin lists.
  double orderMs = 0.0, setupMs = 0.0, binMs = 0.0;
  std::size_t tiles = 0;                 // compute: screen tiles, one workgroup each
  std::size_t tileEntries = 0;           // compute: entries of all tiles' splat lists
  std::uint64_t pixelEvaluations = 0;    // compute: list entries times the tile's pixels
  std::uint32_t binWidth = 0, binHeight = 0;  // compute: the bins' shape, pixels
  std::uint64_t skippedEvaluations = 0;  // compute, Composite::Under: skipped by early termination
  bool reusedPrepare = false;            // the camera, settings and scene revision were the last frame's
  std::uint64_t bytesUploaded = 0;       // host-written bytes this frame (splats, shapes, order, tiles)
  std::vector<std::string> workarounds;  // driver defects worked around on this device
};

}  // namespace psplat

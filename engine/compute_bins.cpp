// The compute backend's bins and tiles (compute_renderer.h): a bin follows the device's subgroup
// size, so that the invocations that run together are the pixels of one bin and take the same
// list entries; RenderSettings::binPixels and binWidth force another size or shape.
#include "engine/compute_renderer.h"

#include <algorithm>
#include <bit>
#include <string>

#include "model/error.h"

namespace psplat {
namespace {

// The default shape of a bin of `pixels` pixels: as square as a power-of-two width at most 8
// allows (4x2, 4x4, 8x4, 8x8).
std::uint32_t defaultWidth(std::uint32_t pixels) { return pixels <= 16 ? 4u : 8u; }

}  // namespace

BinShape binShapeForSubgroup(std::uint32_t subgroupSize) {
  const std::uint32_t clamped = std::clamp<std::uint32_t>(subgroupSize, PSPLAT_BIN_PIXELS, PSPLAT_BIN_PIXELS_MAX);
  const std::uint32_t pixels = std::bit_floor(clamped);
  return {defaultWidth(pixels), pixels / defaultWidth(pixels)};
}

BinShape binShapeFor(const RenderSettings& settings, std::uint32_t subgroupSize) {
  const int p = settings.binPixels;
  if (p != 0 && p != 8 && p != 16 && p != 32 && p != 64)
    throw Error("the compute backend's bin size is " + std::to_string(p) +
                " pixels; it must be 8, 16, 32 or 64 (or 0 for the device's subgroup size clamped to [8, 64], here " +
                std::to_string(binShapeForSubgroup(subgroupSize).pixels()) + ")");
  const std::uint32_t pixels = p ? std::uint32_t(p) : binShapeForSubgroup(subgroupSize).pixels();
  const int w = settings.binWidth;
  if (w != 0 && w != 2 && w != 4 && w != 8)
    throw Error("the compute backend's bin width is " + std::to_string(w) +
                " pixels; it must be 8, 4 or 2 (or 0 for the default, " + std::to_string(defaultWidth(pixels)) +
                " in bins of " + std::to_string(pixels) + " pixels)");
  const std::uint32_t width = w ? std::uint32_t(w) : defaultWidth(pixels);
  return {width, pixels / width};  // both powers of two: 8 / 8 = 1 at least
}

BinLayout ComputeSplatRenderer::binLayout(const RenderSettings& settings, VkExtent2D extent) const {
  if (settings.tileSize < 0 || settings.tileSize > 32)
    throw Error("the compute backend's tile size is " + std::to_string(settings.tileSize) +
                " pixels; it must be 1 to 32 (or 0 for the default)");
  const BinShape bin = binShapeFor(settings, ctx_.subgroupSize());
  BinLayout layout;
  layout.width = extent.width;
  layout.height = extent.height;
  layout.binWidth = bin.width;
  layout.binHeight = bin.height;
  // The tile is the requested side rounded up to whole bins.
  const std::uint32_t side = std::uint32_t(settings.tileSize ? settings.tileSize : kDefaultTileSize);
  layout.tileWidth = (side + layout.binWidth - 1) / layout.binWidth * layout.binWidth;
  layout.tileHeight = (side + layout.binHeight - 1) / layout.binHeight * layout.binHeight;
  return layout;
}

}  // namespace psplat

#version 450
// The compute backend's tile pass: one workgroup per screen tile, one invocation per pixel. Each
// pixel walks its bin's list (the splats that cover some pixel of its bin of kBinPixels, the
// device's subgroup size by default) in draw order, shades the pixels the raster backend's
// sprite or quad covers with splat.frag's arithmetic (core/splat_math.glsl's footprint
// coordinate, the footprint table, premultiplied colour), accumulates in float32 registers
// (core/composite.glsl), and is written once, rounded to the target's format once. The CPU
// computed each splat's set-up as splat.vert does (core/tile_bins.h).
#extension GL_GOOGLE_include_directive : require
#include "splat_common.glsl"
#include "core/compute_shared.h"

layout(constant_id = PSPLAT_SPEC_COMPOSITE) const uint kComposite = PSPLAT_COMPOSITE_OVER;
layout(constant_id = PSPLAT_SPEC_OUTPUT) const uint kOutput = PSPLAT_OUTPUT_RGBA8;
layout(constant_id = PSPLAT_SPEC_BIN_WIDTH) const uint kBinWidth = PSPLAT_BIN_WIDTH;
layout(constant_id = PSPLAT_SPEC_BIN_PIXELS) const uint kBinPixels = PSPLAT_BIN_PIXELS;
layout(constant_id = PSPLAT_SPEC_LAYERS) const uint kLayers = 0u;
layout(local_size_x_id = PSPLAT_SPEC_TILE_X, local_size_y_id = PSPLAT_SPEC_TILE_Y) in;
const uint kBinHeight = kBinPixels / kBinWidth;
const bool kTwoWordEntries = kBinPixels > PSPLAT_BIN_PIXELS;  // compute_shared.h's list entries

layout(set = 0, binding = PSPLAT_CBINDING_FOOTPRINT) uniform samplerBuffer table;
layout(std430, set = 0, binding = PSPLAT_CBINDING_PARAMS) readonly buffer Params { ComputeParams params; };
layout(set = 0, binding = PSPLAT_CBINDING_SPLATS) uniform usamplerBuffer splats;  // TileSplat: 2 texels
// Ellipsoids' shape texels (compute_shared.h): four per splat in the ray and exact mappings
// (d/f and lambda_c, A w_c, A right, A down); one in the plane mapping (t1, t2), whose conic
// takes t0 from the TileSplat's first texel. Spheres read none (a one-texel stand-in is bound).
layout(set = 0, binding = PSPLAT_CBINDING_SHAPES) uniform usamplerBuffer shapes;
layout(std430, set = 0, binding = PSPLAT_CBINDING_TILES) readonly buffer Bins { uint binRanges[]; };
layout(set = 0, binding = PSPLAT_CBINDING_LIST) uniform usamplerBuffer list;
layout(std430, set = 0, binding = PSPLAT_CBINDING_PIXELS) writeonly buffer Pixels { uint pixels[]; };
layout(std430, set = 0, binding = PSPLAT_CBINDING_SKIPPED) buffer Skipped { uint skipped[]; };
layout(std430, set = 0, binding = PSPLAT_CBINDING_ACCUMULATION) buffer Accumulation { vec4 accumulation[]; };
// The layers (kLayers 1; core/layers.h): per record its TileLayer (two texels), per pixel its
// PSPLAT_LAYER_WORDS words (compute_shared.h).
layout(set = 0, binding = PSPLAT_CBINDING_LAYER_SPLATS) uniform usamplerBuffer layerSplats;
layout(std430, set = 0, binding = PSPLAT_CBINDING_LAYERS) buffer Layers { uint layers[]; };

#include "core/composite.glsl"

// splat.frag's sampleFootprint, operation for operation; texel i holds entries i and i + 1.
float sampleFootprint(float u) {
  const uint entries = uint(frame.lut.x);
  const TablePosition at = tablePosition(u, entries);
  const vec2 ab = texelFetch(table, int(kKernel * entries + at.index)).xy;
  return interpolateTable(ab.x, ab.y, at.fraction);
}

void main() {
  // Each kBinPixels consecutive invocations (one subgroup by default: on llvmpipe one SIMD
  // vector) are one bin's pixels, row by row; the tile's bins are row by row too.
  const uint local = gl_LocalInvocationIndex;
  const uint lane = local % kBinPixels, binInTile = local / kBinPixels;
  const uint binsPerTileRow = gl_WorkGroupSize.x / kBinWidth;
  const uint column = lane % kBinWidth, row = lane / kBinWidth;
  const uint binX = gl_WorkGroupID.x * binsPerTileRow + binInTile % binsPerTileRow;
  const uint binY = gl_WorkGroupID.y * (gl_WorkGroupSize.y / kBinHeight) + binInTile / binsPerTileRow;
  const uint x = binX * kBinWidth + column, y = binY * kBinHeight + row;
  const uint width = uint(frame.viewport.x), height = uint(frame.viewport.y);
  const bool inside = x < width && y < height;
  const uint binsY = (height + kBinHeight - 1u) / kBinHeight;
  const bool binInside = binX < params.binsX && binY < binsY;
  const uint bin = binY * params.binsX + binX;
  const uint p = y * width + x;
  // llvmpipe ends an invocation's loops after 65,535 iterations in all (measured: the 65,536th
  // splat on a pixel was dropped), so a list longer than PSPLAT_LIST_WINDOW takes several
  // passes, gl_WorkGroupID.z = pass, each continuing from the accumulation the last one stored.
  const uint pass = gl_WorkGroupID.z;
  const uint listLength = binInside ? binRanges[2u * bin + 1u] : 0u;
  const uint begin = min(listLength, pass * PSPLAT_LIST_WINDOW);
  const uint first = binInside ? binRanges[2u * bin] + begin : 0u;
  const uint count = min(listLength - begin, PSPLAT_LIST_WINDOW);
  const vec2 pixel = vec2(float(x) + 0.5, float(y) + 0.5);  // gl_FragCoord
  const SplatFrame f = splatFrame();
  // The entry's rectangle of the bin (compute_shared.h): this pixel's column and row in it.
  const uint columnBits = findLSB(kBinWidth), rowBits = findLSB(kBinHeight);
  const uint columnMask = kBinWidth - 1u, rowMask = kBinHeight - 1u;

  vec4 acc = vec4(0.0);
  if (pass > 0u && inside) acc = accumulation[p];
  // The layers' sums (depth a T, normal a T), the best a T so far and its splat's id.
  vec4 layerSum = vec4(0.0);
  float best = 0.0;
  uint id = 0xffffffffu;
  if (kLayers != 0u && pass > 0u && inside) {
    const uint at = PSPLAT_LAYER_WORDS * p;
    layerSum = vec4(uintBitsToFloat(layers[at]), uintBitsToFloat(layers[at + 1u]), uintBitsToFloat(layers[at + 2u]),
                    uintBitsToFloat(layers[at + 3u]));
    id = layers[at + 4u];
    best = uintBitsToFloat(layers[at + 5u]);
  }
  uint i = 0u;
  for (; i < count; ++i) {
    if (kComposite == PSPLAT_COMPOSITE_UNDER && terminated(acc)) break;
    // One word (slot and rectangle) or, in bins over 8 pixels, two (slot, rectangle).
    const uvec2 entry = texelFetch(list, int(first + i)).xy;
    const uint rect = kTwoWordEntries ? entry.y : entry.x >> PSPLAT_LIST_SLOT_BITS;
    if (column < (rect & columnMask) || column > ((rect >> columnBits) & columnMask)) continue;
    if (kBinHeight > 1u) {
      const uint rows = rect >> (2u * columnBits);
      if (row < (rows & rowMask) || row > ((rows >> rowBits) & rowMask)) continue;
    }
    const int n = int(kTwoWordEntries ? entry.x : entry.x & PSPLAT_LIST_SLOT_MASK);
    const vec4 head = uintBitsToFloat(texelFetch(splats, 2 * n));
    SplatSetup setup = emptySetup();
    setup.center = head.xy;
    vec2 coordinate;
    if (kShape == PSPLAT_SHAPE_ELLIPSOID) {
      if (kFootprint == PSPLAT_FOOTPRINT_PLANE) {  // the conic (compute_shared.h)
        const vec4 t12 = uintBitsToFloat(texelFetch(shapes, PSPLAT_SHAPE_TEXELS_PLANE * n));
        setup.t0 = head.zw;
        setup.t1 = t12.xy;
        setup.t2 = t12.zw;
        setup.invDet = conicInverseDeterminant(setup.t0, setup.t1, setup.t2);
      } else {  // the whitened frame
        const int at = PSPLAT_SHAPE_TEXELS_WHITENED * n;
        const vec4 scales = uintBitsToFloat(texelFetch(shapes, at));
        setup.depthOverFocal = scales.x;
        setup.lambdaC = scales.y;
        setup.awc = uintBitsToFloat(texelFetch(shapes, at + 1).xyz);
        setup.ar = uintBitsToFloat(texelFetch(shapes, at + 2).xyz);
        setup.ad = uintBitsToFloat(texelFetch(shapes, at + 3).xyz);
      }
      coordinate = ellipsoidCoordinate(setup, pixel, f, kFootprint);
    } else {
      setup.radius = head.z;
      coordinate = vec2(sphereCoordinate(setup, pixel, f, kFootprint), 1.0);
    }
    const float u = coordinate.x;
    if (u >= 1.0) continue;  // splat.frag's discard
    precise float value = sampleFootprint(u);
    if (kShape == PSPLAT_SHAPE_ELLIPSOID) value = value * coordinate.y;
    const vec4 colorAlpha = uintBitsToFloat(texelFetch(splats, 2 * n + 1));
    precise float alpha = colorAlpha.a * value;
    precise vec3 premultiplied = colorAlpha.rgb * alpha;
    if (kLayers != 0u) {  // before acc takes this splat: under needs the transmittance in front
      const vec4 layer = uintBitsToFloat(texelFetch(layerSplats, 2 * n));
      precise vec4 weighted = layer * alpha;
      layerSum = compositeLayers(layerSum, weighted, alpha, acc.w, kComposite);
      const float contribution = layerContribution(alpha, acc.w, kComposite);
      const float kept = layerBestAfter(best, alpha, kComposite);
      if (layerTakesId(contribution, kept, kComposite)) {
        best = contribution;
        id = texelFetch(layerSplats, 2 * n + 1).x;
      } else {
        best = kept;
      }
    }
    acc = compositeStep(acc, vec4(premultiplied, alpha), kComposite);
  }
  if (!inside) return;

  if (kComposite == PSPLAT_COMPOSITE_UNDER) skipped[p] = (pass > 0u ? skipped[p] : 0u) + (count - i);
  if (kLayers != 0u) {
    const uint at = PSPLAT_LAYER_WORDS * p;
    const bool last = pass + 1u == params.passes;
    // Z = sum(depth a T) / sum(a T) on the last pass, 0 where nothing is drawn.
    precise float z = acc.w > 0.0 ? layerSum.x / acc.w : 0.0;
    layers[at] = floatBitsToUint(last ? z : layerSum.x);
    layers[at + 1u] = floatBitsToUint(layerSum.y);
    layers[at + 2u] = floatBitsToUint(layerSum.z);
    layers[at + 3u] = floatBitsToUint(layerSum.w);
    layers[at + 4u] = id;
    layers[at + 5u] = floatBitsToUint(best);
  }
  if (pass + 1u < params.passes) {
    accumulation[p] = acc;
    return;
  }
  if (kOutput == PSPLAT_OUTPUT_RGBA32F) {
    for (uint k = 0u; k < 4u; ++k) pixels[4u * p + k] = floatBitsToUint(acc[k]);
  } else if (kOutput == PSPLAT_OUTPUT_RGBA8) {
    const uvec4 code = uvec4(unormCode(acc.r, 255.0), unormCode(acc.g, 255.0), unormCode(acc.b, 255.0),
                             unormCode(acc.a, 255.0));
    pixels[p] = code.r | (code.g << 8u) | (code.b << 16u) | (code.a << 24u);
  } else if (kOutput == PSPLAT_OUTPUT_RGBA16) {
    const uvec4 code = uvec4(unormCode(acc.r, 65535.0), unormCode(acc.g, 65535.0), unormCode(acc.b, 65535.0),
                             unormCode(acc.a, 65535.0));
    pixels[2u * p] = code.r | (code.g << 16u);
    pixels[2u * p + 1u] = code.b | (code.a << 16u);
  } else {
    pixels[2u * p] = packHalf2x16(acc.rg);
    pixels[2u * p + 1u] = packHalf2x16(acc.ba);
  }
}

#include "hwmodel/splat_unit.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>

#include "core/footprint.h"

namespace psplat::hw {
namespace {

// The vertex stage's clip x or y (position / size * 2 - 1) and the rasterizer's viewport
// transform back to window coordinates (ndc * size/2 + size/2), then snapped to the grid.
std::int64_t snappedWindowCoordinate(float position, float size, int subpixelBits) {
  const float scaled = position / size;
  const float ndc = scaled * 2.0f - 1.0f;
  const float half = size * 0.5f;
  const float product = ndc * half;
  const float window = product + half;
  return snapToSubpixel(window, subpixelBits);
}

std::int64_t ceilDiv(std::int64_t a, std::int64_t b) { return a >= 0 ? (a + b - 1) / b : -((-a) / b); }

struct TileBox {
  std::int64_t x0, y0, x1, y1;  // pixel range, inclusive
};

}  // namespace

std::int64_t snapToSubpixel(float x, int subpixelBits) {
  return std::int64_t(std::round(double(x) * double(std::int64_t(1) << subpixelBits)));
}

BlendOperator blendOperatorFor(Composite composite) {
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
  float attenuation = v.setup.alphaScale;
  if (!(config.attenuationFormat == binary32Format()))
    attenuation = float(config.attenuationFormat.decode(config.attenuationFormat.encode(attenuation, config.rounding)));
  v.colorAlpha = glm::vec4(glm::vec3(item.splatF.colorAlpha), item.splatF.colorAlpha.a * attenuation);

  const int bits = config.subpixelBits;
  const float cx = v.setup.center.x, cy = v.setup.center.y, cover = v.setup.cover;
  const float width = frame.math.width, height = frame.math.height;
  if (item.path == DrawPath::Point) {
    const float size = 2.0f * cover;
    const float clamped = std::clamp(size, 1.0f, float(config.maxPointSize));
    const std::int64_t s = snapToSubpixel(clamped, bits);
    const std::int64_t sx = snappedWindowCoordinate(cx, width, bits);
    const std::int64_t sy = snappedWindowCoordinate(cy, height, bits);
    v.loX = 2 * sx - s, v.hiX = 2 * sx + s;
    v.loY = 2 * sy - s, v.hiY = 2 * sy + s;
  } else {
    // Two triangles over [c - cover, c + cover]^2: the top-left rule covers [lo, hi) on each axis.
    const float x0 = cx + -1.0f * cover, x1 = cx + 1.0f * cover;
    const float y0 = cy + -1.0f * cover, y1 = cy + 1.0f * cover;
    v.loX = 2 * snappedWindowCoordinate(x0, width, bits);
    v.hiX = 2 * snappedWindowCoordinate(x1, width, bits);
    v.loY = 2 * snappedWindowCoordinate(y0, height, bits);
    v.hiY = 2 * snappedWindowCoordinate(y1, height, bits);
  }
  return v;
}

void coveredRange(std::int64_t lo, std::int64_t hi, int subpixelBits, std::int64_t& first, std::int64_t& last) {
  const std::int64_t unit = std::int64_t(1) << subpixelBits;  // (2i+1) * unit lies in [lo, hi)
  first = ceilDiv(lo - unit, 2 * unit);
  last = ceilDiv(hi - unit, 2 * unit) - 1;
}

float shadeFragment(const VertexOutput& v, float pixelX, float pixelY, const FrameConstants& frame,
                    const std::vector<float>& table) {
  const glm::vec2 coordinate = footprintCoordinate32(frame.math, frame.ellipsoids, FootprintMode(frame.mapping),
                                                     v.setup, {pixelX, pixelY});
  const float u = coordinate.x;
  if (!(u < 1.0f)) return -1.0f;
  const std::uint32_t entries = std::uint32_t(table.size());
  const float x = u * float(entries - 1u);
  const std::uint32_t i = std::min(std::uint32_t(x), entries - 2u);
  const float t = x - float(i);
  const float a = table[i], b = table[i + 1];
  const float difference = b - a;
  const float step = difference * t;
  float value = a + step;
  if (frame.ellipsoids) value = value * coordinate.y;  // the exact mapping's lambda_c / lambda_p
  return v.colorAlpha.a * value;
}

SimulationResult simulate(const DrawList& list, KernelType kernel, BlendOperator op, const SplatUnitConfig& config) {
  const BlendUnit blend(op, config.policy, config.formats, config.rounding, config.roundingGiven);
  const std::uint32_t width = std::uint32_t(list.frame.view.width), height = std::uint32_t(list.frame.view.height);
  SimulationResult result;
  result.width = width;
  result.height = height;
  result.k = list.frame.k;
  result.splatsDrawn = list.items.size();

  // Only the scene kernel's table, in double for the reference and rounded for the model.
  const std::vector<double> tableD = footprintTable(kernel, config.lutEntries);
  std::vector<float> tableF(tableD.size());
  for (std::size_t i = 0; i < tableD.size(); ++i)
    tableF[i] = float(config.tableFormat.decode(config.tableFormat.encode(double(float(tableD[i])), config.rounding)));

  // Colour channels every splat gives the same value as an earlier one are computed once
  // (not with stochastic rounding, whose draws differ by channel).
  int copyOf[4] = {0, 1, 2, 3};
  for (int c = 1; c < 3 && config.rounding.mode != RoundingMode::Stochastic; ++c)
    for (int e = 0; e < c; ++e) {
      if (copyOf[e] != e || !(config.formats[c] == config.formats[e])) continue;
      const bool same = std::all_of(list.items.begin(), list.items.end(),
                                    [&](const DrawItem& it) { return it.splatF.colorAlpha[c] == it.splatF.colorAlpha[e]; });
      if (same) {
        copyOf[c] = e;
        break;
      }
    }
  unsigned mask = 0;
  for (int c = 0; c < 4; ++c)
    if (copyOf[c] == c) mask |= 1u << c;
  result.channelsComputed = std::popcount(mask);

  // Vertex stage and binning into tiles.
  const FrameConstants frame = frameConstants(list, config.lutEntries);
  std::vector<VertexOutput> vertices(list.items.size());
  const int ts = config.tileSize;
  const std::uint32_t tilesX = (width + ts - 1) / ts, tilesY = (height + ts - 1) / ts;
  std::vector<std::vector<std::uint32_t>> tiles(std::size_t(tilesX) * tilesY);
  for (std::size_t n = 0; n < list.items.size(); ++n) {
    const DrawItem& item = list.items[n];
    TileBox box{std::int64_t(width), std::int64_t(height), -1, -1};
    if (config.model) {
      vertices[n] = shadeVertex(item, frame, config);
      std::int64_t first, last;
      coveredRange(vertices[n].loX, vertices[n].hiX, config.subpixelBits, first, last);
      box.x0 = std::min(box.x0, first), box.x1 = std::max(box.x1, last);
      coveredRange(vertices[n].loY, vertices[n].hiY, config.subpixelBits, first, last);
      box.y0 = std::min(box.y0, first), box.y1 = std::max(box.y1, last);
    }
    if (config.reference) {
      const glm::dvec2 c = item.projected.centerPx;
      const double r = item.projected.coverPx;
      box.x0 = std::min(box.x0, std::int64_t(std::floor(c.x - r - 0.5))), box.x1 = std::max(box.x1, std::int64_t(std::ceil(c.x + r)));
      box.y0 = std::min(box.y0, std::int64_t(std::floor(c.y - r - 0.5))), box.y1 = std::max(box.y1, std::int64_t(std::ceil(c.y + r)));
    }
    box.x0 = std::max<std::int64_t>(box.x0, 0), box.y0 = std::max<std::int64_t>(box.y0, 0);
    box.x1 = std::min<std::int64_t>(box.x1, width - 1), box.y1 = std::min<std::int64_t>(box.y1, height - 1);
    for (std::int64_t ty = box.y0 / ts; box.y0 <= box.y1 && ty <= box.y1 / ts; ++ty)
      for (std::int64_t tx = box.x0 / ts; box.x0 <= box.x1 && tx <= box.x1 / ts; ++tx)
        tiles[std::size_t(ty) * tilesX + tx].push_back(std::uint32_t(n));
  }
  std::vector<std::uint32_t> work;
  for (std::uint32_t t = 0; t < tiles.size(); ++t)
    if (!tiles[t].empty()) work.push_back(t);
  result.tilesTotal = tiles.size();
  result.tilesTouched = work.size();

  result.codes.assign(std::size_t(width) * height * 4, 0);
  result.reference.assign(std::size_t(width) * height * 4, 0.0);
  std::vector<std::atomic<std::uint8_t>> contributed(list.items.size());  // bit 0: model, bit 1: reference
  std::atomic<std::size_t> next{0}, done{0}, modelFragments{0}, referenceFragments{0};
  std::mutex progressMutex;
  auto lastReport = std::chrono::steady_clock::now();
  const bool premultiplied = takesPremultiplied(op);

  auto drawTile = [&](std::uint32_t tile) {
    const std::int64_t tx0 = std::int64_t(tile % tilesX) * ts, ty0 = std::int64_t(tile / tilesX) * ts;
    const std::int64_t tx1 = std::min<std::int64_t>(tx0 + ts, width) - 1, ty1 = std::min<std::int64_t>(ty0 + ts, height) - 1;
    std::size_t mFragments = 0, rFragments = 0;
    for (std::uint32_t n : tiles[tile]) {
      const DrawItem& item = list.items[n];
      bool modelChanged = false, referenceChanged = false;
      if (config.model) {
        const VertexOutput& v = vertices[n];
        std::int64_t x0, x1, y0, y1;
        coveredRange(v.loX, v.hiX, config.subpixelBits, x0, x1);
        coveredRange(v.loY, v.hiY, config.subpixelBits, y0, y1);
        for (std::int64_t y = std::max(y0, ty0); y <= std::min(y1, ty1); ++y)
          for (std::int64_t x = std::max(x0, tx0); x <= std::min(x1, tx1); ++x) {
            const float alpha = shadeFragment(v, float(x) + 0.5f, float(y) + 0.5f, frame, tableF);
            if (alpha < 0.0f) continue;
            ++mFragments;
            std::array<float, 4> src;
            for (int c = 0; c < 3; ++c) src[c] = premultiplied ? v.colorAlpha[c] * alpha : v.colorAlpha[c];
            src[3] = alpha;
            const std::size_t pixel = std::size_t(y) * width + std::size_t(x);
            std::array<std::uint32_t, 4> dst;
            std::copy_n(&result.codes[pixel * 4], 4, dst.begin());
            modelChanged |= blend.blend(src, dst, (std::uint64_t(pixel) << 32) | n, mask);
            for (int c = 0; c < 4; ++c) result.codes[pixel * 4 + c] = dst[copyOf[c]];
          }
      }
      if (config.reference) {
        const glm::dvec2 c = item.projected.centerPx;
        const double r = item.projected.coverPx;
        const double a0 = item.alpha * item.projected.alphaScale;
        const std::int64_t x0 = std::max<std::int64_t>(tx0, std::int64_t(std::floor(c.x - r - 0.5)));
        const std::int64_t x1 = std::min<std::int64_t>(tx1, std::int64_t(std::ceil(c.x + r)));
        const std::int64_t y0 = std::max<std::int64_t>(ty0, std::int64_t(std::floor(c.y - r - 0.5)));
        const std::int64_t y1 = std::min<std::int64_t>(ty1, std::int64_t(std::ceil(c.y + r)));
        for (std::int64_t y = y0; y <= y1; ++y)
          for (std::int64_t x = x0; x <= x1; ++x) {
            const glm::dvec2 coordinate = footprintCoordinate64(list.frame, item.projected.setup, {x + 0.5, y + 0.5});
            if (!(coordinate.x < 1.0)) continue;
            ++rFragments;
            const double alpha = a0 * sampleTable(tableD, coordinate.x) * coordinate.y;
            double* d = &result.reference[(std::size_t(y) * width + std::size_t(x)) * 4];
            const double before[4] = {d[0], d[1], d[2], d[3]};
            const double da = d[3];
            for (int ch = 0; ch < 4; ++ch) {
              const double s = ch == 3 ? alpha : item.color[ch] * (premultiplied ? alpha : 1.0);
              switch (op) {
                case BlendOperator::OverPremultiplied: d[ch] = s + d[ch] * (1.0 - alpha); break;
                case BlendOperator::OverStraight: d[ch] = (ch == 3 ? s : s * alpha) + d[ch] * (1.0 - alpha); break;
                case BlendOperator::Under: d[ch] = s * (1.0 - da) + d[ch]; break;
                case BlendOperator::Additive: d[ch] = s + d[ch]; break;
              }
            }
            // A change within double rounding noise (white over opaque white) is no contribution.
            for (int ch = 0; ch < 4; ++ch) referenceChanged |= std::abs(d[ch] - before[ch]) > 0x1p-40 * std::abs(before[ch]);
          }
      }
      const std::uint8_t bits = std::uint8_t((modelChanged ? 1 : 0) | (referenceChanged ? 2 : 0));
      if (bits && (contributed[n].load(std::memory_order_relaxed) & bits) != bits)
        contributed[n].fetch_or(bits, std::memory_order_relaxed);
    }
    modelFragments += mFragments;
    referenceFragments += rFragments;
  };

  auto worker = [&] {
    for (std::size_t w; (w = next.fetch_add(1)) < work.size();) {
      drawTile(work[w]);
      const std::size_t finished = ++done;
      if (!config.progress) continue;
      std::lock_guard<std::mutex> lock(progressMutex);
      const auto now = std::chrono::steady_clock::now();
      if (now - lastReport > std::chrono::milliseconds(500) || finished == work.size()) {
        lastReport = now;
        config.progress(finished, work.size());
      }
    }
  };
  const int threads = config.threads > 0 ? config.threads : int(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();

  result.modelFragments = modelFragments;
  result.referenceFragments = referenceFragments;
  result.model.resize(result.codes.size());
  for (std::size_t i = 0; i < result.codes.size(); ++i) result.model[i] = config.formats[i % 4].decode(result.codes[i]);
  if (config.model && config.reference)
    for (std::size_t n = 0; n < list.items.size(); ++n)
      if (contributed[n].load() == 2) {
        result.vanished.push_back(list.items[n].index);
        result.vanishedDepthOverK.push_back(list.items[n].projected.depth / list.frame.k);
      }
  return result;
}

}  // namespace psplat::hw

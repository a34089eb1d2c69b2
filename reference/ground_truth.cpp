#include "reference/ground_truth.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include "core/layers.h"
#include "core/parallel.h"
#include "core/primitive.h"
#include "reference/line_integral.h"
#include "model/error.h"

namespace psplat::ref {
namespace {

struct Prepared {
  glm::dvec3 rel{0.0};    // centre minus eye
  glm::dvec3 color{0.0};  // straight colour
  double alpha = 0.0;
  double radius = 0.0;    // sphere radius, or the ellipsoid's largest semi-axis (its bound)
  bool ellipsoid = false;
  glm::dvec3 whiten[3];   // rows of A: axes[i] / radii[i]
  double lambdaC = 0.0;   // |A c^|: whitened length of the unit centre ray
  std::uint32_t index = 0;       // in Scene::splats
  double depth = 0.0;            // the layers' (core/layers.h)
  glm::dvec3 normal{0.0};
};

struct Contribution {
  double t;       // distance along the ray of the kernel's closest approach
  double value;   // alpha times the normalised line integral
  std::uint32_t splat;
};

// The sub-sample grid: sample (i, j) lies at pixel coordinates ((i - margin + 0.5) / N, ...).
struct Grid {
  int n = 1, margin = 0;
  std::uint32_t width = 0, height = 0;  // in samples
  double pixelX(std::uint32_t i) const { return (double(i) - margin + 0.5) / n; }
  double pixelY(std::uint32_t j) const { return (double(j) - margin + 0.5) / n; }
};

constexpr int kTile = 8;  // samples per tile side: about a pixel, so a ray meets few candidates

using Tiles = std::vector<std::vector<std::uint32_t>>;

// Per tile of kTile x kTile samples, the splats that can reach one of its samples.
Tiles binSamples(const View& view, const std::vector<Prepared>& splats, const Grid& grid) {
  const std::uint32_t tilesX = (grid.width + kTile - 1) / kTile, tilesY = (grid.height + kTile - 1) / kTile;
  Tiles tiles(std::size_t(tilesX) * tilesY);
  const glm::dvec2 principal = view.principalPoint();  // where the view axis meets the image
  for (std::uint32_t s = 0; s < splats.size(); ++s) {
    const Prepared& p = splats[s];
    std::int64_t x0 = 0, x1 = grid.width - 1, y0 = 0, y1 = grid.height - 1;
    auto toSample = [&](double px) { return px * grid.n + grid.margin; };
    auto clip = [&](const glm::dvec2& centre, double reach) {
      x0 = std::max<std::int64_t>(x0, std::int64_t(std::floor(toSample(centre.x - reach))));
      x1 = std::min<std::int64_t>(x1, std::int64_t(std::ceil(toSample(centre.x + reach))));
      y0 = std::max<std::int64_t>(y0, std::int64_t(std::floor(toSample(centre.y - reach))));
      y1 = std::min<std::int64_t>(y1, std::int64_t(std::ceil(toSample(centre.y + reach))));
    };
    if (view.projection == Projection::Orthographic) {
      // Parallel rays: the bounding sphere's shadow is a disc of radius m r about the centre.
      const double m = view.focalPx;
      clip(principal + m * glm::dvec2(glm::dot(p.rel, view.right), glm::dot(p.rel, view.down)), p.radius * m + 1.0);
      for (std::int64_t ty = y0 / kTile; y0 <= y1 && ty <= y1 / kTile; ++ty)
        for (std::int64_t tx = x0 / kTile; x0 <= x1 && tx <= x1 / kTile; ++tx) tiles[ty * tilesX + tx].push_back(s);
      continue;
    }
    // The sphere's silhouette reaches R / cos(phi + alpha) from its projected centre.
    const double depth = glm::dot(p.rel, view.forward), distance = glm::length(p.rel);
    const glm::dvec2 centre(principal.x + view.focalPx * glm::dot(p.rel, view.right) / depth,
                            principal.y + view.focalPx * glm::dot(p.rel, view.down) / depth);
    const double sinAlpha = p.radius / distance, cosPhi = depth / distance;
    const double cosSum = cosPhi * std::sqrt(std::max(0.0, 1.0 - sinAlpha * sinAlpha)) -
                          std::sqrt(std::max(0.0, 1.0 - cosPhi * cosPhi)) * sinAlpha;
    if (sinAlpha < 1.0 && cosSum > 1.0 / 64.0) clip(centre, (p.radius * view.focalPx / depth) / cosSum + 1.0);
    for (std::int64_t ty = y0 / kTile; y0 <= y1 && ty <= y1 / kTile; ++ty)
      for (std::int64_t tx = x0 / kTile; x0 <= x1 && tx <= x1 / kTile; ++tx) tiles[ty * tilesX + tx].push_back(s);
  }
  return tiles;
}

void addLayers(double* out, const Prepared& p, double weight) {
  out[4] += weight * p.depth;
  for (int a = 0; a < 3; ++a) out[5 + a] += weight * p.normal[a];
}

// A sub-sample's ray: its origin relative to the eye and its unit direction. Perspective: from
// the eye through the pixel; orthographic: along the view axis from the point of the eye's plane
// m pixels a world unit off the axis.
struct Ray {
  glm::dvec3 origin{0.0};
  glm::dvec3 dir{0.0};
};

Ray sampleRay(const View& view, const Grid& grid, std::uint32_t i, std::uint32_t j) {
  const glm::dvec2 principal = view.principalPoint();
  const double x = grid.pixelX(i) - principal.x, y = grid.pixelY(j) - principal.y;
  if (view.projection == Projection::Orthographic)
    return {(view.right * x + view.down * y) / view.focalPx, view.forward};
  return {glm::dvec3(0.0), glm::normalize(view.forward * view.focalPx + view.right * x + view.down * y)};
}

// The contributions along one ray of the splats in `list`; sorted front to back for over and
// under (equal distances keep input order).
void castRay(const std::vector<Prepared>& splats, const std::vector<std::uint32_t>& list, const Ray& ray,
             KernelType kernel, bool over, std::vector<Contribution>& along, std::size_t& evaluations) {
  along.clear();
  const glm::dvec3& dir = ray.dir;
  for (std::uint32_t s : list) {
    const Prepared& p = splats[s];
    ++evaluations;
    double t, value;
    const glm::dvec3 rel = p.rel - ray.origin;
    if (p.ellipsoid) {
      const glm::dvec3 cw(glm::dot(p.whiten[0], rel), glm::dot(p.whiten[1], rel), glm::dot(p.whiten[2], rel));
      const glm::dvec3 ww(glm::dot(p.whiten[0], dir), glm::dot(p.whiten[1], dir), glm::dot(p.whiten[2], dir));
      const double lambda = glm::length(ww);
      const double m = glm::length(glm::cross(cw, ww)) / lambda;
      if (!(m < 1.0)) continue;
      t = glm::dot(cw, ww) / (lambda * lambda);
      value = p.alpha * (p.lambdaC / lambda) * normalisedLineIntegral(kernel, m);
    } else {
      t = glm::dot(rel, dir);
      const double b = glm::length(glm::cross(rel, dir));
      if (!(b < p.radius)) continue;
      value = p.alpha * normalisedLineIntegral(kernel, b / p.radius);
    }
    if (t > 0.0 && value > 0.0) along.push_back({t, value, s});
  }
  if (over)
    std::sort(along.begin(), along.end(), [](const Contribution& a, const Contribution& b) {
      return a.t != b.t ? a.t < b.t : a.splat < b.splat;
    });
}

// Samples of `channels` values each: premultiplied RGBA, then with layers (channels 8) the sums
// of depth a T and of normal a T (core/layers.h).
std::vector<double> trace(const Scene& scene, const View& view, const std::vector<Prepared>& splats, const Grid& grid,
                          const Tiles& tiles, int channels, const GroundTruthOptions& options,
                          std::size_t& evaluations, double progressBase, double progressShare) {
  const KernelType kernel = scene.kernel.type;
  const std::uint32_t tilesX = (grid.width + kTile - 1) / kTile;
  std::vector<double> samples(std::size_t(grid.width) * grid.height * channels, 0.0);
  const bool over = scene.composite != Composite::Xray;  // under is the same image
  const unsigned threads = threadCount(options.threads);
  std::vector<std::vector<Contribution>> alongOf(threads);  // each thread's scratch
  std::vector<std::size_t> evaluationsOf(threads, 0);
  std::function<void(std::size_t)> progress;
  if (options.progress)
    progress = [&](std::size_t done) {
      options.progress(progressBase + progressShare * double(done) / double(tiles.size()));
    };
  parallelForEach(tiles.size(), threads, [&](std::size_t tile, unsigned thread) {
    std::vector<Contribution>& along = alongOf[thread];
    std::size_t localEvaluations = 0;
    const auto& list = tiles[tile];
    const std::uint32_t sx0 = std::uint32_t(tile % tilesX) * kTile, sy0 = std::uint32_t(tile / tilesX) * kTile;
    for (std::uint32_t j = sy0; j < std::min(sy0 + kTile, grid.height) && !list.empty(); ++j)
      for (std::uint32_t i = sx0; i < std::min(sx0 + kTile, grid.width); ++i) {
        castRay(splats, list, sampleRay(view, grid, i, j), kernel, over, along, localEvaluations);
        double* out = &samples[(std::size_t(j) * grid.width + i) * channels];
        if (over) {
          // Front to back along this ray: C += T a c, T *= 1 - a.
          double transmittance = 1.0;
          for (const Contribution& c : along) {
            const glm::dvec3& colour = splats[c.splat].color;
            for (int ch = 0; ch < 3; ++ch) out[ch] += transmittance * c.value * colour[ch];
            out[3] += transmittance * c.value;
            if (channels > 4) addLayers(out, splats[c.splat], transmittance * c.value);
            transmittance *= 1.0 - c.value;
          }
        } else {
          for (const Contribution& c : along) {
            const glm::dvec3& colour = splats[c.splat].color;
            for (int ch = 0; ch < 3; ++ch) out[ch] += c.value * colour[ch];
            out[3] += c.value;
            if (channels > 4) addLayers(out, splats[c.splat], c.value);
          }
        }
      }
    evaluationsOf[thread] += localEvaluations;
  }, progress);
  for (std::size_t e : evaluationsOf) evaluations += e;
  return samples;
}

// Filter the sub-sample grid to pixels.
std::vector<double> filterToPixels(const std::vector<double>& samples, const Grid& grid, const Scene& scene,
                                   const GroundTruthOptions& options, int channels) {
  const std::uint32_t width = scene.image.width, height = scene.image.height;
  std::vector<double> rgba(std::size_t(width) * height * channels, 0.0);
  if (options.filter == PixelFilter::Box) {
    const double weight = 1.0 / (double(grid.n) * grid.n);
    for (std::uint32_t y = 0; y < height; ++y)
      for (std::uint32_t x = 0; x < width; ++x)
        for (int sy = 0; sy < grid.n; ++sy)
          for (int sx = 0; sx < grid.n; ++sx) {
            const std::size_t s = (std::size_t(y) * grid.n + sy) * grid.width + std::size_t(x) * grid.n + sx;
            for (int c = 0; c < channels; ++c) rgba[(std::size_t(y) * width + x) * channels + c] += weight * samples[s * channels + c];
          }
    return rgba;
  }
  // Gaussian of sigma pixels, truncated at 3 sigma, separable over the grid.
  const double sigma = options.gaussianSigmaPx * grid.n;  // in samples
  // A pixel's centre lies between samples when N is even: sample offsets are half-integers.
  auto weightAt = [&](double offset) {
    return std::abs(offset) <= 3.0 * sigma ? std::exp(-0.5 * offset * offset / (sigma * sigma)) : 0.0;
  };
  std::vector<double> rows(std::size_t(grid.width) * height * channels, 0.0);
  for (std::uint32_t y = 0; y < height; ++y) {
    const double centre = (y + 0.5) * grid.n + grid.margin - 0.5;  // in sample indices
    double total = 0.0;
    for (int j = int(std::ceil(centre - 3.0 * sigma)); j <= int(std::floor(centre + 3.0 * sigma)); ++j) total += weightAt(j - centre);
    for (int j = int(std::ceil(centre - 3.0 * sigma)); j <= int(std::floor(centre + 3.0 * sigma)); ++j) {
      const double w = weightAt(j - centre) / total;
      for (std::uint32_t i = 0; i < grid.width; ++i)
        for (int c = 0; c < channels; ++c)
          rows[(std::size_t(y) * grid.width + i) * channels + c] += w * samples[(std::size_t(j) * grid.width + i) * channels + c];
    }
  }
  for (std::uint32_t x = 0; x < width; ++x) {
    const double centre = (x + 0.5) * grid.n + grid.margin - 0.5;
    double total = 0.0;
    for (int i = int(std::ceil(centre - 3.0 * sigma)); i <= int(std::floor(centre + 3.0 * sigma)); ++i) total += weightAt(i - centre);
    for (int i = int(std::ceil(centre - 3.0 * sigma)); i <= int(std::floor(centre + 3.0 * sigma)); ++i) {
      const double w = weightAt(i - centre) / total;
      for (std::uint32_t y = 0; y < height; ++y)
        for (int c = 0; c < channels; ++c)
          rgba[(std::size_t(y) * width + x) * channels + c] += w * rows[(std::size_t(y) * grid.width + i) * channels + c];
    }
  }
  return rgba;
}

// One axis of the pixel filter: the samples pixel `p` takes along it and their weights (box: its
// own N, 1/N each; Gaussian: filterToPixels' normalised weights).
std::vector<std::pair<std::uint32_t, double>> axisWeights(std::uint32_t p, const Grid& grid,
                                                          const GroundTruthOptions& options) {
  std::vector<std::pair<std::uint32_t, double>> out;
  if (options.filter == PixelFilter::Box) {
    for (int k = 0; k < grid.n; ++k) out.push_back({p * grid.n + k + grid.margin, 1.0 / grid.n});
    return out;
  }
  const double sigma = options.gaussianSigmaPx * grid.n, centre = (p + 0.5) * grid.n + grid.margin - 0.5;
  double total = 0.0;
  for (int j = int(std::ceil(centre - 3.0 * sigma)); j <= int(std::floor(centre + 3.0 * sigma)); ++j) {
    const double o = j - centre, w = std::abs(o) <= 3.0 * sigma ? std::exp(-0.5 * o * o / (sigma * sigma)) : 0.0;
    out.push_back({std::uint32_t(j), w});
    total += w;
  }
  for (auto& [j, w] : out) w /= total;
  return out;
}

// The id layer: per pixel, the splat whose contribution a T, filtered as colour is, is largest
// (equal ones: the nearer); kNoSplat where none contributes.
std::vector<std::uint32_t> pixelIds(const Scene& scene, const View& view, const std::vector<Prepared>& splats,
                                    const Grid& grid, const Tiles& tiles, const GroundTruthOptions& options,
                                    std::size_t& evaluations) {
  const std::uint32_t width = scene.image.width, height = scene.image.height;
  const std::uint32_t tilesX = (grid.width + kTile - 1) / kTile;
  const bool over = scene.composite != Composite::Xray;
  std::vector<std::uint32_t> ids(std::size_t(width) * height, kNoSplat);
  const unsigned threads = threadCount(options.threads);
  std::vector<std::vector<Contribution>> alongOf(threads);
  std::vector<std::vector<std::pair<std::uint32_t, double>>> sumsOf(threads);
  std::vector<std::size_t> evaluationsOf(threads, 0);
  parallelForEach(height, threads, [&](std::size_t y, unsigned thread) {
    std::vector<Contribution>& along = alongOf[thread];
    std::vector<std::pair<std::uint32_t, double>>& sums = sumsOf[thread];
    const auto rows = axisWeights(std::uint32_t(y), grid, options);
    for (std::uint32_t x = 0; x < width; ++x) {
      sums.clear();
      const auto columns = axisWeights(x, grid, options);
      for (const auto& [j, wy] : rows)
        for (const auto& [i, wx] : columns) {
          const auto& list = tiles[(j / kTile) * tilesX + i / kTile];
          castRay(splats, list, sampleRay(view, grid, i, j), scene.kernel.type, over, along, evaluationsOf[thread]);
          double transmittance = 1.0;
          for (const Contribution& c : along) {
            const double share = wy * wx * c.value * (over ? transmittance : 1.0);
            auto it = std::find_if(sums.begin(), sums.end(), [&](const auto& e) { return e.first == c.splat; });
            if (it == sums.end()) sums.push_back({c.splat, share});
            else it->second += share;
            transmittance *= 1.0 - c.value;
          }
        }
      const std::pair<std::uint32_t, double>* best = nullptr;
      for (const auto& e : sums)
        if (e.second > 0.0 && (!best || e.second > best->second ||
                               (e.second == best->second && splats[e.first].depth < splats[best->first].depth)))
          best = &e;
      if (best) ids[y * width + x] = splats[best->first].index;
    }
  });
  for (std::size_t e : evaluationsOf) evaluations += e;
  return ids;
}

Grid gridFor(const Scene& scene, int n, const GroundTruthOptions& options) {
  Grid grid;
  grid.n = n;
  grid.margin = options.filter == PixelFilter::Gaussian ? int(std::ceil(3.0 * options.gaussianSigmaPx * n)) + 1 : 0;
  grid.width = scene.image.width * n + 2 * grid.margin;
  grid.height = scene.image.height * n + 2 * grid.margin;
  return grid;
}

// The pixels at N sub-samples per axis: premultiplied RGBA, and with `layers` the filtered sums
// of depth a T and normal a T after them (8 values a pixel).
std::vector<double> renderAt(const Scene& scene, const View& view, const std::vector<Prepared>& splats, int n,
                             bool layers, const GroundTruthOptions& options, GroundTruth& out, double progressBase,
                             double progressShare) {
  const Grid grid = gridFor(scene, n, options);
  out.rays += std::size_t(grid.width) * grid.height;
  const Tiles tiles = binSamples(view, splats, grid);
  const int channels = layers ? 8 : 4;
  const std::vector<double> samples =
      trace(scene, view, splats, grid, tiles, channels, options, out.evaluations, progressBase, progressShare);
  if (layers) out.id = pixelIds(scene, view, splats, grid, tiles, options, out.evaluations);
  return filterToPixels(samples, grid, scene, options, channels);
}

}  // namespace

GroundTruth renderGroundTruth(const Scene& scene, const GroundTruthOptions& options) {
  if (options.samples < 1 || options.samples > 64)
    throw Error("the reference's sub-samples per pixel axis is " + std::to_string(options.samples) +
                "; it must lie in [1, 64]");
  if (options.filter == PixelFilter::Gaussian && !(options.gaussianSigmaPx > 0.0 && options.gaussianSigmaPx <= 4.0))
    throw Error("the reference's Gaussian pixel filter has sigma " + std::to_string(options.gaussianSigmaPx) +
                " px; it must lie in (0, 4]");
  const View view = makeView(scene.camera, scene.image);
  std::vector<Prepared> splats;
  splats.reserve(scene.splats.size());
  for (std::size_t i = 0; i < scene.splats.size(); ++i) {
    const Splat& s = scene.splats[i];
    Prepared p;
    p.rel = s.position - view.eye;
    if (!(glm::dot(p.rel, view.forward) > view.nearDepth)) continue;
    // View-dependent colour in double, every degree the scene holds (the truth a cap departs from).
    p.color = viewColour64(scene, i, view.eye, scene.shDegree);
    p.alpha = s.alpha;
    p.index = std::uint32_t(i);
    p.depth = layerDepth(view, s.position);
    p.normal = layerNormal(scene, i, view.eye);
    if (!scene.shapes.empty()) {
      const SplatShape& shape = scene.shapes[i];
      p.ellipsoid = true;
      p.radius = std::max({shape.radii.x, shape.radii.y, shape.radii.z});
      for (int a = 0; a < 3; ++a) p.whiten[a] = glm::dvec3(shape.axes[a]) / double(shape.radii[a]);
      // The ray through the centre: from the eye, or the view axis's direction (orthographic).
      const glm::dvec3 c = view.projection == Projection::Orthographic ? view.forward : glm::normalize(p.rel);
      p.lambdaC = glm::length(glm::dvec3(glm::dot(p.whiten[0], c), glm::dot(p.whiten[1], c), glm::dot(p.whiten[2], c)));
    } else {
      p.radius = s.radius > 0.0f ? double(s.radius) : scene.kernel.radius;
    }
    splats.push_back(p);
  }
  GroundTruth out;
  out.width = scene.image.width;
  out.height = scene.image.height;
  out.samples = options.samples;
  const int half = options.samples / 2;
  const bool converge = options.convergence && half >= 1;
  const double share = converge ? 0.8 : 1.0;  // the N/2 pass costs a quarter as much
  std::vector<double> pixels = renderAt(scene, view, splats, options.samples, options.layers, options, out, 0.0, share);
  if (options.layers) {
    // Z = sum(depth a T) / sum(a T), 0 where nothing is drawn; N as composited (core/layers.h).
    const std::size_t count = std::size_t(out.width) * out.height;
    out.rgba.resize(count * 4);
    out.depth.resize(count);
    out.normal.resize(count * 3);
    for (std::size_t q = 0; q < count; ++q) {
      const double* v = &pixels[q * 8];
      std::copy(v, v + 4, &out.rgba[q * 4]);
      out.depth[q] = v[3] > 0.0 ? v[4] / v[3] : 0.0;
      std::copy(v + 5, v + 8, &out.normal[q * 3]);
    }
  } else {
    out.rgba = std::move(pixels);
  }
  if (converge) {
    const std::vector<double> coarse = renderAt(scene, view, splats, half, false, options, out, share, 1.0 - share);
    double sum = 0.0;
    for (std::size_t i = 0; i < coarse.size(); ++i) {
      const double d = std::abs(coarse[i] - out.rgba[i]);
      out.convergenceMax = std::max(out.convergenceMax, d);
      sum += d * d;
    }
    out.convergenceRms = coarse.empty() ? 0.0 : std::sqrt(sum / double(coarse.size()));
  }
  return out;
}

}  // namespace psplat::ref

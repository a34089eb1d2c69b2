#include "scenes/loaders/classification.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "model/ellipsoid.h"
#include "model/error.h"

namespace psplat {

template <typename T>
T Ramp<T>::operator()(double at) const {
  if (x.empty()) return T(0);
  if (at <= x.front()) return y.front();
  if (at >= x.back()) return y.back();
  const std::size_t hi = std::size_t(std::upper_bound(x.begin(), x.end(), at) - x.begin());
  const double w = (at - x[hi - 1]) / (x[hi] - x[hi - 1]);
  return T(y[hi - 1] + (y[hi] - y[hi - 1]) * float(w));
}
template struct Ramp<float>;
template struct Ramp<glm::vec3>;

glm::vec3 Shading::shade(const glm::vec3& color, const glm::vec3& normal) const {
  const double lambert = std::fabs(glm::dot(glm::dvec3(normal), glm::normalize(light)));
  return glm::clamp(color * float(ambient + diffuse * lambert), 0.0f, 1.0f);
}

namespace {

// Otsu's threshold over a histogram: the bin boundary that maximises between-class variance.
double otsu(const std::vector<double>& histogram, double lo, double binWidth) {
  double total = 0.0, sum = 0.0;
  for (std::size_t i = 0; i < histogram.size(); ++i) {
    total += histogram[i];
    sum += double(i) * histogram[i];
  }
  double weightBelow = 0.0, sumBelow = 0.0, best = -1.0;
  std::size_t bestBin = 0;
  for (std::size_t i = 0; i + 1 < histogram.size(); ++i) {
    weightBelow += histogram[i];
    sumBelow += double(i) * histogram[i];
    const double weightAbove = total - weightBelow;
    if (weightBelow == 0.0 || weightAbove == 0.0) continue;
    const double meanBelow = sumBelow / weightBelow, meanAbove = (sum - sumBelow) / weightAbove;
    const double variance = weightBelow * weightAbove * (meanBelow - meanAbove) * (meanBelow - meanAbove);
    if (variance > best) {
      best = variance;
      bestBin = i;
    }
  }
  return lo + double(bestBin + 1) * binWidth;
}

double largestSpacing(const Volume& v) { return std::max({v.spacing.x, v.spacing.y, v.spacing.z}); }
double smallestSpacing(const Volume& v) { return std::min({v.spacing.x, v.spacing.y, v.spacing.z}); }

// Whether the kernel needs an ellipsoid: spacings that differ by more than 1e-6 relative, or axes
// that are not orthonormal (to 1e-6).
bool anisotropic(const Volume& v) {
  if (largestSpacing(v) - smallestSpacing(v) > 1e-6 * largestSpacing(v)) return true;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(glm::length(v.axes[a]) - 1.0) > 1e-6) return true;
    for (int b = a + 1; b < 3; ++b)
      if (std::abs(glm::dot(v.axes[a], v.axes[b])) > 1e-6 * glm::length(v.axes[a]) * glm::length(v.axes[b])) return true;
  }
  return false;
}

}  // namespace

TransferFunction defaultTransferFunction(const Volume& volume) {
  TransferFunction tf;
  float lo = INFINITY, hi = -INFINITY;
  for (std::size_t n = 0; n < volume.count(); ++n) {
    const float v = volume.samples[n * volume.components];
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (!(hi > lo)) {  // constant (or empty) data: nothing to separate; everything stays transparent
    tf.opacity = {{0.0}, {0.0f}};
    tf.color = {{0.0}, {glm::vec3(1.0f)}};
    tf.gradientOpacity = {{0.0}, {1.0f}};
    return tf;
  }
  constexpr std::size_t kBins = 256;
  const double width = (double(hi) - double(lo)) / kBins;
  std::vector<double> histogram(kBins, 0.0);
  for (std::size_t n = 0; n < volume.count(); ++n) {
    const double v = volume.samples[n * volume.components];
    histogram[std::min(kBins - 1, std::size_t((v - lo) / width))] += 1.0;
  }
  const double t = otsu(histogram, lo, width);
  // 99th percentile of the samples above t.
  double above = 0.0;
  const std::size_t first = std::min(kBins - 1, std::size_t((t - lo) / width));
  for (std::size_t i = first; i < kBins; ++i) above += histogram[i];
  double p99 = hi, seen = 0.0;
  for (std::size_t i = first; i < kBins; ++i) {
    seen += histogram[i];
    if (seen >= 0.99 * above) {
      p99 = lo + double(i + 1) * width;
      break;
    }
  }
  p99 = std::max(p99, t + width);
  tf.opacity = {{t, t + 0.25 * (p99 - t)}, {0.0f, 0.8f}};
  tf.color = {{t, 0.5 * (t + p99), p99},
              {glm::vec3(0.85f, 0.45f, 0.35f), glm::vec3(0.95f, 0.8f, 0.65f), glm::vec3(1.0f)}};
  tf.gradientOpacity = {{0.0, (p99 - t) / (4.0 * largestSpacing(volume))}, {0.0f, 1.0f}};
  return tf;
}

namespace {

// [[x, y], ...] with increasing x; y read by `value`.
template <typename T, typename ReadValue>
Ramp<T> parseRamp(const JsonFields& f, const char* key, ReadValue value) {
  const nlohmann::json& list = f.array(key);
  if (list.empty()) f.fail(key, "must list at least one [x, value] point");
  Ramp<T> ramp;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string where = f.where(key) + "[" + std::to_string(i) + "]";
    const nlohmann::json& p = list[i];
    if (!p.is_array() || p.size() != 2 || !p[0].is_number())
      throw Error(where + " must be [x, value], got " + f.describe(p));
    const double x = p[0].get<double>();
    if (!std::isfinite(x)) throw Error(where + " has a non-finite x");
    if (!ramp.x.empty() && !(x > ramp.x.back()))
      throw Error(where + " has x = " + std::to_string(x) + "; the points' x must increase");
    ramp.x.push_back(x);
    ramp.y.push_back(value(p[1], where));
  }
  return ramp;
}

float unitNumber(const nlohmann::json& v, const std::string& where) {
  if (!v.is_number() || !(v.get<double>() >= 0.0 && v.get<double>() <= 1.0))
    throw Error(where + " must give a value in [0, 1], got " + v.dump());
  return v.get<float>();
}

float factorNumber(const nlohmann::json& v, const std::string& where) {
  if (!v.is_number() || !(v.get<double>() >= 0.0) || !std::isfinite(v.get<double>()))
    throw Error(where + " must give a finite factor >= 0, got " + v.dump());
  return v.get<float>();
}

glm::vec3 colorValue(const nlohmann::json& v, const std::string& where) {
  const glm::dvec3 c = jsonVec3(v, where + " colour");
  if (glm::any(glm::lessThan(c, glm::dvec3(0.0))) || glm::any(glm::greaterThan(c, glm::dvec3(1.0))))
    throw Error(where + " colour must lie in [0, 1] per channel");
  return glm::vec3(c);
}

}  // namespace

TransferFunction parseTransferFunction(const JsonFields& f, TransferFunction tf) {
  f.allowOnly({"color", "opacity", "gradient_opacity", "threshold", "max_splats"});
  if (f.has("color")) tf.color = parseRamp<glm::vec3>(f, "color", colorValue);
  if (f.has("opacity")) tf.opacity = parseRamp<float>(f, "opacity", unitNumber);
  if (f.has("gradient_opacity")) tf.gradientOpacity = parseRamp<float>(f, "gradient_opacity", factorNumber);
  tf.threshold = f.number("threshold", tf.threshold);
  if (tf.threshold < 0.0) f.fail("threshold", "is negative; it must be >= 0");
  tf.maxSplats = f.count("max_splats", std::uint32_t(tf.maxSplats), 1, 100000000);
  return tf;
}

Shading parseShading(const JsonFields& f) {
  f.allowOnly({"light", "ambient", "diffuse"});
  Shading s;
  s.light = f.vec3("light", s.light);
  if (!(glm::length(s.light) > 0.0)) f.fail("light", "must be a non-zero direction");
  s.ambient = f.number("ambient", s.ambient);
  s.diffuse = f.number("diffuse", s.diffuse);
  if (s.ambient < 0.0 || s.diffuse < 0.0) f.fail(s.ambient < 0.0 ? "ambient" : "diffuse", "must be >= 0");
  return s;
}

void classifyVolume(const Volume& v, const TransferFunction& tf, const Shading& shading, Scene& scene) {
  const std::size_t nx = v.size[0], ny = v.size[1], nz = v.size[2];
  // Central differences (one-sided at the faces) in world units along each axis.
  auto gradient = [&](std::size_t i, std::size_t j, std::size_t k) {
    const std::array<std::size_t, 3> at{i, j, k}, n{nx, ny, nz};
    glm::dvec3 g(0.0);
    for (int a = 0; a < 3; ++a) {
      if (n[a] < 2) continue;
      std::array<std::size_t, 3> lo = at, hi = at;
      if (at[a] > 0) --lo[a];
      if (at[a] + 1 < n[a]) ++hi[a];
      const double d = double(v.at(hi[0], hi[1], hi[2])) - double(v.at(lo[0], lo[1], lo[2]));
      g += v.axes[a] * (d / (double(hi[a] - lo[a]) * v.spacing[a]));
    }
    return g;
  };
  struct Candidate {
    std::size_t i, j, k;
    float t;
  };
  std::vector<Candidate> kept;
  for (std::size_t k = 0; k < nz; ++k)
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t i = 0; i < nx; ++i) {
        const float opacity = tf.opacity(v.at(i, j, k));
        if (!(opacity > 0.0f)) continue;
        const float t = opacity * tf.gradientOpacity(glm::length(gradient(i, j, k)));
        if (t > tf.threshold) kept.push_back({i, j, k, t});
      }
  const std::size_t above = kept.size();
  if (kept.size() > tf.maxSplats) {
    std::vector<float> ts(kept.size());
    for (std::size_t n = 0; n < kept.size(); ++n) ts[n] = kept[n].t;
    std::nth_element(ts.begin(), ts.begin() + std::ptrdiff_t(tf.maxSplats - 1), ts.end(), std::greater<float>());
    const float cutoff = ts[tf.maxSplats - 1];
    std::size_t atCutoff = 0;
    for (std::size_t n = 0; n < tf.maxSplats; ++n) atCutoff += ts[n] == cutoff;
    std::vector<Candidate> top;
    top.reserve(tf.maxSplats);
    for (const Candidate& c : kept) {
      if (c.t > cutoff) {
        top.push_back(c);
      } else if (c.t == cutoff && atCutoff > 0) {
        top.push_back(c);
        --atCutoff;
      }
    }
    kept.swap(top);
    scene.warnings.push_back(v.origin + ": " + std::to_string(above) + " voxels have t above the threshold " +
                             std::to_string(tf.threshold) + "; kept the " + std::to_string(kept.size()) +
                             " with the largest t (transfer_function.max_splats)");
  }
  if (kept.empty())
    scene.warnings.push_back(v.origin + ": no voxel has t = F(gradient, density) above the threshold " +
                             std::to_string(tf.threshold) + "; the scene has no splats and renders empty");
  // Anisotropic sampling: every splat's kernel is the ellipsoid that covers kKernelSpacings
  // samples along each axis, the map [axes[0] s0, axes[1] s1, axes[2] s2] * kKernelSpacings of the
  // unit ball, and the scene's spacing the finest one. Isotropic: the kernel's sphere.
  const bool ellipsoids = anisotropic(v);
  std::optional<SplatShape> shape;
  if (ellipsoids) {
    const glm::dmat3 map(v.axes[0] * (v.spacing.x * kKernelSpacings), v.axes[1] * (v.spacing.y * kKernelSpacings),
                         v.axes[2] * (v.spacing.z * kKernelSpacings));
    std::string why;
    shape = shapeFromLinearMap(map, &why);
    if (!shape)
      throw Error(v.origin + ": the volume's axes scaled by its spacings make no 3D kernel: the map " + why);
  }
  const std::size_t first = scene.splats.size();
  scene.splats.reserve(scene.splats.size() + kept.size());
  for (const Candidate& c : kept) {
    const glm::dvec3 g = gradient(c.i, c.j, c.k);
    const double length = glm::length(g);
    Splat s;
    s.position = v.world(double(c.i), double(c.j), double(c.k));
    s.normal = length > 0.0 ? glm::vec3(-g / length) : glm::vec3(0.0f);  // outward: toward lower density
    s.color = shading.shade(tf.color(v.at(c.i, c.j, c.k)), s.normal);
    s.alpha = std::min(1.0f, c.t);
    if (shape) s.radius = float(largestRadius(*shape));
    scene.splats.push_back(s);
  }
  scene.spacing = ellipsoids ? smallestSpacing(v) : largestSpacing(v);
  scene.kernel.radius = kKernelSpacings * scene.spacing;
  if (shape && !kept.empty()) {
    addSphereShapes(scene, first);  // splats already in the scene become spheres
    scene.shapes.insert(scene.shapes.end(), kept.size(), *shape);
  } else {
    completeShapes(scene);
  }
}

}  // namespace psplat

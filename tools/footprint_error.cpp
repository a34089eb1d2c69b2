// The paper's Section 6 measured on the device: the footprint mappings' error against the exact
// line integral over off-axis angle and distance (the data of its Fig. 13), the extent ratio
// 1/cos(phi) and the t ratio of Eq. 27 read off rendered footprints, and Eq. 26 derived exactly.
// A measuring tool for docs/kernels.md, not a test:
//   build/psplat_footprint_error [--image FILE.png]
// prints markdown tables; --image writes the footprints at 0, 15, 30 and 45 degrees, one row
// per mapping. The device is the one psplat picks (llvmpipe without a GPU).
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/footprint.h"
#include "core/primitive.h"
#include "app/flythrough.h"
#include "app/image_io.h"
#include "app/render.h"
#include "model/error.h"

using namespace psplat;

namespace {

constexpr double kRadiusPx = 16.0;  // the plane-mapped footprint's radius on screen
constexpr int kHeight = 64;

// One Gaussian splat of radius 1 at `distance` kernel radii from the eye, `phiDeg` off the
// axis toward image +x, with the focal length chosen so that its plane footprint is 16 px.
Scene offAxisSplat(double phiDeg, double distance) {
  const double phi = phiDeg * M_PI / 180.0;
  const double depth = distance * std::cos(phi);
  const double focal = kRadiusPx * depth;  // R = f r / d with r = 1
  Scene scene;
  scene.name = "off-axis splat";
  scene.camera.eye = {0, 0, 0};
  scene.camera.target = {0, 0, 1};
  scene.camera.up = {0, -1, 0};
  scene.camera.fovYDeg = 2.0 * std::atan(0.5 * kHeight / focal) * 180.0 / M_PI;
  scene.camera.nearDepth = 1e-3;
  // Wide enough for the centre at f tan(phi) plus the stretched footprint.
  const double half = focal * std::tan(phi) + 3.0 * kRadiusPx + 8.0;
  scene.image = {std::uint32_t(2.0 * std::ceil(half)), std::uint32_t(kHeight)};
  scene.kernel = {KernelType::Gaussian, 1.0};
  Splat s;
  s.position = {distance * std::sin(phi), 0.0, depth};
  s.alpha = 1.0f;
  scene.splats = {s};
  return scene;
}

glm::dvec3 pixelRay(const Scene& scene, double focal, double x, double y) {
  return glm::normalize(glm::dvec3(x + 0.5 - 0.5 * scene.image.width, y + 0.5 - 0.5 * scene.image.height, focal));
}

struct Measured {
  double maxError = 0.0;  // max |alpha - exact| over the image
  double radialSpread = 0.0, tangentialSpread = 0.0;
  ImageData image;
};

Measured measure(Context& ctx, const Scene& scene, FootprintMode mapping) {
  RenderOptions options;
  options.aa = AAMode::None;
  options.footprint = mapping;
  options.composite = Composite::Xray;
  options.format = TargetFormat::Rgba32f;
  Measured m;
  m.image = renderScene(ctx, scene, options).image;
  const double focal = makeView(scene.camera, scene.image).focalPx;
  const glm::dvec3 c = scene.splats[0].position;
  double sum = 0.0, sx = 0.0, sy = 0.0;
  for (std::uint32_t y = 0; y < m.image.height; ++y)
    for (std::uint32_t x = 0; x < m.image.width; ++x) {
      const glm::dvec3 w = pixelRay(scene, focal, x, y);
      const double b = glm::length(c - glm::dot(c, w) * w);  // the exact line integral's distance
      const double exact = footprintValue(KernelType::Gaussian, b);
      const double a = m.image.rgba[(std::size_t(y) * m.image.width + x) * 4 + 3];
      m.maxError = std::max(m.maxError, std::abs(a - exact));
      sum += a, sx += a * (x + 0.5), sy += a * (y + 0.5);
    }
  const double cx = sx / sum, cy = sy / sum;
  for (std::uint32_t y = 0; y < m.image.height; ++y)
    for (std::uint32_t x = 0; x < m.image.width; ++x) {
      const double a = m.image.rgba[(std::size_t(y) * m.image.width + x) * 4 + 3];
      m.radialSpread += a * (x + 0.5 - cx) * (x + 0.5 - cx) / sum;
      m.tangentialSpread += a * (y + 0.5 - cy) * (y + 0.5 - cy) / sum;
    }
  m.radialSpread = std::sqrt(m.radialSpread), m.tangentialSpread = std::sqrt(m.tangentialSpread);
  return m;
}

// u with footprintValue(u) = value, by bisection (the footprint falls monotonically).
double invertFootprint(double value) {
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (footprintValue(KernelType::Gaussian, mid) > value ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Eq. 26 exactly, in 2D: a segment of length ext centred at depth z, phi off the axis, kept
// parallel to the view plane (approx) or turned to face its centre ray (corr), projected onto
// the view plane at distance D: returns dy_corr / dy_approx.
double turnedOverTranslated(double phi, double z, double ext) {
  const double x = z * std::tan(phi), h = 0.5 * ext;
  const double corr = (x + h * std::cos(phi)) / (z - h * std::sin(phi)) - (x - h * std::cos(phi)) / (z + h * std::sin(phi));
  const double approx = ext / z;
  return corr / approx;
}

}  // namespace

int main(int argc, char** argv) {
  std::string imagePath;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--image" && i + 1 < argc) imagePath = argv[++i];
    else {
      std::fprintf(stderr, "usage: psplat_footprint_error [--image FILE.png]\n");
      return 2;
    }
  }
  try {
    auto ctx = Context::create(contextOptionsFromEnvironment());
    std::printf("device: %s\n\n", ctx->deviceName().c_str());
    const std::vector<double> angles{0, 5, 10, 15, 20, 25, 30, 35, 40, 45};
    const std::vector<double> distances{4, 8, 16, 64};
    const FootprintMode mappings[] = {FootprintMode::Plane, FootprintMode::Ray, FootprintMode::Exact};

    // 1. Max error of each mapping against the exact line integral (alpha 1, Gaussian).
    std::vector<std::vector<std::vector<Measured>>> all(3);
    for (int m = 0; m < 3; ++m) {
      all[m].resize(angles.size());
      for (std::size_t a = 0; a < angles.size(); ++a)
        for (double d : distances) {
          std::fprintf(stderr, "%s %g deg %g radii\n", toString(mappings[m]), angles[a], d);
          all[m][a].push_back(measure(*ctx, offAxisSplat(angles[a], d), mappings[m]));
        }
    }
    for (int m = 0; m < 3; ++m) {
      std::printf("max |alpha - exact line integral|, `--footprint %s` (rows: angle off axis; columns: distance in kernel radii)\n\n",
                  toString(mappings[m]));
      std::printf("| angle |");
      for (double d : distances) std::printf(" %g |", d);
      std::printf("\n|---:|");
      for (std::size_t i = 0; i < distances.size(); ++i) std::printf("---:|");
      std::printf("\n");
      for (std::size_t a = 0; a < angles.size(); ++a) {
        std::printf("| %g |", angles[a]);
        for (std::size_t i = 0; i < distances.size(); ++i) std::printf(" %.2g |", all[m][a][i].maxError);
        std::printf("\n");
      }
      std::printf("\n");
    }

    // 2. The radial stretch read off the images, against 1/cos(phi).
    std::printf("radial / tangential spread of the footprint, relative to plane's (distance 16 radii)\n\n");
    std::printf("| angle | 1/cos | ray radial | exact radial | ray tangential | exact tangential |\n|---:|---:|---:|---:|---:|---:|\n");
    for (std::size_t a = 0; a < angles.size(); ++a) {
      const Measured &p = all[0][a][2], &r = all[1][a][2], &e = all[2][a][2];
      std::printf("| %g | %.4f | %.4f | %.4f | %.4f | %.4f |\n", angles[a], 1.0 / std::cos(angles[a] * M_PI / 180.0),
                  r.radialSpread / p.radialSpread, e.radialSpread / p.radialSpread,
                  r.tangentialSpread / p.tangentialSpread, e.tangentialSpread / p.tangentialSpread);
    }

    // 3. Eq. 27's t ratio at the footprint's edge, read off the images: on the axis, the pixel
    // of the centre row nearest u = 0.95 in the exact image; t_corr / t_approx = u_exact / u_ray.
    std::printf("\nEq. 27 at the footprint's edge on the axis: t_corr / t_approx = u_exact / u_ray, read off the images,\n"
                "against cos(theta), theta the pixel ray's angle to the centre ray\n\n");
    std::printf("| distance (radii) | read off images | cos(theta) |\n|---:|---:|---:|\n");
    for (std::size_t i = 0; i < distances.size(); ++i) {
      const Measured &r = all[1][0][i], &e = all[2][0][i];
      const std::uint32_t row = kHeight / 2;
      double best = 2.0;
      std::uint32_t column = 0;
      for (std::uint32_t x = e.image.width / 2; x < e.image.width; ++x) {
        const double a = e.image.rgba[(std::size_t(row) * e.image.width + x) * 4 + 3];
        if (a <= 0.0) break;
        const double u = invertFootprint(a);
        if (std::abs(u - 0.95) < std::abs(best - 0.95)) best = u, column = x;
      }
      const double uRay = invertFootprint(r.image.rgba[(std::size_t(row) * r.image.width + column) * 4 + 3]);
      const Scene scene = offAxisSplat(0.0, distances[i]);
      const double focal = makeView(scene.camera, scene.image).focalPx;
      const glm::dvec3 w = pixelRay(scene, focal, column, row);
      std::printf("| %g | %.5f | %.5f |\n", distances[i], best / uRay, w.z);
    }

    // 4. Eq. 26 exactly: the paper's setting, a 256^3 volume, phi_c = 30 degrees, ext = 2.
    std::printf("\nEq. 26 exactly: dy_corr / dy_approx for a kernel of extent 2 voxels at depth z voxels, phi off the axis\n\n");
    std::printf("| z (rows), phi (columns) | 0 | 10 | 20 | 30 |\n|---:|---:|---:|---:|---:|\n");
    for (double z : {2.0, 4.0, 8.0, 32.0, 256.0}) {
      std::printf("| %g |", z);
      for (double phi : {0.0, 10.0, 20.0, 30.0}) std::printf(" %.4f |", turnedOverTranslated(phi * M_PI / 180.0, z, 2.0));
      std::printf("\n");
    }
    std::printf("\nfirst order (z >> ext): 1/cos(phi) = 1.1547 at 30 degrees\n");

    if (!imagePath.empty()) {
      // Footprints at 0, 15, 30, 45 degrees, 8 radii away: crops of 64 x 64 around each centre,
      // one row per mapping, alpha as grey.
      const double shown[] = {0, 15, 30, 45};
      ImageData out;
      out.width = 4 * 64, out.height = 3 * 64;
      out.rgba.assign(std::size_t(out.width) * out.height * 4, 0.0f);
      for (int m = 0; m < 3; ++m)
        for (int a = 0; a < 4; ++a) {
          const Scene scene = offAxisSplat(shown[a], 8.0);
          const Measured r = measure(*ctx, scene, mappings[m]);
          const double focal = makeView(scene.camera, scene.image).focalPx;
          const int cx = int(0.5 * scene.image.width + focal * std::tan(shown[a] * M_PI / 180.0));
          for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 64; ++x) {
              const int sx = cx - 32 + x;
              if (sx < 0 || sx >= int(r.image.width)) continue;
              const float v = r.image.rgba[(std::size_t(y) * r.image.width + sx) * 4 + 3];
              float* o = &out.rgba[((std::size_t(m) * 64 + y) * out.width + a * 64 + x) * 4];
              o[0] = o[1] = o[2] = v, o[3] = 1.0f;
              if (x == 0 || y == 0) o[0] = o[1] = o[2] = 0.35f;  // grid lines between crops
            }
        }
      writePng(imagePath, enlarge(out, 2));
      std::fprintf(stderr, "wrote %s\n", imagePath.c_str());
    }
    return 0;
  } catch (const Error& e) {
    std::fprintf(stderr, "psplat_footprint_error: %s\n", e.what());
    return 1;
  }
}

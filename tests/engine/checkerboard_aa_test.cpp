// Section 4's anti-aliasing, measured on the paper's Fig. 7 checkerboard.
//
// The measure: the energy of the reconstructed image above the pixel Nyquist frequency, in the
// region beyond k. That energy is what sampling at the pixel grid folds back as aliasing. To
// see the reconstructed image itself, the same view is rendered at 4x resolution with the
// spacing divided by 4: k = f*s is then unchanged, every footprint keeps its physical screen
// size and attenuation, and the 4x image samples exactly the signal the 1x image samples.
// Its 2D spectrum (green channel: 0 on red squares, 1 on white; mean removed, Hann window)
// is split at 0.5 cycles per 1x pixel.
#include <complex>
#include <vector>

#include "app/flythrough.h"
#include "core/metrics.h"
#include "engine_fixture.h"
#include "model/ellipsoid.h"
#include "scenes/generators.h"

namespace psplat::test {
namespace {

using metrics::Rect;

// Rows and columns of the 1x image whose pixel rays hit the sheet beyond k (with 10% margin).
Rect regionBeyondK(const Scene& scene, const CheckerboardParams& board) {
  const View view = makeView(scene.camera, scene.image);
  const double k = kDistance(view.focalPx, scene.spacing);
  auto hit = [&](double px, double py, glm::dvec3& point) {
    const glm::dvec3 dir = view.forward + (px - 0.5 * view.width) / view.focalPx * view.right +
                           (py - 0.5 * view.height) / view.focalPx * view.down;
    if (dir.y >= 0.0) return -1.0;
    const double t = -view.eye.y / dir.y;  // eye-space depth, since dot(dir, forward) = 1
    point = view.eye + t * dir;
    return t;
  };
  Rect r{0, -1, 0, -1};
  glm::dvec3 p(0.0);
  for (int y = 0; y < int(scene.image.height); ++y) {
    const double t = hit(0.5 * view.width, y + 0.5, p);
    const bool beyond = t > 1.1 * k && p.x >= 2.0 && p.x <= board.columns - 3.0;
    if (beyond && r.y0 < 0) r.y0 = y;
    if (beyond) r.y1 = y + 1;
  }
  // Columns: where the farthest row still lies on the sheet.
  r.x0 = int(scene.image.width);
  for (int x = 0; x < int(scene.image.width); ++x) {
    hit(x + 0.5, r.y0 + 0.5, p);
    if (p.z >= 2.0 && p.z <= board.rows - 3.0) {
      r.x0 = std::min(r.x0, x);
      r.x1 = x + 1;
    }
  }
  return r;
}

// The fraction of a region's power above `cutoff` cycles per pixel of this image, green channel
// (0 on red squares, 1 on white): core/metrics.h's measure.
double powerAbove(const ImageData& image, Rect r, double cutoff) {
  return metrics::powerAbove(metrics::toDoubles(image.rgba), image.width, r, 1, cutoff);
}

// The fraction of the region's power above the 1x pixel Nyquist frequency, measured on the
// reconstructed image: the scene rendered at kFactor times the resolution with the spacing
// divided by kFactor (so k = f s, every footprint's physical screen size and attenuation, and
// the EWA / Mip filters' width in 1x pixels all stay as they are).
constexpr int kFactor = 4;
double powerAboveNyquist(RenderTest& test, const Scene& base, Rect region, AAMode aa,
                         TargetFormat format = TargetFormat::Rgba16) {
  Scene fine = base;
  fine.image = {base.image.width * kFactor, base.image.height * kFactor};
  fine.spacing = base.spacing / kFactor;
  const Rect fineRegion{region.x0 * kFactor, region.y0 * kFactor, region.x1 * kFactor, region.y1 * kFactor};
  RenderOptions options;
  options.format = format;
  options.aa = aa;
  options.filterScale = kFactor;
  return powerAbove(test.renderImage(fine, options), fineRegion, 0.5 / kFactor);
}

const AAMode kSchemes[] = {AAMode::None, AAMode::Swan, AAMode::Ewa, AAMode::Mip};

// The default checkerboard at 128 x 128, and the band of its image beyond k.
struct BoardBeyondK {
  Scene scene;
  Rect region;
};
BoardBeyondK checkerboardBeyondK() {
  CheckerboardParams board;
  BoardBeyondK b;
  generateCheckerboard(board, b.scene);
  b.scene.image = {128, 128};
  b.region = regionBeyondK(b.scene, board);
  return b;
}

TEST_F(RenderTest, SwanLeavesMarkedlyLessEnergyAboveNyquistBeyondK) {
  const auto [base, region] = checkerboardBeyondK();
  ASSERT_GT(region.y1 - region.y0, 15) << "the view must show a band beyond k";
  ASSERT_GT(region.x1 - region.x0, 15);
  double power[4];
  for (AAMode aa : kSchemes) {
    power[int(aa)] = powerAboveNyquist(*this, base, region, aa);
    RecordProperty(std::string("power_above_nyquist_") + toString(aa), std::to_string(power[int(aa)]));
    std::printf("checkerboard beyond k, rows %d-%d cols %d-%d: power above Nyquist %s %.4f\n", region.y0, region.y1,
                region.x0, region.x1, toString(aa), power[int(aa)]);
  }
  EXPECT_GT(power[int(AAMode::None)], 0.05) << "standard splatting should alias here";
  EXPECT_LT(power[int(AAMode::Swan)], 0.25 * power[int(AAMode::None)]);
  EXPECT_LT(power[int(AAMode::Ewa)], 0.25 * power[int(AAMode::None)]);
  EXPECT_LT(power[int(AAMode::Mip)], power[int(AAMode::None)]);
}

// Fig. 9's claim: flying toward the horizon, the far field flickers with standard splatting and
// varies smoothly with the anti-aliasing. The measure is the mean change of a pixel of one
// column, in the far half of the rows beyond k, from one frame to the next, the camera moving a
// quarter spacing a frame.
TEST_F(RenderTest, SwanFlickersMarkedlyLessBeyondKDuringAFlyThrough) {
  const auto [scene, region] = checkerboardBeyondK();
  FlythroughPath path;
  path.frames = 20;
  path.step = {0.25, 0.0, 0.0};
  path.column = scene.image.width / 2;
  path.rowBegin = region.y0;
  path.rowEnd = (region.y0 + region.y1) / 2;
  double flicker[4];
  for (AAMode aa : kSchemes) {
    RenderOptions options;
    options.aa = aa;
    flicker[int(aa)] = renderFlythrough(sharedContext(), scene, options, path).temporalVariation;
    std::printf("checkerboard beyond k: mean change per frame %s %.4f\n", toString(aa), flicker[int(aa)]);
  }
  EXPECT_GT(flicker[int(AAMode::None)], 0.005);
  EXPECT_LT(flicker[int(AAMode::Swan)], flicker[int(AAMode::None)] / 3.0);
  EXPECT_LT(flicker[int(AAMode::Ewa)], flicker[int(AAMode::None)] / 3.0);
  EXPECT_LT(flicker[int(AAMode::Mip)], flicker[int(AAMode::None)]);
}

// A grazing sheet nearer than k: flat Gaussians (2 spacings wide, 0.06 thick) on the plane
// y = 0, in rows of alternating colour across the view, seen from 2.5 spacings above. A row
// at depth z is f s h / z^2 pixels thick: 1.6 px at z = 10, 0.18 px at z = 30, all nearer
// than k = f s = 64.
// The paper's rule never acts here; EWA's and Mip's screen filters do.
Scene grazingSheet() {
  Scene scene;
  scene.name = "grazing sheet";
  scene.image = {128, 128};
  scene.camera.eye = {0.0, 2.5, 0.0};
  scene.camera.target = {0.0, 0.0, 30.0};
  scene.camera.up = {0.0, 1.0, 0.0};
  scene.camera.fovYDeg = 90.0;
  scene.camera.nearDepth = 0.1;
  scene.spacing = 1.0;
  scene.kernel = {KernelType::Gaussian, 2.0};
  for (int row = 2; row < 63; ++row)
    for (int column = -40; column <= 40; ++column) {
      Splat s;
      s.position = {double(column), 0.0, double(row)};
      s.color = row % 2 ? glm::vec3(1.0f) : glm::vec3(0.9f, 0.1f, 0.1f);
      s.alpha = 1.0f;
      SplatShape shape;
      shape.axes[0] = {1, 0, 0}, shape.axes[1] = {0, 0, 1}, shape.axes[2] = {0, 1, 0};
      shape.radii = {2.0f, 2.0f, 0.06f};
      s.radius = 2.0f;
      scene.splats.push_back(s);
      scene.shapes.push_back(shape);
    }
  return scene;
}

// Rows of the 1x image whose middle-column ray meets the sheet between depths 10 and 60 (all
// nearer than k = 64); columns 32-96.
Rect grazingRegion(const Scene& scene) {
  const View view = makeView(scene.camera, scene.image);
  Rect r{32, -1, 96, -1};
  for (int y = 0; y < int(scene.image.height); ++y) {
    const glm::dvec3 dir = view.forward + (y + 0.5 - 0.5 * view.height) / view.focalPx * view.down;
    if (dir.y >= 0.0) continue;
    const double z = (view.eye + dir * (-view.eye.y / dir.y)).z;
    if (z >= 10.0 && z <= 60.0) {
      if (r.y0 < 0) r.y0 = y;
      r.y1 = y + 1;
    }
  }
  return r;
}

TEST_F(RenderTest, OnAGrazingSheetBeforeKEwaAndMipFilterWhatSwanLeaves) {
  const Scene scene = grazingSheet();
  const Rect region = grazingRegion(scene);
  ASSERT_GT(region.y1 - region.y0, 10);
  double power[4], flicker[4];
  FlythroughPath path;
  path.frames = 20;
  path.step = {0.0, 0.0, 0.25};
  path.column = scene.image.width / 2;
  path.rowBegin = region.y0;
  path.rowEnd = region.y1;
  for (AAMode aa : kSchemes) {
    power[int(aa)] = powerAboveNyquist(*this, scene, region, aa);
    RenderOptions options;
    options.aa = aa;
    flicker[int(aa)] = renderFlythrough(sharedContext(), scene, options, path).temporalVariation;
    std::printf("grazing sheet before k, rows %d-%d: power above Nyquist %s %.4f, mean change per frame %.4f\n",
                region.y0, region.y1, toString(aa), power[int(aa)], flicker[int(aa)]);
  }
  EXPECT_GT(power[int(AAMode::None)], 0.05) << "the rows must alias in standard splatting";
  EXPECT_NEAR(power[int(AAMode::Swan)], power[int(AAMode::None)], 1e-9) << "before k swan is standard splatting";
  EXPECT_NEAR(flicker[int(AAMode::Swan)], flicker[int(AAMode::None)], 1e-9);
  EXPECT_LT(power[int(AAMode::Ewa)], 0.25 * power[int(AAMode::None)]);
  EXPECT_LT(flicker[int(AAMode::Ewa)], flicker[int(AAMode::None)] / 2.0);
  EXPECT_LT(power[int(AAMode::Mip)], power[int(AAMode::None)]);
  EXPECT_LT(flicker[int(AAMode::Mip)], flicker[int(AAMode::None)]);
}

// The paper's rule under orthographic projection (docs/antialiasing.md#orthographic-projection):
// no depth is k; m s, the pixels one spacing covers, is the same for every splat, and the rule
// widens every footprint to one pixel a spacing and attenuates by (m s)^2 once m s < 1. A
// checkerboard of 2-spacing squares seen straight down with parallel rays, 128 x 128, at m s =
// 1, 0.7, 0.4 and 0.3 (a period of 4, 2.8, 1.6 and 1.2 px), in the image's middle 64 x 64
// pixels, all on the board: its summed alpha (X-ray, rgba32f, over the analytic alpha F (r / s)^2
// a pixel, the same at every m); the 1x image's contrast (the green channel's RMS about its
// mean: signal while the period is above 2 px, all of it aliasing below, where a band-limited
// image is flat; a period of exactly 1 px would alias to a flat image of the wrong colour, which
// only the flicker sees); and its flicker along a zoom path (the height shrinks by 1% a frame for 20
// frames, so m s grows to 1.19 times its start; column 80, rows 32-96), the fly-through's code
// path with a camera a frame. The fraction of power above Nyquist the perspective tests report
// is 1 for every scheme here once the period is below 2 px (the board's only frequencies are then
// above it), so it measures nothing.
Scene orthoBoard(double ms) {
  CheckerboardParams board;
  board.square = 2;
  Scene scene;
  generateCheckerboard(board, scene);
  scene.image = {128, 128};
  const glm::dvec3 centre{0.5 * (board.columns - 1) + 0.25, 0.0, 0.5 * (board.rows - 1) + 0.25};
  scene.camera.eye = centre + glm::dvec3(0.0, 100.0, 0.0);
  scene.camera.target = centre;
  scene.camera.up = {0.0, 0.0, 1.0};
  scene.camera.projection = Projection::Orthographic;
  scene.camera.orthoHeight = 128.0 * scene.spacing / ms;  // m = 128 / height
  return scene;
}

double greenContrast(const ImageData& image, Rect r) {
  double sum = 0.0, squares = 0.0;
  const double n = double((r.x1 - r.x0) * (r.y1 - r.y0));
  for (int y = r.y0; y < r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x) {
      const double g = pixel(image, x, y, 1);
      sum += g;
      squares += g * g;
    }
  return std::sqrt(std::max(0.0, squares / n - (sum / n) * (sum / n)));
}

TEST_F(RenderTest, UnderOrthographicProjectionSwanKeepsTheEnergyAndRemovesTheAliasingOnceMsIsBelowOnePixel) {
  const Rect region{32, 32, 96, 96};
  constexpr int kRows = 4;
  const double msValues[kRows] = {1.0, 0.7, 0.4, 0.3};
  double contrast[kRows][4], flicker[kRows][4], energy[kRows][4];
  for (int i = 0; i < kRows; ++i) {
    const Scene scene = orthoBoard(msValues[i]);
    FlythroughPath path;
    path.column = 80;
    path.rowBegin = 32;
    path.rowEnd = 96;
    for (int f = 0; f < 20; ++f) {
      Camera c = scene.camera;
      c.orthoHeight /= 1.0 + 0.01 * f;
      path.cameras.push_back(c);
    }
    Scene xray = scene;
    xray.composite = Composite::Xray;
    const double analytic = footprintEnergy(scene.kernel.type) * std::pow(scene.kernel.radius / scene.spacing, 2);
    for (AAMode aa : kSchemes) {
      RenderOptions options;
      options.aa = aa;
      flicker[i][int(aa)] = renderFlythrough(sharedContext(), scene, options, path).temporalVariation;
      options.format = TargetFormat::Rgba32f;
      contrast[i][int(aa)] = greenContrast(renderImage(scene, options), region);
      const ImageData image = renderImage(xray, options);
      double sum = 0.0;
      for (int y = region.y0; y < region.y1; ++y)
        for (int x = region.x0; x < region.x1; ++x) sum += pixel(image, x, y, 3);
      energy[i][int(aa)] = sum / double((region.x1 - region.x0) * (region.y1 - region.y0)) / analytic;
      std::printf("orthographic board, m s = %.2f: %s summed alpha / analytic %.4f, contrast %.4f, "
                  "mean change per frame %.4f\n",
                  msValues[i], toString(aa), energy[i][int(aa)], contrast[i][int(aa)], flicker[i][int(aa)]);
    }
  }
  const int none = int(AAMode::None), swan = int(AAMode::Swan), ewa = int(AAMode::Ewa), mip = int(AAMode::Mip);
  // m s >= 1 on the whole path: one spacing covers a pixel, the rule does not act.
  EXPECT_EQ(contrast[0][swan], contrast[0][none]);
  EXPECT_EQ(flicker[0][swan], flicker[0][none]);
  for (int i = 0; i < kRows; ++i) {
    EXPECT_NEAR(energy[i][swan], 1.0, 0.02) << "m s = " << msValues[i];
    EXPECT_NEAR(energy[i][ewa], 1.0, 0.02) << "m s = " << msValues[i];
  }
  // Periods of 1.6 and 1.2 px: standard splatting aliases; the rule removes most of it.
  for (int i = 2; i < kRows; ++i) {
    SCOPED_TRACE(testing::Message() << "m s = " << msValues[i]);
    EXPECT_GT(contrast[i][none], 0.05);
    EXPECT_GT(flicker[i][none], 0.005);
    EXPECT_LT(contrast[i][swan], contrast[i][none] / 4.0);
    EXPECT_LT(flicker[i][swan], flicker[i][none] / 3.0);
    EXPECT_LT(contrast[i][ewa], contrast[i][none] / 4.0);
    EXPECT_LT(flicker[i][ewa], flicker[i][none] / 3.0);
    EXPECT_LT(flicker[i][mip], flicker[i][none]);
  }
}

}  // namespace
}  // namespace psplat::test

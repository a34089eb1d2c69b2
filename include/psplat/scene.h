// The scene model shared by the engine, the hardware model, the reference and the loaders: a
// camera, an image size, the volume's sample spacing `s`, a reconstruction kernel and a list of
// splats. Positions are float64 here; the engine keeps them on the device in float32 relative to
// the scene's centre. Part of psplat's public API (psplat/psplat.h includes it): types only,
// nothing here throws.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>


namespace psplat {

enum class KernelType : std::uint32_t { Gaussian = 0, Cubic = 1 };
// Anti-aliasing schemes and footprint mappings: core/splat_math.glsl defines each.
enum class AAMode : std::uint32_t { None = 0, Swan = 1, Ewa = 2, Mip = 3 };
enum class FootprintMode : std::uint32_t { Plane = 0, Ray = 1, Exact = 2 };
// Under: front to back, (1 - dst_alpha) src + dst; the same image as over up to rounding.
enum class Composite : std::uint32_t { Over = 0, Xray = 1, Under = 2 };
// The draw backend: point sprites and quads through the rasterizer, or compute-shader tiles.
enum class Backend : std::uint32_t { Raster = 0, Compute = 1 };
// The camera's projection (Camera::projection; core/splat_shared.h's PSPLAT_PROJECTION_*).
enum class Projection : std::uint32_t { Perspective = 0, Orthographic = 1 };

const char* toString(KernelType);
const char* toString(AAMode);
const char* toString(Composite);
const char* toString(FootprintMode);
const char* toString(Backend);
const char* toString(Projection);

struct Kernel {
  KernelType type = KernelType::Gaussian;
  double radius = 2.0;  // world-space extent r of the 3D kernel (its support radius)
};

struct Camera {
  glm::dvec3 eye{0.0, 0.0, -10.0};
  glm::dvec3 target{0.0, 0.0, 0.0};
  glm::dvec3 up{0.0, 1.0, 0.0};
  // Perspective (a pinhole: fovYDeg) or orthographic (parallel rays along the view direction:
  // the image's height covers orthoHeight world units, so m = height / orthoHeight pixels a world
  // unit at every depth, and a point x right and y down of the view axis lands at
  // (width/2 + principalOffset.x + m x, height/2 + principalOffset.y + m y)).
  Projection projection = Projection::Perspective;
  double fovYDeg = 60.0;  // perspective: full vertical field of view
  double orthoHeight = 0.0;  // orthographic: the world extent of the image's height, > 0
  double nearDepth = 0.01;  // splats whose centre depth is not beyond this are culled
  // The principal point (where the view direction meets the image) as an offset from the
  // image's centre, in pixels: x right, y down the image. A point at eye depth d, x right and y
  // down of the view axis lands at (width/2 + principalOffset.x + f x/d, height/2 +
  // principalOffset.y + f y/d). 0, 0 (the default; scene files and the command line leave it
  // there): the axis passes through the centre. A host's temporal anti-aliasing jitter or an
  // asymmetric (VR) frustum moves it (engine/host_view.h).
  glm::dvec2 principalOffset{0.0, 0.0};
};

struct ImageSize {
  std::uint32_t width = 256;
  std::uint32_t height = 256;
};

struct Splat {
  glm::dvec3 position{0.0};
  glm::vec3 color{1.0f};    // straight colour, linear
  float alpha = 1.0f;       // peak opacity of the footprint (its value at the centre)
  float radius = 0.0f;      // world-space kernel radius of this splat; 0: the scene kernel's
  glm::vec3 normal{0.0f};   // unit normal where the source has one (volumes, PLY); else zero
};

// An ellipsoidal kernel: its support (where the kernel is non-zero) is the ellipsoid
//   { position + sum_i t_i * radii[i] * axes[i] : t_1^2 + t_2^2 + t_3^2 < 1 }.
// For a Gaussian with covariance S the support is Mahalanobis distance 3, so radii are 3 sqrt of
// S's eigenvalues and axes its eigenvectors; a sphere of radius r is any orthonormal axes with
// radii (r, r, r). model/ellipsoid.h builds shapes from covariances, scales and rotations.
struct SplatShape {
  glm::vec3 axes[3]{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};  // unit and mutually orthogonal
  glm::vec3 radii{1.0f};                              // support semi-axes, world units, > 0
};

struct Scene {
  std::string name;  // file name or built-in name, for messages and stats
  Camera camera;
  ImageSize image;
  double spacing = 1.0;  // sample spacing s of Eq. 3 (world units)
  Kernel kernel;
  std::vector<Splat> splats;
  // Empty: every kernel is spherical (Splat::radius, or kernel.radius). Otherwise one shape per
  // splat, and each splat's radius is its shape's largest semi-axis (its bounding sphere).
  std::vector<SplatShape> shapes;
  // View-dependent colour, 3D Gaussian splatting's real spherical harmonics (docs/scene-format.md,
  // core/spherical_harmonics.glsl): shDegree 1 to 3, and per splat (shDegree + 1)^2 - 1
  // coefficients of red, green and blue, stored splat by splat, then coefficient by coefficient,
  // then channel by channel. A splat's colour seen in the direction d from the eye to its centre
  // is max(0, Splat::color + sum_i sh_i Y_i(d)): Splat::color is the degree-0 colour. shDegree 0
  // and sh empty: every splat's colour is Splat::color from every side.
  std::uint32_t shDegree = 0;
  std::vector<float> sh;
  // Render options a scene file may carry; command-line flags override them.
  AAMode aa = AAMode::Swan;
  Composite composite = Composite::Over;
  FootprintMode footprint = FootprintMode::Plane;
  Backend backend = Backend::Raster;
  std::uint32_t maxShDegree = 3;  // the highest degree of view-dependent colour drawn (render.sh_degree)
  // render.layers as the file gives it ("depth,normal,id", any of them; the loader checks the
  // names): the layers psplat render writes beside colour into an EXR. Empty: none.
  std::string layers;
  // Sentences for the user about a scene that loaded but may not show what they expect (an
  // empty classification, a raised threshold). The program prints them; loading still succeeds.
  std::vector<std::string> warnings;
};

}  // namespace psplat

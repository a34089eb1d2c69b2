// The splat primitive's mathematics, written once in the common subset of GLSL 4.50 and C++:
// the per-splat set-up of the vertex stage (Eq. 3 per splat, Eq. 4 and Eq. 12, the EWA and Mip
// filters, the sprite that covers the footprint), the per-pixel footprint coordinate of the
// fragment stage (the plane, ray and exact mappings, for spheres and ellipsoids) and its linear
// interpolation in the footprint table.
//
// shaders/splat.vert and splat.frag include it as GLSL with real = float; core/splat_math.h
// includes it twice into C++, with real = float for the hardware model (which must reproduce the
// GPU bit for bit) and with real = double for the reference. The includer defines `real`,
// `vec2`, `vec3`, `uint`, PSPLAT_PRECISE (GLSL's qualifier `precise`; empty in C++, so no
// header defines or undefines a host's `precise`) and PSPLAT_FN (`inline` in C++, empty in GLSL),
// and makes sqrt, min, max and abs visible. Rules that keep the two languages' float32 results
// identical: only + - * / and sqrt (correctly rounded on both sides), no dot() or length() (their
// order of summation is the implementation's), every intermediate PSPLAT_PRECISE (no fused
// multiply-add; in C++, -ffp-contract=off on every psplat target: psplat_exact_float), constants written
// real(x) with x exact in binary. docs/kernels.md derives every formula.

// What one splat hands the rasterizer and the fragment stage.
struct SplatSetup {
  real depth;       // eye-space z of the centre
  vec2 center;      // sub-pixel centre, pixels, origin upper left
  real k;           // this splat's k (Eq. 3 with its own spacing)
  real radius;      // sphere: screen radius R of the (widened) kernel in the plane mapping, px
  real cover;       // half the side of the sprite that covers the whole footprint, px
  real alphaScale;  // Eq. 12, or the EWA / Mip energy compensation
  // Ellipsoid, plane mapping: the support's screen conic, as the three projected semi-axes
  // t_i (px) and 1 / det(sum t_i t_i^T).
  vec2 t0;
  vec2 t1;
  vec2 t2;
  real invDet;
  // Ellipsoid, ray and exact mappings: the whitened centre ray A w_c and whitened screen axes A right,
  // A down (A maps the support onto the unit ball; w_c is the centre ray in pixel units),
  // depth / focal, and the whitened length of the unit centre ray |A w_c| / |w_c|.
  vec3 awc;
  vec3 ar;
  vec3 ad;
  real depthOverFocal;
  real lambdaC;
};

// The view and the frame's constants.
struct SplatFrame {
  vec3 right;
  vec3 down;
  vec3 forward;
  real width;
  real height;
  // The principal point, pixels from the upper-left corner: the image centre plus the camera's
  // principal offset (Camera::principalOffset), where the view axis meets the image. Every
  // projection to the screen and every ray through a pixel is taken about it.
  vec2 principal;
  real focal;         // D/p, pixels; orthographic: m, pixels a world unit
  real k;             // Eq. 3 for the scene's spacing; orthographic: m s, the pixels a spacing covers
  real kernelRadius;  // the scene kernel's radius: a splat of radius r has k_i = k r / kernelRadius
  real unitVariance;  // the kernel's per-axis variance in units of its radius squared
  real filterVariance;  // ewa / mip: the screen filter's variance, px^2
  uint projection;      // PSPLAT_PROJECTION_*
};

// Orthographic: every pixel's ray is parallel to the view axis, so the plane, ray and exact
// mappings are one (the plane mapping's formulas, exact there), and a splat's screen scale is m at
// every depth. The scale formulas below take `scaleDepth` where a perspective divides by the
// depth: the depth itself, or 1 in orthographic, where focal = m and k = m s make f / d and k / d
// into m and m s (docs/antialiasing.md derives the rule).
PSPLAT_FN bool parallelRays(SplatFrame f) { return f.projection == uint(PSPLAT_PROJECTION_ORTHOGRAPHIC); }

// The frame's constants from its push constants (core/splat_shared.h's FrameParams): the
// shaders' splatFrame(), and the hardware model's and the compute backend's from the same floats.
PSPLAT_FN SplatFrame splatFrameFrom(FrameParams p) {
  SplatFrame f;
  f.right = vec3(p.right.x, p.right.y, p.right.z);
  f.down = vec3(p.down.x, p.down.y, p.down.z);
  f.forward = vec3(p.forward.x, p.forward.y, p.forward.z);
  f.width = p.viewport.x;
  f.height = p.viewport.y;
  PSPLAT_PRECISE real halfWidth = real(0.5) * p.viewport.x;
  PSPLAT_PRECISE real halfHeight = real(0.5) * p.viewport.y;
  PSPLAT_PRECISE real principalX = halfWidth + p.principal.x;
  PSPLAT_PRECISE real principalY = halfHeight + p.principal.y;
  f.principal = vec2(principalX, principalY);
  f.focal = p.viewport.z;
  f.k = p.viewport.w;
  f.kernelRadius = p.lut.y;
  f.unitVariance = p.lut.z;
  f.filterVariance = p.filterParams.x;
  f.projection = uint(p.principal.z);
  return f;
}

PSPLAT_FN SplatSetup emptySetup() {
  SplatSetup s;
  s.depth = real(0);
  s.center = vec2(real(0), real(0));
  s.k = real(0);
  s.radius = real(0);
  s.cover = real(0);
  s.alphaScale = real(1);
  s.t0 = vec2(real(0), real(0));
  s.t1 = vec2(real(0), real(0));
  s.t2 = vec2(real(0), real(0));
  s.invDet = real(0);
  s.awc = vec3(real(0), real(0), real(0));
  s.ar = vec3(real(0), real(0), real(0));
  s.ad = vec3(real(0), real(0), real(0));
  s.depthOverFocal = real(0);
  s.lambdaC = real(0);
  return s;
}

PSPLAT_FN real dot3(vec3 a, vec3 b) {
  PSPLAT_PRECISE real xx = a.x * b.x;
  PSPLAT_PRECISE real yy = a.y * b.y;
  PSPLAT_PRECISE real zz = a.z * b.z;
  PSPLAT_PRECISE real sum = xx + yy;
  PSPLAT_PRECISE real result = sum + zz;
  return result;
}

PSPLAT_FN vec3 cross3(vec3 a, vec3 b) {
  PSPLAT_PRECISE real x = a.y * b.z - a.z * b.y;
  PSPLAT_PRECISE real y = a.z * b.x - a.x * b.z;
  PSPLAT_PRECISE real z = a.x * b.y - a.y * b.x;
  return vec3(x, y, z);
}

PSPLAT_FN real norm3(vec3 a) {
  PSPLAT_PRECISE real xx = a.x * a.x;
  PSPLAT_PRECISE real yy = a.y * a.y;
  PSPLAT_PRECISE real zz = a.z * a.z;
  PSPLAT_PRECISE real sum = xx + yy + zz;
  return sqrt(sum);
}

// 2D cross product a.x b.y - a.y b.x.
PSPLAT_FN real cross2(vec2 a, vec2 b) {
  PSPLAT_PRECISE real p = a.x * b.y;
  PSPLAT_PRECISE real q = a.y * b.x;
  PSPLAT_PRECISE real r = p - q;
  return r;
}

// 1 / det(sum t_i t_i^T) of the plane mapping's conic, det by Cauchy-Binet: a sum of squares,
// nothing cancels for thin footprints. The compute backend's tile pass recomputes it from the
// t_i, bit for bit, rather than read it.
PSPLAT_FN real conicInverseDeterminant(vec2 t0, vec2 t1, vec2 t2) {
  PSPLAT_PRECISE real c01 = cross2(t0, t1);
  PSPLAT_PRECISE real c02 = cross2(t0, t2);
  PSPLAT_PRECISE real c12 = cross2(t1, t2);
  PSPLAT_PRECISE real det = c01 * c01 + c02 * c02 + c12 * c12;
  PSPLAT_PRECISE real inverse = real(1) / det;
  return inverse;
}

// Depth and sub-pixel centre (the paper's primitive centred at a sub-pixel position).
PSPLAT_FN SplatSetup placeSplat(vec3 rel, SplatFrame f) {
  SplatSetup s = emptySetup();
  PSPLAT_PRECISE real depth = dot3(f.forward, rel);
  PSPLAT_PRECISE real ex = dot3(f.right, rel);
  PSPLAT_PRECISE real ey = dot3(f.down, rel);
  PSPLAT_PRECISE real px = f.focal * ex;
  PSPLAT_PRECISE real py = f.focal * ey;
  PSPLAT_PRECISE real qx = parallelRays(f) ? px : px / depth;
  PSPLAT_PRECISE real qy = parallelRays(f) ? py : py / depth;
  s.depth = depth;
  s.center = vec2(f.principal.x + qx, f.principal.y + qy);
  return s;
}

// The sprite that covers a sphere of screen radius `radius` (plane mapping) in the ray and exact
// mappings: its silhouette reaches radius / cos(phi + alpha) from the centre, phi the centre
// ray's angle off the axis and sin(alpha) = radius / |w_c| its angular radius. Where the
// silhouette approaches 90 degrees the sprite covers the whole image.
PSPLAT_FN real sphereCover(vec2 center, real radius, SplatFrame f) {
  PSPLAT_PRECISE real wcx = center.x - f.principal.x;
  PSPLAT_PRECISE real wcy = center.y - f.principal.y;
  PSPLAT_PRECISE real lateral2 = wcx * wcx + wcy * wcy;
  PSPLAT_PRECISE real wc = sqrt(lateral2 + f.focal * f.focal);
  PSPLAT_PRECISE real sinAlpha = radius / wc;
  PSPLAT_PRECISE real cosPhi = f.focal / wc;
  PSPLAT_PRECISE real sinPhi = sqrt(lateral2) / wc;
  PSPLAT_PRECISE real cosAlpha = sqrt(max(real(1) - sinAlpha * sinAlpha, real(0)));
  PSPLAT_PRECISE real cosSum = cosPhi * cosAlpha - sinPhi * sinAlpha;
  // From the image's centre (not the principal point, which may lie off the image): the same
  // value for a centred principal point.
  PSPLAT_PRECISE real ccx = center.x - real(0.5) * f.width;
  PSPLAT_PRECISE real ccy = center.y - real(0.5) * f.height;
  PSPLAT_PRECISE real whole = real(2) * (f.width + f.height) + real(2) * sqrt(ccx * ccx + ccy * ccy);
  if (!(sinAlpha < real(1)) || !(cosSum > real(0.015625))) return whole;
  PSPLAT_PRECISE real cover = radius / cosSum * real(1.00390625) + real(0.0625);
  return min(cover, whole);
}

// A spherical kernel of world radius r (Eq. 3 per splat, Eq. 4, Eq. 12, EWA and Mip).
PSPLAT_FN SplatSetup setupSphere(vec3 rel, real r, SplatFrame f, uint aa, uint mapping) {
  SplatSetup s = placeSplat(rel, f);
  PSPLAT_PRECISE real scaleDepth = parallelRays(f) ? real(1) : s.depth;
  // Eq. 3 with this splat's own spacing: k_i = f s_i, s_i in proportion to its radius.
  PSPLAT_PRECISE real kRatio = r / f.kernelRadius;
  PSPLAT_PRECISE real k = f.k * kRatio;
  s.k = k;
  PSPLAT_PRECISE real rf = r * f.focal;
  if (aa == PSPLAT_AA_SWAN) {
    const bool widened = scaleDepth > k;
    // Eq. 4: beyond k the kernel grows as d/k, so its screen radius stays at its value at k.
    s.radius = rf / (widened ? k : scaleDepth);
    // Eq. 12: and its energy is attenuated by (k/d)^2.
    PSPLAT_PRECISE real ratio = k / scaleDepth;
    PSPLAT_PRECISE real attenuation = widened ? ratio * ratio : real(1);
    s.alphaScale = attenuation;
  } else if (aa == PSPLAT_AA_EWA || aa == PSPLAT_AA_MIP) {
    // The footprint's per-axis variance R^2 v_u grows by the filter's variance: R'^2 = R^2 + v / v_u;
    // the peak scales by R^2 / R'^2 so that the energy (alpha R^2) is kept.
    PSPLAT_PRECISE real r0 = rf / scaleDepth;
    PSPLAT_PRECISE real r02 = r0 * r0;
    PSPLAT_PRECISE real grown = r02 + f.filterVariance / f.unitVariance;
    s.radius = sqrt(grown);
    s.alphaScale = r02 / grown;
  } else {
    s.radius = rf / scaleDepth;
    s.alphaScale = real(1);
  }
  s.cover = mapping == PSPLAT_FOOTPRINT_PLANE || parallelRays(f) ? s.radius : sphereCover(s.center, s.radius, f);
  return s;
}

// Footprint coordinate u (1 at the support's edge) of a sphere at a pixel centre.
//  plane: |p - c| / R, the distance in the plane through the centre parallel to the view plane.
//  ray:   the distance in the plane through the centre perpendicular to the centre ray.
//  exact: the distance from the centre to the pixel's own ray.
// With w_c = (c - principal point, f) and d = p - c, both the latter are |w_c x (d, 0)| over a length,
// computed from the small offset d so that nothing cancels for far or off-axis splats.
PSPLAT_FN real sphereCoordinate(SplatSetup s, vec2 pixel, SplatFrame f, uint mapping) {
  PSPLAT_PRECISE vec2 offset = pixel - s.center;
  if (mapping == PSPLAT_FOOTPRINT_PLANE || parallelRays(f)) {
    PSPLAT_PRECISE real distance = sqrt(offset.x * offset.x + offset.y * offset.y);
    PSPLAT_PRECISE real u = distance / s.radius;
    return u;
  }
  PSPLAT_PRECISE real wcx = s.center.x - f.principal.x;
  PSPLAT_PRECISE real wcy = s.center.y - f.principal.y;
  PSPLAT_PRECISE real crossz = (wcx * offset.y - wcy * offset.x) / f.focal;
  PSPLAT_PRECISE real g = sqrt(offset.x * offset.x + offset.y * offset.y + crossz * crossz);
  PSPLAT_PRECISE real wpx = pixel.x - f.principal.x;
  PSPLAT_PRECISE real wpy = pixel.y - f.principal.y;
  PSPLAT_PRECISE real f2 = f.focal * f.focal;
  PSPLAT_PRECISE real stretch;
  if (mapping == PSPLAT_FOOTPRINT_EXACT) {
    // f / |w_p|: the cosine of the pixel ray's angle off the axis.
    stretch = f.focal / sqrt(wpx * wpx + wpy * wpy + f2);
  } else {
    // f |w_c| / (w_p . w_c): the ray mapping is the exact one over cos(angle between the rays).
    PSPLAT_PRECISE real along = wpx * wcx + wpy * wcy + f2;
    if (!(along > real(0))) return real(2);
    stretch = f.focal * sqrt(wcx * wcx + wcy * wcy + f2) / along;
  }
  PSPLAT_PRECISE real u = g * stretch / s.radius;
  return u;
}

// Whitening of an ellipsoid: the support's axes a_i with semi-axes s_i map x to
// ((a_0 . x) / s_0, (a_1 . x) / s_1, (a_2 . x) / s_2), the unit ball's frame.
PSPLAT_FN vec3 whiten(vec3 x, vec3 a0, vec3 a1, vec3 a2, vec3 radii) {
  return vec3(dot3(a0, x) / radii.x, dot3(a1, x) / radii.y, dot3(a2, x) / radii.z);
}

// An ellipsoidal kernel: axes a_i, support semi-axes s_i (world units).
PSPLAT_FN SplatSetup setupEllipsoid(vec3 rel, vec3 a0, vec3 a1, vec3 a2, vec3 radii, SplatFrame f, uint aa, uint mapping) {
  SplatSetup s = placeSplat(rel, f);
  PSPLAT_PRECISE real scaleDepth = parallelRays(f) ? real(1) : s.depth;
  // Eq. 3 per splat, with the median semi-axis as the splat's sampling size: a surfel's (flat
  // Gaussian's) is its in-plane extent, not its thickness, and a voxel's its finer spacings.
  // The smallest axis made a flat sheet 0.06 thick and 2 wide widen 30-fold in all three axes
  // before it was a pixel wide (docs/kernels.md); the thin axis is the screen filters' work.
  PSPLAT_PRECISE real median = max(min(radii.x, radii.y), min(max(radii.x, radii.y), radii.z));
  PSPLAT_PRECISE real kRatio = median / f.kernelRadius;
  PSPLAT_PRECISE real k = f.k * kRatio;
  s.k = k;
  PSPLAT_PRECISE vec3 widenedRadii = radii;
  // The energy the footprint deposits is proportional to sqrt(det Q) lambda_c: the support's
  // volume over the whitened length of the centre ray (docs/kernels.md).
  // Orthographic: the centre's ray is the view axis's direction.
  PSPLAT_PRECISE real wcx = parallelRays(f) ? real(0) : s.center.x - f.principal.x;
  PSPLAT_PRECISE real wcy = parallelRays(f) ? real(0) : s.center.y - f.principal.y;
  PSPLAT_PRECISE vec3 wc = f.right * wcx + f.down * wcy + f.forward * f.focal;
  if (aa == PSPLAT_AA_SWAN) {
    if (scaleDepth > k) {
      PSPLAT_PRECISE real grow = scaleDepth / k;  // Eq. 4
      widenedRadii = radii * grow;
      PSPLAT_PRECISE real ratio = k / scaleDepth;
      s.alphaScale = ratio * ratio;  // Eq. 12
    }
  } else if (aa == PSPLAT_AA_EWA || aa == PSPLAT_AA_MIP) {
    // The screen filter's variance v px^2 is a world variance v (d/f)^2 at the splat's depth,
    // added isotropically to the kernel's: s_i'^2 = s_i^2 + v (d/f)^2 / v_u, exact per axis.
    PSPLAT_PRECISE real dof = scaleDepth / f.focal;
    PSPLAT_PRECISE real added = f.filterVariance / f.unitVariance * dof * dof;
    widenedRadii = vec3(sqrt(radii.x * radii.x + added), sqrt(radii.y * radii.y + added),
                        sqrt(radii.z * radii.z + added));
    PSPLAT_PRECISE vec3 before = whiten(wc, a0, a1, a2, radii);
    PSPLAT_PRECISE vec3 after = whiten(wc, a0, a1, a2, widenedRadii);
    PSPLAT_PRECISE real volumeRatio = (radii.x / widenedRadii.x) * (radii.y / widenedRadii.y) * (radii.z / widenedRadii.z);
    s.alphaScale = volumeRatio * (norm3(before) / norm3(after));
  }
  PSPLAT_PRECISE real dof = scaleDepth / f.focal;
  if (mapping != PSPLAT_FOOTPRINT_PLANE && !parallelRays(f)) {
    s.awc = whiten(wc, a0, a1, a2, widenedRadii);
    s.ar = whiten(f.right, a0, a1, a2, widenedRadii);
    s.ad = whiten(f.down, a0, a1, a2, widenedRadii);
    s.depthOverFocal = dof;
    s.lambdaC = norm3(s.awc) / norm3(wc);
    PSPLAT_PRECISE real bounding = max(widenedRadii.x, max(widenedRadii.y, widenedRadii.z));
    s.radius = bounding / dof;
    s.cover = sphereCover(s.center, s.radius, f);
    return s;
  }
  // plane: the support projected along the view direction onto the plane through the centre
  // parallel to the view plane, in pixels: t_i = s_i (f/d) (right . a_i, down . a_i).
  PSPLAT_PRECISE vec3 jx = f.right / dof;
  PSPLAT_PRECISE vec3 jy = f.down / dof;
  s.t0 = vec2(dot3(jx, a0), dot3(jy, a0)) * widenedRadii.x;
  s.t1 = vec2(dot3(jx, a1), dot3(jy, a1)) * widenedRadii.y;
  s.t2 = vec2(dot3(jx, a2), dot3(jy, a2)) * widenedRadii.z;
  s.invDet = conicInverseDeterminant(s.t0, s.t1, s.t2);
  // sqrt of the conic's trace bounds its largest semi-axis.
  PSPLAT_PRECISE real trace = s.t0.x * s.t0.x + s.t0.y * s.t0.y + s.t1.x * s.t1.x + s.t1.y * s.t1.y + s.t2.x * s.t2.x +
                       s.t2.y * s.t2.y;
  s.radius = sqrt(trace);
  PSPLAT_PRECISE real cover = s.radius * real(1.00390625) + real(0.0625);
  s.cover = cover;
  return s;
}

// Footprint coordinate u of an ellipsoid at a pixel centre, and the factor its value takes.
// plane: u^2 = d^T Sigma^-1 d = sum_i (t_i x d)^2 / det (Cauchy-Binet again), factor 1.
// ray:   the support projected along the centre ray onto the plane through the centre
//        perpendicular to it, where the pixel's ray meets that plane: with A the whitening and
//        delta = right d.x + down d.y, u = (d/f) |w_c|^2 / (w_p . w_c) |A delta x A w_c| / |A w_c|,
//        factor 1 (for a sphere this is sphereCoordinate's ray mapping).
// exact: u is the whitened distance from the centre to the pixel's ray,
//        (d/f) |A w_c x A delta| / |A w_p|, from the pixel's small offset delta (never as the
//        difference of two squared distances, which loses every digit for a thin kernel far
//        from the eye); the factor is lambda_c / lambda_p, the rays' whitened lengths' ratio.
PSPLAT_FN vec2 ellipsoidCoordinate(SplatSetup s, vec2 pixel, SplatFrame f, uint mapping) {
  PSPLAT_PRECISE vec2 offset = pixel - s.center;
  if (mapping == PSPLAT_FOOTPRINT_PLANE || parallelRays(f)) {
    PSPLAT_PRECISE real e0 = cross2(s.t0, offset);
    PSPLAT_PRECISE real e1 = cross2(s.t1, offset);
    PSPLAT_PRECISE real e2 = cross2(s.t2, offset);
    PSPLAT_PRECISE real u2 = (e0 * e0 + e1 * e1 + e2 * e2) * s.invDet;
    return vec2(sqrt(u2), real(1));
  }
  PSPLAT_PRECISE vec3 adelta = s.ar * offset.x + s.ad * offset.y;
  PSPLAT_PRECISE real crossLength = norm3(cross3(s.awc, adelta));
  PSPLAT_PRECISE real wpx = pixel.x - f.principal.x;
  PSPLAT_PRECISE real wpy = pixel.y - f.principal.y;
  PSPLAT_PRECISE real f2 = f.focal * f.focal;
  if (mapping == PSPLAT_FOOTPRINT_RAY) {
    PSPLAT_PRECISE real wcx = s.center.x - f.principal.x;
    PSPLAT_PRECISE real wcy = s.center.y - f.principal.y;
    PSPLAT_PRECISE real along = wpx * wcx + wpy * wcy + f2;
    if (!(along > real(0))) return vec2(real(2), real(1));
    PSPLAT_PRECISE real wcLength = sqrt(wcx * wcx + wcy * wcy + f2);
    // |w_c|^2 / |A w_c| = |w_c| / lambda_c
    PSPLAT_PRECISE real u = s.depthOverFocal * (wcLength / along) * crossLength / s.lambdaC;
    return vec2(u, real(1));
  }
  PSPLAT_PRECISE vec3 awp = s.awc + adelta;
  PSPLAT_PRECISE real awpLength = norm3(awp);
  PSPLAT_PRECISE real u = s.depthOverFocal * crossLength / awpLength;
  PSPLAT_PRECISE real wpLength = sqrt(wpx * wpx + wpy * wpy + f2);
  PSPLAT_PRECISE real lambdaP = awpLength / wpLength;
  return vec2(u, s.lambdaC / lambdaP);
}

// The footprint table's linear interpolation, the fragment stage's last step before alpha: the
// table holds `entries` values at u = i / (entries - 1), and u in [0, 1) lies a fraction t past
// entry i (at most entries - 2). splat.frag, the compute backend's tile pass and the hardware
// model sample the table so in float32, the reference (core/footprint.h's sampleTable) in
// double.
struct TablePosition {
  uint index;
  real fraction;
};

PSPLAT_FN TablePosition tablePosition(real u, uint entries) {
  PSPLAT_PRECISE real x = u * real(entries - 1u);
  TablePosition p;
  p.index = min(uint(x), entries - 2u);
  p.fraction = x - real(p.index);
  return p;
}

// The value a fraction t of the way from entry a = table[i] to entry b = table[i + 1].
PSPLAT_FN real interpolateTable(real a, real b, real t) {
  PSPLAT_PRECISE real difference = b - a;
  PSPLAT_PRECISE real step = difference * t;
  PSPLAT_PRECISE real value = a + step;
  return value;
}

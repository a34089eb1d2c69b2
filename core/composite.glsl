// The compute backend's accumulation and its one rounding to the target, written once in the
// common subset of GLSL 4.50 and C++ (like core/splat_math.glsl): shaders/splat_tiles.comp
// includes it as GLSL, core/composite.h into C++ for the hardware model, which must reproduce
// the shader bit for bit. Every pixel accumulates in float32 registers, one rounding per + or *
// (`precise`: no fused multiply-add), and is rounded to the target's format once at the end:
// the paper's high-precision accumulation buffer, in software.
//
// Premultiplied source s = (c a, a) and accumulator d:
//   over  (back to front): d' = s + d (1 - s_a)   (the raster backend's blend, term for term)
//   under (front to back): d' = d + s (1 - d_a)
//   xray:                  d' = d + s
// Each is the float32 arithmetic lavapipe's blend unit performs into an rgba32f target
// (docs/hwmodel.md), so an rgba32f image matches the raster backend's bit for bit wherever
// both blend the same fragments in the same order.

PSPLAT_FN vec4 compositeStep(vec4 acc, vec4 src, uint composite) {
  if (composite == PSPLAT_COMPOSITE_OVER) {
    PSPLAT_PRECISE real t = real(1) - src.w;
    PSPLAT_PRECISE vec4 r = src + acc * t;
    return r;
  }
  if (composite == PSPLAT_COMPOSITE_UNDER) {
    PSPLAT_PRECISE real t = real(1) - acc.w;
    PSPLAT_PRECISE vec4 r = acc + src * t;
    return r;
  }
  PSPLAT_PRECISE vec4 r = acc + src;
  return r;
}

// Front to back, a pixel stops taking splats once its transmittance is below the threshold.
PSPLAT_FN bool terminated(vec4 acc) {
  PSPLAT_PRECISE real transmittance = real(1) - acc.w;
  return transmittance < real(PSPLAT_UNDER_TERMINATION);
}

// An n-bit unorm code from an accumulated value: clamp to [0, 1], scale by 2^n - 1 (one float32
// rounding), round to nearest, ties to even.
PSPLAT_FN real unormCode(real x, real scale) {
  PSPLAT_PRECISE real c = min(max(x, real(0)), real(1));
  PSPLAT_PRECISE real y = c * scale;
  return roundEven(y);
}

// The layers (core/layers.h), composited as colour is, in the same float32 steps. `l` holds
// (sum depth a T, sum normal a T) and `src` the splat's (depth a, normal a); `accAlpha` is
// colour's accumulated alpha before this splat (under's transmittance).
PSPLAT_FN vec4 compositeLayers(vec4 l, vec4 src, real alpha, real accAlpha, uint composite) {
  if (composite == PSPLAT_COMPOSITE_OVER) {
    PSPLAT_PRECISE real t = real(1) - alpha;
    PSPLAT_PRECISE vec4 r = src + l * t;
    return r;
  }
  if (composite == PSPLAT_COMPOSITE_UNDER) {
    PSPLAT_PRECISE real t = real(1) - accAlpha;
    PSPLAT_PRECISE vec4 r = l + src * t;
    return r;
  }
  PSPLAT_PRECISE vec4 r = l + src;
  return r;
}

// The id layer: a splat's contribution a T as it is composited (under: a times the
// transmittance in front; over and xray: a, since the splats drawn later are in front), and the
// best contribution so far as seen after it (over: every earlier one scaled by 1 - a). The splat
// takes the pixel's id when its contribution is positive and at least the best (over, xray: it
// is the nearer of equals) or above it (under: the earlier is the nearer).
PSPLAT_FN real layerContribution(real alpha, real accAlpha, uint composite) {
  if (composite == PSPLAT_COMPOSITE_UNDER) {
    PSPLAT_PRECISE real t = real(1) - accAlpha;
    PSPLAT_PRECISE real c = alpha * t;
    return c;
  }
  return alpha;
}

PSPLAT_FN real layerBestAfter(real best, real alpha, uint composite) {
  if (composite == PSPLAT_COMPOSITE_OVER) {
    PSPLAT_PRECISE real t = real(1) - alpha;
    PSPLAT_PRECISE real b = best * t;
    return b;
  }
  return best;
}

PSPLAT_FN bool layerTakesId(real contribution, real best, uint composite) {
  if (!(contribution > real(0))) return false;
  return composite == PSPLAT_COMPOSITE_UNDER ? contribution > best : contribution >= best;
}

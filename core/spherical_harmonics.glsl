// View-dependent colour: 3D Gaussian splatting's real spherical harmonics, written once in the
// common subset of GLSL 4.50 and C++ as core/splat_math.glsl is (its rules hold here: only + - *
// / and sqrt, every intermediate PSPLAT_PRECISE, a fixed order of summation), so that the
// vertex stage (shaders/splat.vert), the compute backend's set-up and the hardware model compute
// the same float32 colour and the reference the same in double.
//
// The convention is 3DGS's (its renderer's forward pass, the basis constants below): a splat's
// colour seen in the unit direction d from the eye to its centre is
//   max(0, base + sum over degrees 1..n of c_lm Y_lm(d)),
// where base = 0.5 + C0 dc is the degree-0 colour (Splat::color) and c_lm are the splat's
// coefficients per channel, in the order 3DGS stores them (f_rest_*): degree 1 (y, z, x), degree
// 2 (xy, yz, 3zz - 1, xz, xx - yy), degree 3 (seven functions); docs/scene-format.md lists them.
// Y_lm carry 3DGS's signs: Y_1 = (-C1 y, C1 z, -C1 x).

// The basis at direction d (unit): basis[i] multiplies coefficient i, for i < 15 (degrees 1 to 3).
PSPLAT_FN void shBasis(vec3 d, PSPLAT_OUT real basis[15]) {
  const real c1 = real(0.4886025119029199);
  PSPLAT_PRECISE real x = d.x;
  PSPLAT_PRECISE real y = d.y;
  PSPLAT_PRECISE real z = d.z;
  basis[0] = -c1 * y;
  basis[1] = c1 * z;
  basis[2] = -c1 * x;
  PSPLAT_PRECISE real xx = x * x;
  PSPLAT_PRECISE real yy = y * y;
  PSPLAT_PRECISE real zz = z * z;
  PSPLAT_PRECISE real xy = x * y;
  PSPLAT_PRECISE real yz = y * z;
  PSPLAT_PRECISE real xz = x * z;
  PSPLAT_PRECISE real zz2 = real(2) * zz - xx - yy;
  PSPLAT_PRECISE real xxMinusYy = xx - yy;
  basis[3] = real(1.0925484305920792) * xy;
  basis[4] = real(-1.0925484305920792) * yz;
  basis[5] = real(0.31539156525252005) * zz2;
  basis[6] = real(-1.0925484305920792) * xz;
  basis[7] = real(0.5462742152960396) * xxMinusYy;
  PSPLAT_PRECISE real zz4 = real(4) * zz - xx - yy;
  PSPLAT_PRECISE real t9 = real(3) * xx - yy;
  PSPLAT_PRECISE real t12 = real(2) * zz - real(3) * xx - real(3) * yy;
  PSPLAT_PRECISE real t15 = xx - real(3) * yy;
  basis[8] = real(-0.5900435899266435) * y * t9;
  basis[9] = real(2.890611442640554) * xy * z;
  basis[10] = real(-0.4570457994644658) * y * zz4;
  basis[11] = real(0.3731763325901154) * z * t12;
  basis[12] = real(-0.4570457994644658) * x * zz4;
  basis[13] = real(1.445305721320277) * z * xxMinusYy;
  basis[14] = real(-0.5900435899266435) * x * t15;
}

// The unit direction of an eye-relative position (the splat's centre minus the eye).
PSPLAT_FN vec3 shDirection(vec3 rel) {
  PSPLAT_PRECISE real squared = rel.x * rel.x + rel.y * rel.y + rel.z * rel.z;
  PSPLAT_PRECISE real norm = sqrt(squared);
  return vec3(rel.x / norm, rel.y / norm, rel.z / norm);
}

// One coefficient's term added to the colour: colour + coefficient * basis, channel by channel.
PSPLAT_FN vec3 shAdd(vec3 colour, vec3 coefficient, real basis) {
  PSPLAT_PRECISE real r = colour.x + coefficient.x * basis;
  PSPLAT_PRECISE real g = colour.y + coefficient.y * basis;
  PSPLAT_PRECISE real b = colour.z + coefficient.z * basis;
  return vec3(r, g, b);
}

// The colour's clamp at 0 (3DGS clamps below only).
PSPLAT_FN vec3 shClamp(vec3 colour) {
  return vec3(max(colour.x, real(0)), max(colour.y, real(0)), max(colour.z, real(0)));
}

// Coefficients per channel for degree n: (n + 1)^2 - 1.
PSPLAT_FN uint shCoefficients(uint degree) { return (degree + 1u) * (degree + 1u) - 1u; }

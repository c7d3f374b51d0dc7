// The per-pixel reflection footprint (background §4.3, ray differentials after Igehy 1999):
//   dv = (dp - (v.dp) v) / |p - eye|,   dr = dv - 2[(dv.n + v.dn) n + (v.n) dn]
// J = [t0.dr_x, t0.dr_y; b0.dr_x, b0.dr_y] on a tangent basis of r, Sigma = s^2 J J^T, and its
// eigen-decomposition gives sigma_major >= sigma_minor and the major axis t.
#ifndef ISD_FOOTPRINT_GLSL
#define ISD_FOOTPRINT_GLSL

// Duff et al. 2017, "Building an Orthonormal Basis, Revisited": continuous except at r.z = -1.
void tangentBasis(vec3 r, out vec3 t0, out vec3 b0) {
  float s = r.z >= 0.0 ? 1.0 : -1.0;
  float a = -1.0 / (s + r.z);
  float b = r.x * r.y * a;
  t0 = vec3(1.0 + s * r.x * r.x * a, s * b, -s * r.x);
  b0 = vec3(b, s + r.y * r.y * a, -r.y);
}

vec3 reflectionDifferential(vec3 v, vec3 n, vec3 dp, vec3 dn, float distance_to_eye) {
  vec3 dv = (dp - dot(v, dp) * v) / distance_to_eye;
  return dv - 2.0 * ((dot(dv, n) + dot(v, dn)) * n + dot(v, n) * dn);
}

struct Footprint {
  float sigma_major;
  float sigma_minor;
  vec3 major_axis;  // unit, orthogonal to r
};

// The Gaussian of covariance [A B; B C] on the tangent basis (t0, b0) of r.
Footprint footprintFromCovariance(vec3 r, vec3 t0, vec3 b0, float A, float B, float C) {
  float half_sum = 0.5 * (A + C);
  float root = sqrt(0.25 * (A - C) * (A - C) + B * B);
  Footprint f;
  f.sigma_major = sqrt(max(half_sum + root, 0.0));
  f.sigma_minor = sqrt(max(half_sum - root, 0.0));
  float psi = 0.5 * atan(2.0 * B, A - C);
  f.major_axis = normalize(cos(psi) * t0 + sin(psi) * b0);
  bool finite = !(isnan(f.sigma_major) || isinf(f.sigma_major) || isnan(f.sigma_minor) ||
                  any(isnan(f.major_axis)) || any(isinf(f.major_axis)));
  if (!finite) {  // never propagate a NaN into the image: fall back to the delta kernel
    f.sigma_major = 0.0;
    f.sigma_minor = 0.0;
    f.major_axis = t0;
  }
  return f;
}

// Sigma = s^2 J J^T on the tangent basis of r.
Footprint footprintFromJacobian(vec3 r, vec3 dr_dx, vec3 dr_dy, float pixel_variance) {
  vec3 t0, b0;
  tangentBasis(r, t0, b0);
  vec2 jx = vec2(dot(t0, dr_dx), dot(b0, dr_dx));
  vec2 jy = vec2(dot(t0, dr_dy), dot(b0, dr_dy));
  return footprintFromCovariance(r, t0, b0, pixel_variance * (jx.x * jx.x + jy.x * jy.x),
                                 pixel_variance * (jx.x * jx.y + jy.x * jy.y),
                                 pixel_variance * (jx.y * jx.y + jy.y * jy.y));
}

// The mean of r over the pixel filter, to second order: r + s^2 (r_xx + r_yy) / 2, from the
// second differences of the reflected direction (one pixel apart); r itself where they are
// missing or not finite.
vec3 boxMeanDirection(vec3 r, vec3 r_xx, vec3 r_yy, float pixel_variance) {
  vec3 mean = r + 0.5 * pixel_variance * (r_xx + r_yy);
  float len = length(mean);
  return (isnan(len) || isinf(len) || len < 0.5) ? r : mean / len;
}

#endif

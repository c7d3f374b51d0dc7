// Generic (loop) evaluation of the environment's band sums at one SH-frame direction s:
//   bands[l] = sum_k e_l^k y_l^k(s),  l = 0..kLmax   (a private global: spec-constant-sized
//   arrays do not pass reliably through function parameters in glslang)
// by the Cartesian form of the fully normalised recurrence (background §3.3): Q_l^m = Pbar_l^m /
// sin^m, a polynomial in z, times C_m + i S_m = (x + i y)^m: no trig, no division, no sqrt of
// the direction. Constants are computed in the loop; the generated variant bakes them (and e) in
// as literals, which is what makes it fast on lavapipe (background §8).
#ifndef ISD_ENV_BANDS_GLSL
#define ISD_ENV_BANDS_GLSL

vec3 bands[kLmax + 1];

void envBands(vec3 s) {
  for (int l = 0; l <= kLmax; ++l) bands[l] = vec3(0.0);
  float c_m = 1.0, s_m = 0.0;
  float q_mm = 0.28209479177387814;  // Q_0^0 = 1/sqrt(4 pi)
  for (int m = 0; m <= kLmax; ++m) {
    if (m > 0) {
      float c_next = s.x * c_m - s.y * s_m;
      s_m = s.x * s_m + s.y * c_m;
      c_m = c_next;
      q_mm *= sqrt(float(2 * m + 1) / float(2 * m));
    }
    float q_prev = 0.0, q = q_mm;
    for (int l = m; l <= kLmax; ++l) {
      if (l == m + 1) {
        q_prev = q;
        q = sqrt(float(2 * m + 3)) * s.z * q_prev;
      } else if (l >= m + 2) {
        float ll = float(l * l), mm = float(m * m), l1 = float((l - 1) * (l - 1));
        float a = sqrt((4.0 * ll - 1.0) / (ll - mm));
        float b = sqrt((l1 - mm) / (4.0 * l1 - 1.0));
        float q_next = a * (s.z * q - b * q_prev);
        q_prev = q;
        q = q_next;
      }
      int centre = l * (l + 1);
      if (m == 0)
        bands[l] += q * env[centre].rgb;
      else
        bands[l] += 1.4142135623730951 * q * (c_m * env[centre + m].rgb + s_m * env[centre - m].rgb);
    }
  }
}

#endif

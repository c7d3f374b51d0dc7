// Generic (loop) evaluation of the environment's band sums at one SH-frame direction s:
//   bands[l] = sum_k e_l^k y_l^k(s),  l = 0..kLmax   (a private global: spec-constant-sized
//   arrays do not pass reliably through function parameters in glslang)
// by the Cartesian form of the fully normalised recurrence (background §3.3): Q_l^m = Pbar_l^m /
// sin^m, a polynomial in z, times C_m + i S_m = (x + i y)^m: no trig, no division, no sqrt of
// the direction. Constants are computed in the loop; the generated variant bakes them (and e) in
// as literals, which is what makes it fast on lavapipe (background §8).
//
// The l loop is unrolled by 4 by hand: llvmpipe ends every shader invocation's loops after 65535
// back-edges in total (gallivm's loop limiter) and silently truncates the result, and a plain
// loop needs ~(L+1)(L+2)/2 back-edges per direction, over the limit from L = 37 (measured).
#ifndef ISD_ENV_BANDS_GLSL
#define ISD_ENV_BANDS_GLSL

vec3 bands[kLmax + 1];

// Advances column m from Q_{l-1}^m (q) to Q_l^m and adds band l's order-m terms.
void bandStep(int l, int m, float z, float c_m, float s_m, inout float q, inout float q_prev) {
  if (l == m + 1) {
    q_prev = q;
    q = sqrt(float(2 * m + 3)) * z * q_prev;
  } else if (l >= m + 2) {
    float ll = float(l * l), mm = float(m * m), l1 = float((l - 1) * (l - 1));
    float a = sqrt((4.0 * ll - 1.0) / (ll - mm));
    float b = sqrt((l1 - mm) / (4.0 * l1 - 1.0));
    float q_next = a * (z * q - b * q_prev);
    q_prev = q;
    q = q_next;
  }
  int centre = l * (l + 1);
  if (m == 0)
    bands[l] += q * env[centre].rgb;
  else
    bands[l] += 1.4142135623730951 * q * (c_m * env[centre + m].rgb + s_m * env[centre - m].rgb);
}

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
    for (int l = m; l <= kLmax; l += 4) {
      bandStep(l, m, s.z, c_m, s_m, q, q_prev);
      if (l + 1 <= kLmax) bandStep(l + 1, m, s.z, c_m, s_m, q, q_prev);
      if (l + 2 <= kLmax) bandStep(l + 2, m, s.z, c_m, s_m, q, q_prev);
      if (l + 3 <= kLmax) bandStep(l + 3, m, s.z, c_m, s_m, q, q_prev);
    }
  }
}

// sum_l weight(l, m) bands[l]; `offset` = m * kBandGroups selects direction m's band groups.
vec3 weightedBands(Cells cells, int offset) {
  vec3 sum = vec3(0.0);
  for (int g = 0; g < kBandGroups; ++g) {
    vec4 w = groupWeights(cells, offset + g);
    int l = 4 * g;
    sum += w.x * bands[l];
    if (l + 1 <= kLmax) sum += w.y * bands[l + 1];
    if (l + 2 <= kLmax) sum += w.z * bands[l + 2];
    if (l + 3 <= kLmax) sum += w.w * bands[l + 3];
  }
  return sum;
}

vec3 bandTotal() {
  vec3 sum = vec3(0.0);
  for (int l = 0; l <= kLmax; ++l) sum += bands[l];
  return sum;
}

#endif

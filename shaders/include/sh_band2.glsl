// Real SH up to band 2 in the SH frame s = (-d.z, -d.x, d.y) (docs/conventions.md), no
// Condon-Shortley phase, index l(l+1)+m, sin for m < 0. Used only for diffuse irradiance.
#ifndef ISD_SH_BAND2_GLSL
#define ISD_SH_BAND2_GLSL

vec3 evalShBand2(vec4 coefficients[9], vec3 d) {
  vec3 s = vec3(-d.z, -d.x, d.y);
  float basis[9];
  basis[0] = 0.28209479177387814;
  basis[1] = 0.48860251190291992 * s.y;
  basis[2] = 0.48860251190291992 * s.z;
  basis[3] = 0.48860251190291992 * s.x;
  basis[4] = 1.0925484305920792 * s.x * s.y;
  basis[5] = 1.0925484305920792 * s.y * s.z;
  basis[6] = 0.31539156525252005 * (3.0 * s.z * s.z - 1.0);
  basis[7] = 1.0925484305920792 * s.x * s.z;
  basis[8] = 0.54627421529603959 * (s.x * s.x - s.y * s.y);
  vec3 sum = vec3(0.0);
  for (int i = 0; i < 9; ++i) sum += basis[i] * coefficients[i].rgb;
  return sum;
}

#endif

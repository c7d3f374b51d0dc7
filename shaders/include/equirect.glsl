// The one equirect mapping (docs/conventions.md): u = 0.5 + atan2(d.x, -d.z)/(2 pi), v = acos(d.y)/pi.
#ifndef ISD_EQUIRECT_GLSL
#define ISD_EQUIRECT_GLSL

const float kPi = 3.14159265358979323846;

vec2 equirectUv(vec3 d) {
  return vec2(0.5 + atan(d.x, -d.z) / (2.0 * kPi), acos(clamp(d.y, -1.0, 1.0)) / kPi);
}

// Bilinear lookup, wrapping in u and clamping in v by the sampler; always mip 0.
vec3 sampleEquirect(sampler2D envmap, vec3 direction) {
  return textureLod(envmap, equirectUv(direction), 0.0).rgb;
}

#endif

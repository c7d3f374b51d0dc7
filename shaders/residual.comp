#version 460
#extension GL_GOOGLE_include_directive : require
// The high-frequency half of the full-frequency hybrid (docs/method.md "Full frequency"): the
// residual E - E_L as a mip-mapped equirect image, integrated over the pixel's footprint and added
// to what the ISD passes wrote (ISD integrates E_L, so the two parts hold every band once).
//
// The footprint is the one the reference filters with: the unit pixel box mapped to reflected
// directions, r + u dr/dx + v dr/dy for u, v in [-1/2, 1/2], or, inside a surface, the biquadratic
// through the 3x3 neighbours' directions (interior mirror RMSE on the default scene at 240x180
// against SSAA 16x16: 0.48 linear, 0.36 curved; SSAA 4x4 0.47). For the smooth E_L
// the Gaussian of the same variance (ISD) is as good as the box; for a residual holding a sun or a
// window edge the kernel's shape matters, so the residual gets the box itself: up to
// kMaxTapsPerAxis^2 stratified lookups, each prefiltered by a mip level whose texel is about half
// the tap spacing (so the taps tile the parallelogram without gaps: a midpoint rule of the
// prefiltered map). Measured on the default scene at 240x180 against SSAA 16x16 (interior mirror
// RMSE; SSAA 4x4 has 0.47): with at most 6 taps per axis, the spacing's own level 0.60, half a
// level finer 0.57, one level finer 0.55, 1.5 levels finer 0.58; 8 taps one level finer 0.48.
// The small sun of the default sky is what needs the taps.
// The level is chosen from the texel height pi/H, the equator's texel size: towards the poles a
// row's texels narrow in u, so there the filter is a little short along u (never too wide).
// A tiny footprint reads level 0 bilinearly, on the envmap's own texel grid: with E_L(r) from ISD
// the hybrid then equals the plain bilinear lookup of E but for E_L's own interpolation.
#include "shared.h"
#include "equirect.glsl"

layout(local_size_x = kTileSize, local_size_y = kTileSize) in;
layout(set = 0, binding = kBindingResidualReflection, rgba32f) uniform readonly image2D kernel_axis;
layout(set = 0, binding = kBindingResidualDx, rgba32f) uniform readonly image2D reflection_dx;
layout(set = 0, binding = kBindingResidualDy, rgba32f) uniform readonly image2D reflection_dy;
layout(set = 0, binding = kBindingResidualAlbedo, rgba16f) uniform readonly image2D gbuffer_albedo;
layout(set = 0, binding = kBindingResidualMap) uniform sampler2D residual;
layout(set = 0, binding = kBindingResidualOutput, rgba32f) uniform image2D out_color;
layout(set = 0, binding = kBindingResidualPosition, rgba32f) uniform readonly image2D gbuffer_position;
layout(push_constant) uniform Push { ResidualPush push; };

const int kMaxTapsPerAxis = 8;


void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(pixel, imageSize(out_color)))) return;
  vec3 r = imageLoad(kernel_axis, pixel).xyz;
  if (r == vec3(0.0)) return;  // not a mirror pixel
  vec3 dx = imageLoad(reflection_dx, pixel).xyz, dy = imageLoad(reflection_dy, pixel).xyz;
  // The footprint's curvature: when all 8 neighbours are mirror pixels of the same surface, the
  // reflected direction across the pixel is the biquadratic through their 3x3 directions instead
  // of the linear r + u dr/dx + v dr/dy (a curved band near silhouettes and on tight curvature):
  // f(u, v) = sum_mn c_mn u^m v^n, from the 1D rule f(t) = f0 + t (f1 - f-1)/2 + t^2 ((f1 + f-1)/2 - f0)
  // applied along u, then along v. Its linear terms are the central differences, i.e. dr/dx, dr/dy.
  bool curved = true;
  float surface = imageLoad(gbuffer_position, pixel).w;
  vec3 row_a[3], row_b[3], row_c[3];  // per neighbour row: constant, u and u^2 coefficients
  for (int j = 0; j < 3; ++j) {
    vec3 f[3];
    for (int i = 0; i < 3; ++i) {
      ivec2 q = clamp(pixel + ivec2(i - 1, j - 1), ivec2(0), imageSize(out_color) - 1);
      f[i] = imageLoad(kernel_axis, q).xyz;
      curved = curved && f[i] != vec3(0.0) && imageLoad(gbuffer_position, q).w == surface;
    }
    row_a[j] = f[1];
    row_b[j] = 0.5 * (f[2] - f[0]);
    row_c[j] = 0.5 * (f[2] + f[0]) - f[1];
  }
  mat3 c0, c1, c2;  // column n of c_m: the coefficient of u^m v^n
  c0 = mat3(row_a[1], 0.5 * (row_a[2] - row_a[0]), 0.5 * (row_a[2] + row_a[0]) - row_a[1]);
  c1 = mat3(row_b[1], 0.5 * (row_b[2] - row_b[0]), 0.5 * (row_b[2] + row_b[0]) - row_b[1]);
  c2 = mat3(row_c[1], 0.5 * (row_c[2] - row_c[0]), 0.5 * (row_c[2] + row_c[0]) - row_c[1]);
  float texel = push.map.x;
  float length_x = length(dx), length_y = length(dy);
  int nx = clamp(int(ceil(length_x / texel)), 1, kMaxTapsPerAxis);
  int ny = clamp(int(ceil(length_y / texel)), 1, kMaxTapsPerAxis);
  float spacing = max(length_x / float(nx), length_y / float(ny));
  // One level finer than the spacing: a bilinear tap blurs over about two texels, so this keeps
  // the prefilter within the tap's own cell. Below 0 the sampler clamps to level 0.
  float lod = clamp(log2(max(spacing / texel, 1e-8)) - 1.0, 0.0, push.map.y);

  vec3 sum = vec3(0.0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      float u = (float(i) + 0.5) / float(nx) - 0.5, v = (float(j) + 0.5) / float(ny) - 0.5;
      vec3 direction = r + u * dx + v * dy;
      if (curved) {
        vec3 powers_v = vec3(1.0, v, v * v);
        direction = c0 * powers_v + u * (c1 * powers_v) + (u * u) * (c2 * powers_v);
      }
      sum += textureLod(residual, equirectUv(normalize(direction)), lod).rgb;
    }
  vec3 albedo = imageLoad(gbuffer_albedo, pixel).rgb;
  imageStore(out_color, pixel, vec4(imageLoad(out_color, pixel).rgb + albedo * sum / float(nx * ny), 1.0));
}

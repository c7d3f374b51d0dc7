#version 460
#extension GL_GOOGLE_include_directive : require
// The high-frequency half of the full-frequency hybrid (docs/method.md "Full frequency"): the
// residual E - E_L as a mip-mapped equirect image, integrated over the pixel's footprint and added
// to what the ISD passes wrote (ISD integrates E_L, so the two parts hold every band once).
//
// The footprint is the one the reference filters with: the unit pixel box mapped through the
// analytic reflection Jacobian, r + u dr/dx + v dr/dy for u, v in [-1/2, 1/2]. For the smooth E_L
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
layout(push_constant) uniform Push { ResidualPush push; };

const int kMaxTapsPerAxis = 8;

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(pixel, imageSize(out_color)))) return;
  vec3 r = imageLoad(kernel_axis, pixel).xyz;
  if (r == vec3(0.0)) return;  // not a mirror pixel
  vec3 dx = imageLoad(reflection_dx, pixel).xyz, dy = imageLoad(reflection_dy, pixel).xyz;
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
      sum += textureLod(residual, equirectUv(normalize(r + u * dx + v * dy)), lod).rgb;
    }
  vec3 albedo = imageLoad(gbuffer_albedo, pixel).rgb;
  imageStore(out_color, pixel, vec4(imageLoad(out_color, pixel).rgb + albedo * sum / float(nx * ny), 1.0));
}

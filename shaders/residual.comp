#version 460
#extension GL_GOOGLE_include_directive : require
// The high-frequency half of the full-frequency hybrid (docs/method.md "Full frequency"): the
// residual E - E_L as a mip-mapped equirect image, integrated over the pixel's footprint and added
// to what the ISD passes wrote (ISD integrates E_L, so the two parts hold every band once).
//
// The footprint is the one the reference filters with: the unit pixel box mapped through the
// analytic reflection Jacobian, r + u dr/dx + v dr/dy for u, v in [-1/2, 1/2] (with the 2x
// G-buffer, four half-pixel boxes, each through its own Jacobian). For the smooth E_L the Gaussian
// of the same variance (ISD) is as good as the box; for a residual holding a sun or a window edge
// the kernel's shape matters, so the residual gets the box itself: a grid of stratified lookups,
// each prefiltered by a mip level whose texel is about half the tap spacing (a midpoint rule of
// the prefiltered map). The spacing follows the residual's detail under the footprint
// (src/render/residual_detail.h, the map's alpha):
//   smooth (a coarse level k holds the residual to within the budget): 2^k texels, fewer taps;
//   ordinary detail: one texel, at most kMaxTapsPerAxis per axis;
//   bright detail (a light inside a texel): a quarter texel, at most kMaxBrightTapsPerAxis. With
//     taps a texel apart, how much of a light a small footprint holds depends on where the taps
//     fall: interior RMSE against SSAA 16x16 on the teapot + st_fagans was 0.45 (SSAA 4x4: 0.33),
//     0.16 with these denser taps (docs/method.md "Full frequency").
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
layout(set = 0, binding = kBindingResidualFineCentre, rgba32f) uniform readonly image2D fine_centre;
layout(set = 0, binding = kBindingResidualFineDx, rgba32f) uniform readonly image2D fine_dx;
layout(set = 0, binding = kBindingResidualFineDy, rgba32f) uniform readonly image2D fine_dy;
layout(push_constant) uniform Push { ResidualPush push; };
#define PIXEL_LISTS_BINDING kBindingResidualLists
#include "pixel_lists.glsl"

const int kMaxTapsPerAxis = 8;
// Near bright detail (kResidualBrightDetail: a light inside a texel) taps a texel apart misjudge
// how much of the light the footprint holds: there they are denser.
const float kBrightTapsPerTexel = 4.0;
const int kMaxBrightTapsPerAxis = 16;

// Where the residual is smooth, a coarse mip level reconstructs it to within the detail budget
// (the map's alpha, src/render/residual_detail.h), and taps spaced by that level's texel
// integrate the footprint as well as level-0 spacing would: they read that reconstruction, which
// is the residual to within the budget at every texel of the footprint. The footprint lies within
// `radius` of r, plus the level-0 texel the residual is interpolated over; the alpha is the
// minimum over the texels of the level j that this box meets, 2 x 2 of them once 2^j is twice its
// reach. The reach along u grows as 1 / sin(theta) towards the poles; a footprint over a pole
// keeps level-0 spacing.
int detailLevel(vec3 r, float radius) {
  vec2 uv = equirectUv(r);
  float theta = uv.y * kPi;
  if (theta - radius <= 0.0 || theta + radius >= kPi) return 0;
  float half_turn = sin(0.5 * radius) / min(sin(theta - radius), sin(theta + radius));
  if (half_turn >= 1.0) return 0;
  vec2 level0 = push.map.zw;
  // In level-0 texels: 2 asin(..) / (2 pi) of the width along u, radius / pi of the height along v.
  vec2 reach = vec2(asin(half_turn), radius) / kPi * level0 + 1.0;
  int level = int(ceil(log2(2.0 * max(reach.x, reach.y))));
  if (level > int(push.map.y)) return 0;
  // textureSize(sampler, lod) is wrong on lavapipe 22.3 (docs/method.md), so the size is computed.
  ivec2 size = max(ivec2(level0) >> level, ivec2(1));
  vec2 to_level = vec2(size) / level0;
  ivec2 lo = ivec2(floor((uv * level0 - reach) * to_level)), hi = ivec2(floor((uv * level0 + reach) * to_level));
  int detail = 255;
  for (int y = lo.y; y <= hi.y; ++y)
    for (int x = lo.x; x <= hi.x; ++x) {
      ivec2 texel = ivec2((x % size.x + size.x) % size.x, clamp(y, 0, size.y - 1));
      detail = min(detail, int(texelFetch(residual, texel, level).a));
    }
  return detail;
}

// The residual's mean over the parallelogram r + u dx + v dy, u, v in [-1/2, 1/2]: a grid of
// taps whose spacing the detail level sets, each prefiltered one mip level finer than it.
vec3 parallelogramMean(vec3 r, vec3 dx, vec3 dy, int cap_divisor) {
  float texel = push.map.x;
  float length_x = length(dx), length_y = length(dy);
  // The taps lie within atan(|dx|/2 + |dy|/2) of r (dr/dx and dr/dy are tangent to the unit r).
  int detail = detailLevel(r, 0.5 * (length_x + length_y));
  bool bright = detail == kResidualBrightDetail;
  float cell = bright ? texel / kBrightTapsPerTexel : texel * exp2(float(detail));
  int max_taps = (bright ? kMaxBrightTapsPerAxis : kMaxTapsPerAxis) / cap_divisor;
  int nx = clamp(int(ceil(length_x / cell)), 1, max_taps);
  int ny = clamp(int(ceil(length_y / cell)), 1, max_taps);
  float spacing = max(length_x / float(nx), length_y / float(ny));
  // One level finer than the spacing: a bilinear tap blurs over about two texels, so this keeps
  // the prefilter within the tap's own cell. The sampler reads the level nearest to it rather
  // than blending two (residual_pass.cpp says what that saves). Below 0 it clamps to level 0.
  float lod = clamp(log2(max(spacing / texel, 1e-8)) - 1.0, 0.0, push.map.y);
  vec3 sum = vec3(0.0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      float u = (float(i) + 0.5) / float(nx) - 0.5, v = (float(j) + 0.5) / float(ny) - 0.5;
      sum += textureLod(residual, equirectUv(normalize(r + u * dx + v * dy)), lod).rgb;
    }
  return sum / float(nx * ny);
}

// With the 2x G-buffer the pixel box is four half-pixel boxes, each through its own Jacobian:
// piecewise linear where one parallelogram is linear, so the footprint bends with the reflection
// (a rim, a tight curve). The samples off the pixel's surface are left out, as in the kernel's
// moment match; with none on it, the pixel's own parallelogram.
vec3 halfPixelMean(ivec2 pixel, vec3 r, vec3 dx, vec3 dy) {
  vec3 sum = vec3(0.0);
  int count = 0;
  for (int s = 0; s < 4; ++s) {
    ivec2 fine_pixel = 2 * pixel + ivec2(s & 1, s >> 1);
    vec4 centre = imageLoad(fine_centre, fine_pixel);
    if (centre.w == 0.0) continue;
    sum += parallelogramMean(centre.xyz, imageLoad(fine_dx, fine_pixel).xyz, imageLoad(fine_dy, fine_pixel).xyz, 2);
    ++count;
  }
  return count == 0 ? parallelogramMean(r, dx, dy, 1) : sum / float(count);
}

void main() {
  ivec2 pixel;
  if (!listedPixel(kMirrorList, push.footprint.zw, pixel)) return;
  vec3 r = imageLoad(kernel_axis, pixel).xyz;
  if (r == vec3(0.0)) return;  // no footprint (the curvature pass found none)
  vec3 dx = imageLoad(reflection_dx, pixel).xyz, dy = imageLoad(reflection_dy, pixel).xyz;
  vec3 mean = push.footprint.x == 2 ? halfPixelMean(pixel, r, dx, dy) : parallelogramMean(r, dx, dy, 1);
  vec3 albedo = imageLoad(gbuffer_albedo, pixel).rgb;
  imageStore(out_color, pixel, vec4(imageLoad(out_color, pixel).rgb + albedo * mean, 1.0));
}

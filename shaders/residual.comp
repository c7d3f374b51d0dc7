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
// A tiny footprint reads level 0 bilinearly, on the envmap's own texel grid.
//
// Footprints on the adaptive delta and cubature paths (the small ones; push.paths.x) take E
// itself through the same taps, from layer 1 of the map, and their ISD passes do not run: the box
// integral of E is what the reference computes, and at their size the taps hold E_L's smooth
// variation as well as R's. Interior mean FLIP against SSAA 16x16 went 0.0186 / 0.0287 / 0.0160 /
// 0.0130 → 0.0168 / 0.0197 / 0.0159 / 0.0118 on the benchmark scenes (RMSE unchanged to 1e-4),
// while skipping two ISD passes (docs/method.md "Full frequency"). Layer 1 carries layer 0's
// detail levels, so these footprints keep the tap spacing they had.
#include "shared.h"
#include "equirect.glsl"

layout(local_size_x = kTileSize, local_size_y = kTileSize) in;
layout(set = 0, binding = kBindingResidualReflection, rgba32f) uniform readonly image2D kernel_axis;
layout(set = 0, binding = kBindingResidualDx, rgba32f) uniform readonly image2D reflection_dx;
layout(set = 0, binding = kBindingResidualDy, rgba32f) uniform readonly image2D reflection_dy;
layout(set = 0, binding = kBindingResidualAlbedo, rgba16f) uniform readonly image2D gbuffer_albedo;
layout(set = 0, binding = kBindingResidualMap) uniform sampler2DArray residual;  // layer 0: E - E_L, 1: E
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
// minimum over the texels of the level j that this box meets, at most 3 x 3 of them with 2^j the
// reach. (With 2^j twice the reach, 2 x 2 texels, a light up to four reaches away made the
// footprint bright: 11-33 % more taps for the same image, docs/method.md.) The reach along u
// grows as 1 / sin(theta) towards the poles; a footprint over a pole keeps level-0 spacing.
int detailLevel(vec3 r, float radius) {
  vec2 uv = equirectUv(r);
  float theta = uv.y * kPi;
  if (theta - radius <= 0.0 || theta + radius >= kPi) return 0;
  float half_turn = sin(0.5 * radius) / min(sin(theta - radius), sin(theta + radius));
  if (half_turn >= 1.0) return 0;
  vec2 level0 = push.map.zw;
  // In level-0 texels: 2 asin(..) / (2 pi) of the width along u, radius / pi of the height along v.
  vec2 reach = vec2(asin(half_turn), radius) / kPi * level0 + 1.0;
  int level = int(ceil(log2(max(reach.x, reach.y))));
  if (level > int(push.map.y)) return 0;
  // textureSize(sampler, lod) is wrong on lavapipe 22.3 (docs/method.md), so the size is computed.
  ivec2 size = max(ivec2(level0) >> level, ivec2(1));
  vec2 to_level = vec2(size) / level0;
  ivec2 lo = ivec2(floor((uv * level0 - reach) * to_level)), hi = ivec2(floor((uv * level0 + reach) * to_level));
  int detail = 255;  // layer 0's: layer 1 carries the same levels
  for (int y = lo.y; y <= hi.y; ++y)
    for (int x = lo.x; x <= hi.x; ++x) {
      ivec2 texel = ivec2((x % size.x + size.x) % size.x, clamp(y, 0, size.y - 1));
      detail = min(detail, int(texelFetch(residual, ivec3(texel, 0), level).a));
    }
  return detail;
}

// A tap's equirect coordinates without its own atan and acos: the mapping's second-order series
// about the parallelogram's centre r (docs/method.md "Full frequency"). For a tangent offset
// a e_theta + b e_phi, normalize(r + offset) lies at
//   theta' = theta + a + (b^2 / 2) cot(theta),  phi' = phi + b / sin(theta) - a b cos(theta) / sin^2(theta)
// to within kSeriesError * radius^3 / sin^2(theta) of arc, radius bounding the offset (the factor
// is 1/3 at the equator, from atan's cubic term; measured at most 0.34 over random
// parallelograms). Where that bound exceeds kMaxTapShift of the tap spacing (near a pole, very
// wide footprints) the series pipeline hands the pixel to the exact one, a second pipeline of
// this shader. Not a branch inside the tap loop: on llvmpipe both sides of a divergent branch
// run; and not a second tap loop in this shader either, which measured slower than the second
// pipeline for the same pixels.
layout(constant_id = 0) const bool kExactTaps = false;
const float kSeriesError = 0.34;
// A quarter of the spacing: against SSAA 16x16 of the full envmap the hybrid's interior RMSE
// moved by -4.7 to +0.1 % on the benchmark scenes against exact taps (docs/method.md).
const float kMaxTapShift = 0.25;

struct TapSeries {
  vec2 uv;            // r's own coordinates
  vec2 a_of, b_of;    // a = u a_of.x + v a_of.y, b = u b_of.x + v b_of.y for the tap at (u, v)
  float u_b, u_ab;    // u' = uv.x + b (u_b + a u_ab)
  float v_a, v_bb;    // v' = uv.y + a v_a + b^2 v_bb
};

TapSeries tapSeries(vec3 r, vec3 dx, vec3 dy) {
  TapSeries t;
  t.uv = equirectUv(r);
  float s = max(sqrt(max(1.0 - r.y * r.y, 0.0)), 1e-6);
  vec3 e_theta = vec3(r.y * r.x / s, -s, r.y * r.z / s), e_phi = vec3(-r.z / s, 0.0, r.x / s);
  t.a_of = vec2(dot(dx, e_theta), dot(dy, e_theta));
  t.b_of = vec2(dot(dx, e_phi), dot(dy, e_phi));
  t.u_b = 1.0 / (2.0 * kPi * s);
  t.u_ab = -r.y / (2.0 * kPi * s * s);
  t.v_a = 1.0 / kPi;
  t.v_bb = 0.5 * r.y / (kPi * s);
  return t;
}

vec2 tapUv(vec3 r, vec3 dx, vec3 dy, TapSeries t, float u, float v) {
  if (kExactTaps) return equirectUv(normalize(r + u * dx + v * dy));
  float a = u * t.a_of.x + v * t.a_of.y, b = u * t.b_of.x + v * t.b_of.y;
  return t.uv + vec2(b * (t.u_b + a * t.u_ab), a * t.v_a + b * b * t.v_bb);
}

// How the parallelogram r + u dx + v dy, u, v in [-1/2, 1/2], is integrated: an nx x ny grid of
// taps whose spacing (radians) the detail level sets, each prefiltered by mip level `lod`.
struct TapPlan {
  int nx, ny;
  float spacing, lod;
  float layer;  // of the map: 0 for E - E_L, 1 for E
};

TapPlan planTaps(vec3 r, vec3 dx, vec3 dy, int cap_divisor, float layer) {
  float texel = push.map.x;
  float length_x = length(dx), length_y = length(dy);
  // The taps lie within atan(|dx|/2 + |dy|/2) of r (dr/dx and dr/dy are tangent to the unit r).
  int detail = detailLevel(r, 0.5 * (length_x + length_y));
  bool bright = detail == kResidualBrightDetail;
  float cell = bright ? texel / kBrightTapsPerTexel : texel * exp2(float(detail));
  int max_taps = (bright ? kMaxBrightTapsPerAxis : kMaxTapsPerAxis) / cap_divisor;
  TapPlan plan;
  plan.layer = layer;
  plan.nx = clamp(int(ceil(length_x / cell)), 1, max_taps);
  plan.ny = clamp(int(ceil(length_y / cell)), 1, max_taps);
  plan.spacing = max(length_x / float(plan.nx), length_y / float(plan.ny));
  // One level finer than the spacing: a bilinear tap blurs over about two texels, so this keeps
  // the prefilter within the tap's own cell. The sampler reads the level nearest to it rather
  // than blending two (residual_pass.cpp says what that saves). Below 0 it clamps to level 0.
  plan.lod = clamp(log2(max(plan.spacing / texel, 1e-8)) - 1.0, 0.0, push.map.y);
  return plan;
}

// Whether this pipeline integrates the parallelogram: the exact one always; the series one where
// the series places every tap of the plan within kMaxTapShift of its spacing (and never when the
// push constant sends every pixel to the exact one).
bool placesTaps(vec3 r, vec3 dx, vec3 dy, TapPlan plan) {
  if (kExactTaps) return true;
  if (push.footprint.y != 0) return false;
  float radius = 0.5 * (length(dx) + length(dy));
  return kSeriesError * radius * radius * radius <= kMaxTapShift * plan.spacing * max(1.0 - r.y * r.y, 0.0);
}

// The residual's mean over the parallelogram: the midpoint rule of the prefiltered map.
vec3 parallelogramMean(vec3 r, vec3 dx, vec3 dy, TapPlan plan) {
  TapSeries series = tapSeries(r, dx, dy);
  vec3 sum = vec3(0.0);
  for (int j = 0; j < plan.ny; ++j)
    for (int i = 0; i < plan.nx; ++i) {
      float u = (float(i) + 0.5) / float(plan.nx) - 0.5, v = (float(j) + 0.5) / float(plan.ny) - 0.5;
      sum += textureLod(residual, vec3(tapUv(r, dx, dy, series, u, v), plan.layer), plan.lod).rgb;
    }
  return sum / float(plan.nx * plan.ny);
}

// With the 2x G-buffer the pixel box is four half-pixel boxes, each through its own Jacobian:
// piecewise linear where one parallelogram is linear, so the footprint bends with the reflection
// (a rim, a tight curve). The samples off the pixel's surface are left out, as in the kernel's
// moment match; with none on it, the pixel's own parallelogram. `holds` is false when the
// series pipeline must leave the pixel to the exact one.
vec3 halfPixelMean(ivec2 pixel, vec3 r, vec3 dx, vec3 dy, float layer, out bool holds) {
  // Each half-pixel box planned once: planning reads the detail levels, and the series check and
  // the integration both need the plan.
  vec3 centres[4], xs[4], ys[4];
  TapPlan plans[4];
  int count = 0;
  holds = true;
  for (int s = 0; s < 4; ++s) {
    ivec2 fine_pixel = 2 * pixel + ivec2(s & 1, s >> 1);
    vec4 centre = imageLoad(fine_centre, fine_pixel);
    if (centre.w == 0.0) continue;
    centres[count] = centre.xyz;
    xs[count] = imageLoad(fine_dx, fine_pixel).xyz;
    ys[count] = imageLoad(fine_dy, fine_pixel).xyz;
    plans[count] = planTaps(centres[count], xs[count], ys[count], 2, layer);
    holds = holds && placesTaps(centres[count], xs[count], ys[count], plans[count]);
    ++count;
  }
  if (count == 0) {
    TapPlan plan = planTaps(r, dx, dy, 1, layer);
    holds = placesTaps(r, dx, dy, plan);
    return holds ? parallelogramMean(r, dx, dy, plan) : vec3(0.0);
  }
  if (!holds) return vec3(0.0);
  vec3 sum = vec3(0.0);
  for (int k = 0; k < count; ++k) sum += parallelogramMean(centres[k], xs[k], ys[k], plans[k]);
  return sum / float(count);
}

// Two pipelines of this shader run one after the other: the series one over the mirror list,
// which appends the pixels the series cannot place to kResidualExactList, then the exact one over
// that list.
void main() {
  ivec2 pixel;
  if (!listedPixel(kExactTaps ? kResidualExactList : kMirrorList, push.footprint.zw, pixel)) return;
  vec3 r = imageLoad(kernel_axis, pixel).xyz;
  if (r == vec3(0.0)) return;  // no footprint (the curvature pass found none)
  vec4 dx_path = imageLoad(reflection_dx, pixel);
  vec3 dx = dx_path.xyz, dy = imageLoad(reflection_dy, pixel).xyz;
  int path = int(round(dx_path.w));
  bool takes_envmap = push.paths.x != 0 && (path == kAdaptivePathDelta || path == kAdaptivePathCubature);
  float layer = takes_envmap ? 1.0 : 0.0;
  vec3 mean;
  bool holds;
  if (push.footprint.x == 2) {
    mean = halfPixelMean(pixel, r, dx, dy, layer, holds);
  } else {
    TapPlan plan = planTaps(r, dx, dy, 1, layer);
    holds = placesTaps(r, dx, dy, plan);
    mean = holds ? parallelogramMean(r, dx, dy, plan) : vec3(0.0);
  }
  if (!holds) {
    appendPixel(kResidualExactList, pixel, push.footprint.zw);
    return;
  }
  vec3 albedo = imageLoad(gbuffer_albedo, pixel).rgb;
  vec3 isd = takes_envmap ? vec3(0.0) : imageLoad(out_color, pixel).rgb;  // no ISD pass wrote these
  imageStore(out_color, pixel, vec4(isd + albedo * mean, 1.0));
}
